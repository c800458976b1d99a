// SPDX-License-Identifier: GPL-3.0-or-later
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cstdint>
#include <numeric>

#include "canonical_edges.hpp"
#include "certified_triangulation.hpp"
#include "for_chunks.hpp"
#include "warm_triangulation.hpp"

namespace hovcov::detail {

// Level 1 between levels (k >= 2): the Delaunay triangulation of the distinct locations, by
// CGAL's plain Delaunay triangulation, about half the cost of the regular one. Epick's
// predicates are exact on the given doubles, so the triangulation needs no interval certificate,
// only the absence of ties, checked exactly: no four co-circular sites, no three collinear
// consecutive hull sites. nullopt otherwise (and for collinear input): the general path decides.
std::optional<LevelCells> first_level(const LevelInput& in, const ScaledRegion& q) {
  using K = CGAL::Epick;
  using Vb1 = CGAL::Triangulation_vertex_base_with_info_2<int, K>;
  using Fb1 = CGAL::Triangulation_face_base_with_info_2<int, K>;
  using DT = CGAL::Delaunay_triangulation_2<K, CGAL::Triangulation_data_structure_2<Vb1, Fb1>>;
  const auto& pos = in.locations.position;
  const int m = in.candidates.size();
  DT dt;
  std::vector<DT::Vertex_handle> vertex_of(m);
  const bool warm = in.hint_faces != nullptr;
  if (warm) {
    // The earlier triangulation is the Delaunay one of these sites iff it is a triangulation
    // (every face counter-clockwise, the hull convex and turning once) whose every interior edge
    // is strictly locally Delaunay; all exact on the given doubles.
    std::vector<K::Point_2> points;
    points.reserve(m);
    for (int c = 0; c < m; ++c) points.emplace_back(pos[c].x(), pos[c].y());
    if (!triangulation_from_faces(dt, points, *in.hint_faces, vertex_of)) return std::nullopt;
    for (auto f : dt.finite_face_handles())
      if (CGAL::orientation(f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point()) != CGAL::LEFT_TURN)
        return std::nullopt;
  } else {
    // The locations are numbered along a Hilbert curve (group_locations): their own order.
    DT::Face_handle hint;
    for (int c = 0; c < m; ++c) {
      const auto v = dt.insert(K::Point_2(pos[c].x(), pos[c].y()), hint);
      v->info() = c;
      vertex_of[c] = v;
      hint = v->face();
    }
  }
  if (dt.dimension() != 2 || static_cast<int>(dt.number_of_vertices()) != m) return std::nullopt;
  bool regular = true;
  for_each_finite_edge(dt, [&](const DT::Edge& e) {
    const auto [f, i] = e;
    const auto g = f->neighbor(i);
    if (!regular || dt.is_infinite(f) || dt.is_infinite(g)) return;
    const auto side = dt.side_of_oriented_circle(f, g->vertex(dt.mirror_index(f, i))->point());
    if (side == CGAL::ON_ORIENTED_BOUNDARY || (warm && side != CGAL::ON_NEGATIVE_SIDE)) regular = false;
  });
  if (!regular) return std::nullopt;
  {
    std::vector<DT::Vertex_handle> hull;
    auto vc = dt.incident_vertices(dt.infinite_vertex()), done = vc;
    do hull.push_back(vc);
    while (++vc != done);
    const std::size_t h = hull.size();
    CGAL::Orientation turn = CGAL::COLLINEAR;
    for (std::size_t i = 0; i < h; ++i) {
      const auto o = CGAL::orientation(hull[i]->point(), hull[(i + 1) % h]->point(), hull[(i + 2) % h]->point());
      if (o == CGAL::COLLINEAR || (warm && turn != CGAL::COLLINEAR && o != turn)) return std::nullopt;
      turn = o;
    }
    // The sign of a difference of doubles is their comparison, exactly.
    if (warm && !winds_once(h, [&](std::size_t i) {
          const auto &a = hull[i]->point(), &b = hull[(i + 1) % h]->point();
          return b.y() != a.y() ? int(b.y() > a.y()) : int(b.x() > a.x());
        }))
      return std::nullopt;
  }
  // Circumcentres certainly strictly inside Q, in intervals.
  std::vector<IWeighted> exact(m);
  for (int c = 0; c < m; ++c) exact[c] = {I(pos[c].x()), I(pos[c].y()), I(0)};
  std::vector<DT::Face_handle> faces;
  number_faces(dt, faces);
  const int face_count = static_cast<int>(faces.size());
  std::vector<char> inside(face_count, 0);
  // Bit e (e < 64): the circumcentre is certainly strictly outside Q's edge e (as in
  // certified_level: a bounded cell whose centres share a bit lies outside Q).
  std::vector<std::uint64_t> outside_edges(face_count, 0);
  for_chunks(in.parallel, face_count, 1024, [&](int begin, int end) {
    CGAL::Protect_FPU_rounding<true> upward;
    for (int fi = begin; fi < end; ++fi) {
      I orientation, x, y;
      face_power_center(in.candidates, pos, exact, faces[fi], orientation, x, y);
      if (certain_sign(orientation) != 1) continue;  // neither inside nor outside
      const CentreSide where = centre_side(q, x, y);
      inside[fi] = where.inside;
      outside_edges[fi] = where.outside_edges;
    }
  });
  LevelCells out;
  if (in.record) {
    out.faces.resize(3 * faces.size());
    for (std::size_t fi = 0; fi < faces.size(); ++fi) {
      const auto t = canonical_face(faces[fi]);
      std::copy(t.begin(), t.end(), out.faces.begin() + 3 * fi);
    }
  }
  out.has_cell.assign(m, 1);
  out.interior.assign(m, 0);
  // Neighbour lists in one array: sizes from the edges, then each list filled and sorted.
  Lists& nb = out.empty_circle_neighbors;
  nb.start.assign(m + 1, 0);
  for_each_finite_edge(dt, [&](const DT::Edge& e) {
    ++nb.start[e.first->vertex(DT::cw(e.second))->info() + 1], ++nb.start[e.first->vertex(DT::ccw(e.second))->info() + 1];
  });
  std::partial_sum(nb.start.begin(), nb.start.end(), nb.start.begin());
  nb.list.resize(nb.start[m]);
  for_chunks(in.parallel, m, 1024, [&](int begin, int end) {
    for (int c = begin; c < end; ++c) {
      const auto v = vertex_of[c];
      // A superset of the cells in Q: all but the bounded cells certainly outside it (which a
      // region holding only some of the sites, such as one part of a split build, has many of).
      bool interior = true, bounded = true;
      std::uint64_t outside_all = ~std::uint64_t{0};
      auto fc = dt.incident_faces(v), done = fc;
      do {
        if (fc->info() < 0) {
          interior = bounded = false;
          break;
        }
        interior &= inside[fc->info()] != 0;
        outside_all &= outside_edges[fc->info()];
      } while (++fc != done);
      out.interior[c] = interior;
      if (bounded && outside_all != 0) out.has_cell[c] = 0;
      int* out_nb = nb.list.data() + nb.start[c];
      auto vc = dt.incident_vertices(v), vdone = vc;
      do
        if (!dt.is_infinite(vc)) *out_nb++ = vc->info();
      while (++vc != vdone);
      std::sort(nb.list.data() + nb.start[c], out_nb);
    }
  });
  return out;
}

}  // namespace hovcov::detail
