// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// An independent brute-force reference for the order-k Voronoi diagram (docs/mathematics.md, "Order-k cells").
///
/// For every k-subset T of the sites, V(T) ∩ Q is obtained by clipping Q with the k(n-k) bisector
/// half-planes  2 q·(w - v) <= |w|^2 - |v|^2  (v in T, w not in T)  in exact rational arithmetic
/// (CGAL Epeck). Coincident sites follow the tie rule: if p_v == p_w the constraint holds iff
/// v < w, otherwise T has no cell. Only cells of positive (exact) area are reported.
///
/// The oracle shares no code with `OrderKDiagram` or src/voronoi: it is the reference the
/// library is tested against. Cost: C(n,k) subsets, each pre-clipped in double precision to find
/// the few constraints that matter (a heuristic only: every decision is re-made exactly).
#include <cstddef>
#include <utility>
#include <vector>

#include "hovcov/geometry/vec2.hpp"

namespace hovcov::test {

/// One cell V(T) ∩ Q of positive area, computed exactly and rounded at the end.
struct OracleCell {
  std::vector<int> sites;  ///< T, ascending
  Points polygon;          ///< exact vertices rounded to double, ccw, no collinear vertices
  double area = 0.0;       ///< exact area, rounded
  Vec2 centroid = Vec2::Zero();  ///< exact centroid, rounded
};

struct OracleDiagram {
  /// Cells sorted lexicographically by T.
  std::vector<OracleCell> cells;
  /// adjacency[c]: cells whose closed polygon shares at least one point with cell c (decided
  /// exactly), ascending, without c.
  std::vector<std::vector<int>> adjacency;
  /// True if the exact cell areas sum exactly to the exact |Q| (a self-check of the oracle).
  bool exact_areas_tile_region = false;
};

/// @param[in] sites       #n by 2 site positions, n >= 2, finite.
/// @param[in] region_ccw  #m by 2 corners of the convex region Q (either orientation accepted;
///                        repeated and collinear corners are dropped).
/// @param[in] k           order, 1 <= k <= n-1.
/// @throws std::invalid_argument for k out of range or a degenerate region.
OracleDiagram brute_force_order_k(const Points& sites, const Points& region_ccw, int k);

/// The same for a region with holes: V(T) is clipped exactly in the outer ring's bounding box
/// (as above), then |V(T) ∩ Q| and its centroid are the moments of V(T) ∩ outer minus those of
/// V(T) ∩ each hole (Sutherland-Hodgman of each ring by the convex V(T), exact). Cells have no
/// `polygon`. Adjacency (issue 20's rule, not the convex one): the cells share a boundary
/// segment of positive length inside Q, decided exactly on V(T) ∩ V(U) (a segment or a point):
/// some part of it of positive length lies in Q's interior. Cells that touch at a point, or meet
/// only inside an obstacle, outside the outer ring or along Q's boundary, are not adjacent. No
/// validation of the rings (the library's Region does that): pass a valid region.
OracleDiagram brute_force_order_k_with_holes(const Points& sites, const Points& outer, const std::vector<Points>& holes,
                                             int k);

/// C(n, k) as a double-free integer (saturates at SIZE_MAX).
std::size_t binomial(int n, int k);

/// Exact test: do the closed convex polygons `a` and `b` (ccw, given by their double vertices)
/// share at least one point?
bool convex_polygons_touch(const Points& a, const Points& b);

}  // namespace hovcov::test
