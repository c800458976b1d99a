// SPDX-License-Identifier: GPL-3.0-or-later
// How much work the heaviest tests do. The sanitizer builds (CI's ASan + UBSan and TSan stages,
// 10-40x slower than release) run them on a shorter horizon or with fewer repetitions: the same
// code paths and the same assertions, fewer iterations. The release build runs them in full.
// tests/CMakeLists.txt defines HOVCOV_TEST_SANITIZED when HOVCOV_SANITIZE is set.
#pragma once

namespace hovcov::test {

#ifdef HOVCOV_TEST_SANITIZED
inline constexpr bool kSanitizedBuild = true;
#else
inline constexpr bool kSanitizedBuild = false;
#endif

/// `full` in the release and debug builds, `sanitized` in the sanitizer builds.
template <class T>
constexpr T full_or_sanitized(T full, T sanitized) {
  return kSanitizedBuild ? sanitized : full;
}

}  // namespace hovcov::test
