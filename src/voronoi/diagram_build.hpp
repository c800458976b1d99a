// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Internal: what OrderKDiagram's constructor and OrderKBuilder::build share: the checks of
// their input, the build settings from the public options, and the thread arena a build runs in.
#include <tbb/task_arena.h>

#include "hovcov/voronoi/order_k_diagram.hpp"
#include "level.hpp"

namespace hovcov::detail {

// @throws InvalidInput for n < 2, k out of range, bad coordinates, bad options.
void validate_build(const Points& sites, int order, const OrderKOptions& options);

BuildSettings settings_of(const OrderKOptions& options);

// f() in a task_arena of `threads` threads (> 1), else on the calling thread's arena.
template <class F>
void in_arena(int threads, const F& f) {
  if (threads > 1) {
    tbb::task_arena arena(threads);
    arena.execute(f);
  } else {
    f();
  }
}

}  // namespace hovcov::detail
