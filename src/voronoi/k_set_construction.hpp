// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Internal: the exact k-set construction behind OrderKDiagram (CGAL stays in the .cpp files):
// the build of Q whole (whole_build.hpp) or in two parts (region_split.hpp), chosen here.
#include "hovcov/geometry/vec2.hpp"
#include "level.hpp"

namespace hovcov::detail {

// Cells of positive area (sorted by T) of the order-k diagram of `sites` in the convex polygon
// `region_ccw` (validated, counter-clockwise), with the tie rule for coincident sites, and how
// its levels were decided. Preconditions (checked by OrderKDiagram): 1 <= k < sites.size(),
// finite coordinates. The result is the same bits whatever `reuse` holds and for any
// settings.parallel.
KSetResult build_order_k(const Points& sites, const Points& region_ccw, int k, const BuildSettings& settings,
                         const BuildReuse& reuse = {});

}  // namespace hovcov::detail
