// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Internal: a large build as two builds over two overlapping parts of Q, merged (so that two
// threads each build one part: CGAL's insertion, the largest share of a build, is serial).
//
// The parts are Q on either side of two parallel chords, coordinate <= at + delta ("lower")
// and >= at - delta ("upper"), whose ends lie exactly on Q's boundary (checked with exact
// predicates), so that the parts cover Q exactly and each is a convex polygon with double
// vertices. Then, exactly:
//  - T has a cell in Q iff it has one in a part (a convex set of positive area in Q has positive
//    area in one of two closed parts that cover Q);
//  - two cells touch iff they touch in a part: every point of Q has a neighbourhood in Q that
//    lies in one part (this is why the parts overlap), and two cells of positive area through a
//    point have positive area in each neighbourhood of it.
// A cell found in one part only lies in that part, so its polygon is that part's. A cell found
// in both (it crosses the overlap) is joined from its two pieces: the lower piece's vertices up
// to the middle of the overlap, then the upper piece's beyond it, with a vertex that both report
// (near the middle) taken once. The pieces' corners on the chords are not vertices of the cell
// and are left out by this rule. Where a joined cell would need exact moments (a piece too
// thin for its rounded polygon), merge_parts gives up and the caller builds Q whole.
//
// The split depends only on the sites and Q, never on the number of threads, so the result is
// the same for any thread count; it differs from the whole build's only in the rounding of
// the joined cells' vertices.
#include <optional>

#include "hovcov/geometry/vec2.hpp"
#include "level.hpp"

namespace hovcov::detail {

struct RegionSplit {
  int axis = 0;             // 0: the chords are vertical (x = const), 1: horizontal
  double at = 0.0;          // the overlap's middle
  double delta = 0.0;       // the chords are at at + delta (lower part's) and at - delta
  double zone = 0.0;        // vertices within this of `at` may be reported by both pieces
  double tolerance = 0.0;   // two reports of one vertex differ by at most this (max norm)
  Points lower, upper;      // the parts, counter-clockwise
  Vec2 box_min, box_max;    // Q's bounding box
};

// The split of Q for these sites, or nullopt when the build is to be whole: fewer sites than
// settings.split_min_sites, or no chords with exact ends found near settings.split_at (default:
// the sites' median).
std::optional<RegionSplit> plan_split(const Points& sites, const Points& region_ccw, const BuildSettings& settings);

// The sites a part's build needs (ascending indices): all on the part's side of its chord, and
// those beyond it that can be among the k nearest of a point of the part. A site farther beyond
// the chord than an upper bound of the k-th nearest distance over the part is never (the bound
// comes from a grid of boxes over Q: per box, the k-th smallest distance from the box's farthest
// corner to sites near it, rounded up), so the part's order-k cells are the same without it.
// `pass_over` (tests set it false): skip the boxes whose cheap bound cannot raise the reach; the
// result is the same either way.
std::vector<int> part_sites(const Points& sites, const RegionSplit& split, bool lower, int k, bool pass_over = true);

// The diagram of Q from the parts' diagrams (both sorted by T); nullopt where a joined cell
// would need exact moments (see above). The parts are left moved from. The result does not
// depend on `parallel`.
std::optional<KSetResult> merge_parts(KSetResult& lower, KSetResult& upper, const RegionSplit& split,
                                      const Parallelism& parallel);

}  // namespace hovcov::detail
