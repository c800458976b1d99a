// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Internal: the stages of a certified level (certified_level.cpp runs them in this order):
//   first_level            level 1 between levels: CGAL's Delaunay triangulation (first_level.cpp)
//   certify_triangulation  the double-precision regular triangulation of the level's weighted
//                          points, fresh or from the warm start's faces, and every certificate
//                          that makes it the exact points' (certify_triangulation.cpp)
//   certified_cells        the cells decided in intervals, the rest exactly (certified_cells.cpp)
// A stage that cannot certify what it must says why in a Fallback: the level is then decided by
// the exact path (exact_level.cpp). docs/construction.md gives the certificates' argument.
#include <CGAL/Regular_triangulation_2.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <cstdint>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "filtered_power_traits.hpp"
#include "interval_geometry.hpp"
#include "level.hpp"

namespace hovcov::detail {

using Traits = FilteredPowerTraits;  // Epick with a statically filtered power test
using Vb = CGAL::Triangulation_vertex_base_with_info_2<int, Traits, CGAL::Regular_triangulation_vertex_base_2<Traits>>;
using Fb = CGAL::Triangulation_face_base_with_info_2<int, Traits, CGAL::Regular_triangulation_face_base_2<Traits>>;
using RT = CGAL::Regular_triangulation_2<Traits, CGAL::Triangulation_data_structure_2<Vb, Fb>>;

// The per-level arrays of a certified level, leased (scratch_pool.hpp) so that a small level
// reuses the capacity of the last one on its thread; each is reset before it is read.
struct CertifiedScratch {
  ScaledRegion q;
  std::vector<IWeighted> exact;  // enclosures of the exact weighted points, per candidate
  std::vector<char> finite, inside, outside, oriented, edge_status, hidden_status, degenerate, kind,
      degenerate_vertex;
  std::vector<RT::Face_handle> faces;  // finite faces; info() is the index here
  std::vector<I> cx, cy;               // per face: its power centre (scaled by j)
  // Per face, bit e (e < 64): the centre is certainly strictly outside Q's edge e. A bounded
  // power cell whose centres all share a bit lies outside Q, with no clipping to do.
  std::vector<std::uint64_t> outside_edges;
  std::vector<int> degenerate_faces, hull, nbr_start, nbr, fill;
  std::vector<RT::Edge> edges;
  std::vector<std::vector<int>> clip_tags;  // inner capacities kept too
  Points center_of;  // final level: face centres rounded, and whether tight enough
  std::vector<char> tight_of;
};

// A level's triangulation and what its certification found (filled by certify_triangulation).
struct LevelTriangulation {
  LevelTriangulation(const std::vector<RT::Weighted_point>& points, CertifiedScratch& scratch)
      : rt(Traits::for_points(points)), work(scratch) {}
  RT rt;
  std::vector<RT::Vertex_handle> vertex_of;  // per candidate; null for a hidden one
  std::vector<RT::Vertex_handle> hidden;
  CertifiedScratch& work;
  bool warm = false;  // made from the warm start's faces

  // The candidate's triangulation neighbours, ascending.
  std::span<const int> neighbors(int c) const {
    return {work.nbr.data() + work.nbr_start[c], work.nbr.data() + work.nbr_start[c + 1]};
  }
};

// Level 1 between levels (k >= 2), or nullopt when the general path is to decide it.
std::optional<LevelCells> first_level(const LevelInput& in, const ScaledRegion& q);

// The enclosures of the level's exact weighted points (into scratch.exact) and their midpoints,
// the double weighted points the triangulation is built on.
Certified<std::vector<std::pair<RT::Weighted_point, int>>> weighted_midpoints(const LevelInput& in,
                                                                             CertifiedScratch& scratch);

// Builds the triangulation (fresh, or from in.hint_faces) and certifies it for the exact
// weighted points: faces counter-clockwise, hull convex, edges regular, hidden points hidden.
// `points`: the midpoints alone, in candidate order (the RT's traits were made from them).
Certified<> certify_triangulation(const LevelInput& in, const std::vector<std::pair<RT::Weighted_point, int>>& input,
                                  const std::vector<RT::Weighted_point>& points, LevelTriangulation& lt);

// The level's cells on a certified triangulation: interior cells from their centres, boundary
// cells clipped in intervals, what intervals cannot decide exactly; touching pairs.
Certified<LevelCells> certified_cells(const LevelInput& in, LevelTriangulation& lt);

}  // namespace hovcov::detail
