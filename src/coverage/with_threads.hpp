// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// with_threads(threads, f): runs f with `threads` worker threads, the convention of
// coverage::EvaluateOptions::threads. 0 or the current arena's size run f here (a simulation
// calls evaluate from inside its own arena thousands of times: no arena per call); otherwise f
// runs in a new task_arena of that size. Private to src/ (oneTBB stays out of public headers).
#include <tbb/task_arena.h>

namespace hovcov::detail {

template <class F>
void with_threads(int threads, const F& f) {
  if (threads == 0 || threads == tbb::this_task_arena::max_concurrency()) {
    f();
  } else {
    tbb::task_arena arena(threads);
    arena.execute(f);
  }
}

}  // namespace hovcov::detail
