// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Internal: the candidates of the k-set construction (docs/construction.md). Level 1's are the
// distinct site locations; level j+1's are a level-j cell plus a Delaunay neighbour of a member
// (or one more copy of a coincident member), fewer for a cell whose power cell lies inside Q.
#include "hovcov/geometry/vec2.hpp"
#include "level.hpp"

namespace hovcov::detail {

// The distinct site positions, members ascending, numbered along a Hilbert curve.
Locations group_locations(const Points& sites);

// Level j+1's candidates from level j's (`cand`, `level`) and the Delaunay neighbours of the
// locations (level 1's empty-circle neighbours), each once, in the order of the cells they come
// from (spatially coherent, so each level is inserted in its own order).
Candidates next_candidates(const Candidates& cand, const LevelCells& level, const Locations& loc, const Lists& delaunay);

}  // namespace hovcov::detail
