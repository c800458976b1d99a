// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Internal: a build's cells in the convex hull C of a region Q that is not convex, cut exactly
// to Q (docs/construction.md, "Regions with holes"). V(T) does not depend on Q, so the cells of
// C are those of Q's diagram before the cut. A cheap filter (the cell's rounded box, widened far
// beyond the rounding, meets none of Q's boundary edges off C's boundary) proves a cell wholly
// inside Q (kept as it is) or wholly outside (dropped) by one exact point test; every other cell
// is rebuilt exactly (Epeck: C clipped by the bisectors with the members of its adjacent cells)
// and intersected with Q exactly (the direct clip of direct_clip.hpp in general position, CGAL's
// regularised Boolean operations otherwise), so that which cells have positive area in Q is
// exact for the given doubles. Two cells are adjacent in Q when they
// share a boundary segment of positive length inside Q (issue 20), decided exactly.
#include <vector>

#include "direct_clip.hpp"
#include "hovcov/geometry/region.hpp"
#include "level.hpp"

namespace hovcov::detail {

// For tests: cut every cell that Q's boundary meets by the Boolean operations, and count, per
// ClipOutcome (indexed by its value), the cells that took each outcome (not_tried: every cell
// the direct clip was not asked about, those the filters settled among them).
struct CutOptions {
  bool boolean_operations_only = false;
  std::vector<int>* outcomes = nullptr;
};

// `raw` (the cells in region.hull(), sorted by T, with their adjacency) becomes the cells of
// positive area in Q, still sorted by T, each with its pieces (and, when cut, its triangles and
// exact moments, its polygon cleared), and their adjacency in Q. The result does not depend on
// `parallel`.
void cut_to_region(KSetResult& raw, const Points& sites, const Region& region, const Parallelism& parallel,
                   const CutOptions& options = {});

}  // namespace hovcov::detail
