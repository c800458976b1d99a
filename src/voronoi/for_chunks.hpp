// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Internal: body(begin, end) over [0, n) in chunks, with oneTBB when `parallel` is enabled and n
// is worth splitting. Bodies write only their own slots, so the result does not depend on the
// chunking or on the number of threads (the caller's tbb::task_arena, if any, limits them).
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "level.hpp"

namespace hovcov::detail {

// True when for_chunks(parallel, n, grain, ...) runs its body once, on the calling thread (so
// a caller can skip per-thread set-up).
inline bool one_chunk(const Parallelism& parallel, int n, int grain) {
  if (parallel.grain > 0) grain = parallel.grain;
  return !parallel.enabled || n <= grain;
}

template <class Body>
void for_chunks(const Parallelism& parallel, int n, int grain, const Body& body) {
  if (parallel.grain > 0) grain = parallel.grain;
  if (one_chunk(parallel, n, grain)) {
    if (n > 0) body(0, n);
    return;
  }
  tbb::parallel_for(tbb::blocked_range<int>(0, n, grain),
                    [&](const tbb::blocked_range<int>& r) { body(r.begin(), r.end()); });
}

}  // namespace hovcov::detail
