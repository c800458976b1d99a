#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The CI stages after the release build and its tests (issue 7), each timed:
#   sanitize  clang, ASan + UBSan: the whole test suite (ctest --preset sanitize). The heaviest
#             tests run shorter there (tests/support/test_budget.hpp). NDEBUG is defined: Eigen's
#             and CGAL's own debug checks made the suite ~3x slower and are not what this stage
#             is for (ASan sees out-of-bounds accesses itself); hovcov's code has no assert().
#   fuzz      each libFuzzer target for HOVCOV_FUZZ_SECONDS (default 60) from the committed seed
#             corpus; a crash or broken invariant fails the stage and leaves its input in
#             build/sanitize/fuzz-findings/ (add it to tests/fuzz/regressions/<target>/);
#   tsan      clang, ThreadSanitizer: the library and the tests that run threads (unit_threads),
#             linked with Debian's oneTBB rebuilt with TSan (scripts/build-tsan-tbb.sh), so no
#             report is suppressed.
# Run from the source folder: bash scripts/ci-stages.sh
set -euo pipefail
cd "$(dirname "$0")/.."
here=$PWD

stage_start=0
stage() {
  [ "$stage_start" -gt 0 ] && echo "ci-stages: ---- took $((SECONDS - stage_start)) s" >&2
  stage_start=$SECONDS
  echo "ci-stages: ---- $* ($(date -u +%H:%M:%S))" >&2
}

# Any sanitizer report is a failure: stop at the first, with a stack.
export ASAN_OPTIONS="abort_on_error=1:detect_stack_use_after_return=0:strict_string_checks=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
# Debian's OSMesa keeps a few hundred bytes per process (scripts/lsan-suppressions.txt).
export LSAN_OPTIONS="suppressions=$here/scripts/lsan-suppressions.txt:print_suppressions=0"
export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1"

stage "sanitize: configure and build (clang, ASan + UBSan)"
cmake --preset sanitize >/dev/null
cmake --build --preset sanitize
stage "sanitize: the whole test suite"
ctest --preset sanitize

stage "fuzz: ${HOVCOV_FUZZ_SECONDS:-60} s per target"
findings=$here/build/sanitize/fuzz-findings
mkdir -p "$findings"
for target in scenario_loader order_k_diagram; do
  corpus=$here/build/sanitize/fuzz-corpus/$target  # grows here; the committed seeds stay as they are
  mkdir -p "$corpus"
  log=$here/build/sanitize/fuzz-$target.log
  if ! "$here/build/sanitize/tests/fuzz/fuzz_$target" "$corpus" "$here/tests/fuzz/corpus/$target" \
      -max_total_time="${HOVCOV_FUZZ_SECONDS:-60}" -timeout=25 -rss_limit_mb=2560 -print_final_stats=1 \
      -artifact_prefix="$findings/$target-" >"$log" 2>&1; then
    tail -n 60 "$log" >&2
    echo "ci-stages: fuzz_$target found a failure: $(ls "$findings")" >&2
    exit 1
  fi
  echo "ci-stages: fuzz_$target: $(grep -E '^Done [0-9]+ runs' "$log" || tail -n 1 "$log")" >&2
done

stage "tsan: Debian's oneTBB with ThreadSanitizer, then the multithreaded tests' build"
bash scripts/build-tsan-tbb.sh "$here/build/tsan-tbb"
cmake --preset tsan >/dev/null
cmake --build --preset tsan --target unit_threads
stage "tsan: the multithreaded tests"
ctest --preset tsan -L threads
stage "done"
