// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// For the paired benchmarks: two builds timed one after the other in each iteration, so that both
// see the same machine (a shared machine's speed drifts by tens of percent within seconds), and
// the figure is the median of the per-pair ratios.
#include <algorithm>
#include <chrono>
#include <vector>

namespace hovcov::bench {

/// Wall milliseconds of f().
template <class F>
double wall_ms(F&& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

/// The median of v (the upper one of an even count); v non-empty.
inline double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

}  // namespace hovcov::bench
