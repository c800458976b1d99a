// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Internal: the k-set construction of one convex region, level by level (docs/construction.md):
// level 1 the Delaunay triangulation of the locations, each level decided by the certified fast
// path or, where a certificate is uncertain, exactly; then the final level's cells in order of
// T with their adjacency.
#include "hovcov/geometry/vec2.hpp"
#include "level.hpp"

namespace hovcov::detail {

// As build_order_k (k_set_construction.hpp), for Q whole. `reuse.warm_start` and
// `reuse.record` are whole builds' structures (no parts).
KSetResult build_whole(const Points& sites, const Points& region_ccw, int k, const BuildSettings& settings,
                       const BuildReuse& reuse);

}  // namespace hovcov::detail
