// SPDX-License-Identifier: GPL-3.0-or-later
// Certifies a level's double-precision regular triangulation for the exact weighted points.
// The triangulation is built by CGAL over Epick on the weighted points rounded to double (or
// made from the warm start's faces), then every predicate it rests on is re-evaluated in
// interval arithmetic on enclosures of the exact sums and must come out with the same, certain,
// non-zero sign:
//   - every finite face is counter-clockwise and the hull polygon is strictly convex, so the
//     combinatorial triangulation is a geometric one;
//   - every interior edge is strictly locally regular (its mirror vertex outside the power
//     circle), so the triangulation is the regular triangulation of its vertices, every vertex's
//     power cell has interior and no four weighted points are co-circular;
//   - every hidden point lies strictly inside a face and strictly above its lifted plane.
// The power tests of the last two go first through a semi-static filter (PowerSideFilter), and
// to the intervals only where it is not certain. A warm start must pass the same certificates,
// strictly (no degenerate edge), with the hull also turning exactly once: then it is the
// unique regular triangulation, the one a fresh build finds.
// The certificates are independent per face, edge and hidden point: each writes only its own
// slots, and the first failure in the fixed (serial) order names the reason, so the outcome
// does not depend on the number of threads.
#include <algorithm>
#include <cmath>
#include <numeric>

#include "certified_triangulation.hpp"
#include "for_chunks.hpp"
#include "insert_in_hilbert_order.hpp"
#include "canonical_edges.hpp"
#include "scratch_pool.hpp"
#include "warm_triangulation.hpp"

namespace hovcov::detail {
namespace {

// True when the lifted points of the four candidates are coplanar for every position of the
// sites: the lifted point of a j-set is linear in its indicator vector (sum of (p_t, j|p_t|^2)),
// so this holds iff the indicator vectors, each with a 1 prepended, have rank < 4 (e.g. the
// parallelogram T+{a,b}, T+{c,d}, T+{a,c}, T+{b,d}). Such quadruples are inherent to the k-set
// construction and make the power test exactly zero, which intervals alone cannot certify.
bool identically_coplanar(const Candidates& cand, const int (&ids)[4]) {
  const int j = cand.j;
  std::vector<int> locs;
  for (int id : ids) locs.insert(locs.end(), cand.tuple(id), cand.tuple(id) + j);
  std::sort(locs.begin(), locs.end());
  locs.erase(std::unique(locs.begin(), locs.end()), locs.end());
  const int cols = 1 + static_cast<int>(locs.size());
  std::vector<std::vector<long long>> a(4, std::vector<long long>(cols, 0));
  for (int r = 0; r < 4; ++r) {
    a[r][0] = 1;
    const int* t = cand.tuple(ids[r]);
    for (int i = 0; i < j; ++i)
      ++a[r][1 + (std::lower_bound(locs.begin(), locs.end(), t[i]) - locs.begin())];
  }
  // Fraction-free elimination; entries stay small (counts <= j).
  int rank = 0;
  for (int col = 0; col < cols && rank < 4; ++col) {
    int pivot = -1;
    for (int r = rank; r < 4; ++r)
      if (a[r][col] != 0) pivot = r;
    if (pivot < 0) continue;
    std::swap(a[rank], a[pivot]);
    for (int r = rank + 1; r < 4; ++r) {
      const long long f = a[r][col], g = a[rank][col];
      for (int c = 0; c < cols; ++c) a[r][c] = a[r][c] * g - a[rank][c] * f;
      long long d = 0;
      for (long long v : a[r]) d = std::gcd(d, v < 0 ? -v : v);
      if (d > 1)
        for (long long& v : a[r]) v /= d;
    }
    ++rank;
  }
  return rank < 4;
}

// The triangulation, fresh or the warm start's, with every candidate a vertex or a hidden
// vertex exactly once.
Certified<> triangulate(const LevelInput& in, const std::vector<std::pair<RT::Weighted_point, int>>& input,
                        const std::vector<RT::Weighted_point>& points, LevelTriangulation& lt) {
  const int m = in.candidates.size();
  auto& rt = lt.rt;
  auto& vertex_of = lt.vertex_of;
  auto& hidden = lt.hidden;
  vertex_of.assign(m, RT::Vertex_handle());
  hidden.clear();
  const bool warm = lt.warm = in.hint_faces != nullptr;
  if (warm) {
    // The earlier triangulation; the certificates below decide whether it is this one's.
    if (!triangulation_from_faces(rt, points, *in.hint_faces, vertex_of)) return Fallback{"warm start"};
  } else {
    insert_in_candidate_order(rt, input);
  }
  if (rt.dimension() != 2) return Fallback{"not two-dimensional"};

  // Every candidate must be a vertex or a hidden vertex exactly once.
  std::vector<char> seen(m, 0);
  for (auto v : rt.finite_vertex_handles()) {
    vertex_of[v->info()] = v;
    ++seen[v->info()];
  }
  for (auto it = rt.hidden_vertices_begin(); it != rt.hidden_vertices_end(); ++it) {
    hidden.push_back(RT::Vertex_handle(it));
    ++seen[it->info()];
  }
  for (int c = 0; c < m; ++c)
    if (seen[c] != 1) return Fallback{"candidate merged"};
  return std::monostate{};
}

// Every finite face counter-clockwise, with its power centre and where that lies against Q; the
// hull strictly convex (and, for a warm start, turning once).
Certified<> certify_faces(const LevelInput& in, LevelTriangulation& lt) {
  auto& rt = lt.rt;
  auto& work = lt.work;
  const auto& pos = in.locations.position;
  const auto& exact = work.exact;
  const bool warm = lt.warm;
  auto& faces = work.faces;
  number_faces(rt, faces);
  const int face_count = static_cast<int>(faces.size());
  auto &cx = work.cx, &cy = work.cy;
  reset(cx, face_count), reset(cy, face_count);
  auto& inside = work.inside;    // certainly strictly inside Q
  auto& outside = work.outside;  // certainly outside closed Q
  reset(inside, face_count), reset(outside, face_count);
  // Bit e (e < 64): certainly strictly outside Q's edge e. A bounded power cell whose centres
  // all share a bit lies outside Q, with no clipping to do.
  auto& outside_edges = work.outside_edges;
  reset(outside_edges, face_count);
  auto& oriented = work.oriented;
  reset(oriented, face_count);
  auto& hull = work.hull;
  hull.clear();
  {
    auto vc = rt.incident_vertices(rt.infinite_vertex()), done = vc;
    do hull.push_back(vc->info());
    while (++vc != done);
  }
  for_chunks(in.parallel, face_count, 1024, [&](int begin, int end) {
    CGAL::Protect_FPU_rounding<true> upward;
    for (int fi = begin; fi < end; ++fi) {
      I orientation, x, y;
      face_power_center(in.candidates, pos, exact, faces[fi], orientation, x, y);
      oriented[fi] = certain_sign(orientation) == 1;
      if (!oriented[fi]) continue;
      cx[fi] = x;
      cy[fi] = y;
      const CentreSide where = centre_side(work.q, x, y);
      inside[fi] = where.inside;
      outside[fi] = where.outside;
      outside_edges[fi] = where.outside_edges;
    }
  });
  if (std::find(oriented.begin(), oriented.end(), 0) != oriented.end()) return Fallback{"face orientation"};
  {
    CGAL::Protect_FPU_rounding<true> upward;
    // The hull polygon turns the same way, certainly, at every vertex.
    const std::size_t h = hull.size();
    int turn = 0;
    for (std::size_t i = 0; i < h; ++i) {
      const IWeighted &a = exact[hull[i]], &b = exact[hull[(i + 1) % h]], &c = exact[hull[(i + 2) % h]];
      const int s = certain_sign(orient(a.x, a.y, b.x, b.y, c.x, c.y));
      if (s == 0 || (turn != 0 && s != turn)) return Fallback{"hull convexity"};
      turn = s;
    }
    // A warm start's hull could also turn around more than once (a pentagram turns one way).
    if (warm && !winds_once(h, [&](std::size_t i) {
          const IWeighted &a = exact[hull[i]], &b = exact[hull[(i + 1) % h]];
          const I dy = b.y - a.y, dx = b.x - a.x;
          const int sy = certain_sign(dy), sx = certain_sign(dx);
          if (sy != 0) return int(sy > 0);
          return dy.inf() == 0 && dy.sup() == 0 && sx != 0 ? int(sx > 0) : -1;
        }))
      return Fallback{"warm start"};
  }
  return std::monostate{};
}

// Triangulation neighbours of each candidate, in one array (nbr_start[c] .. nbr_start[c + 1]).
void find_neighbours(const LevelInput& in, LevelTriangulation& lt) {
  const int m = in.candidates.size();
  auto& rt = lt.rt;
  auto& work = lt.work;
  auto& edges = work.edges;
  edges.clear();
  edges.reserve(rt.number_of_vertices() * 3);
  for_each_finite_edge(rt, [&](const RT::Edge& e) { edges.push_back(e); });
  auto &nbr_start = work.nbr_start, &nbr = work.nbr;
  nbr_start.assign(m + 1, 0);
  reset(nbr, 2 * edges.size());
  {
    for (const auto& [f, i] : edges) ++nbr_start[f->vertex(RT::cw(i))->info() + 1], ++nbr_start[f->vertex(RT::ccw(i))->info() + 1];
    std::partial_sum(nbr_start.begin(), nbr_start.end(), nbr_start.begin());
    auto& fill = work.fill;
    fill.assign(nbr_start.begin(), nbr_start.end() - 1);
    for (const auto& [f, i] : edges) {
      const int a = f->vertex(RT::cw(i))->info(), b = f->vertex(RT::ccw(i))->info();
      nbr[fill[a]++] = b;
      nbr[fill[b]++] = a;
    }
  }
  // Ascending, so that the clipping (which takes the axes in this order) does not depend on
  // CGAL's edge order.
  for_chunks(in.parallel, m, 2048, [&](int begin, int end) {
    for (int c = begin; c < end; ++c) std::sort(nbr.begin() + nbr_start[c], nbr.begin() + nbr_start[c + 1]);
  });
}

// Every interior edge strictly locally regular and every hidden point strictly hidden, or
// exactly degenerate (identically coplanar lifted points: their faces go to
// work.degenerate_faces, to be kept away from Q by certified_cells).
Certified<> certify_regularity(const LevelInput& in, LevelTriangulation& lt) {
  auto& rt = lt.rt;
  auto& work = lt.work;
  const auto& exact = work.exact;
  const auto& edges = work.edges;
  const auto& hidden = lt.hidden;
  auto& degenerate_faces = work.degenerate_faces;  // centres shared by exactly degenerate quadruples
  degenerate_faces.clear();
  auto E = [&](RT::Vertex_handle v) -> const IWeighted& { return exact[v->info()]; };
  const PowerSideFilter side_filter = PowerSideFilter::for_enclosures(exact);
  // Per edge / hidden point: 0 certified, 1 exactly degenerate (identically coplanar lifted
  // points), 2.. uncertain.
  enum : char { kCertified = 0, kDegenerate = 1, kUncertain = 2, kHiddenFace = 3, kHiddenLocation = 4 };
  auto& edge_status = work.edge_status;
  edge_status.assign(edges.size(), kCertified);
  for_chunks(in.parallel, static_cast<int>(edges.size()), 1024, [&](int begin, int end) {
    CGAL::Protect_FPU_rounding<true> upward;
    for (int ei = begin; ei < end; ++ei) {
      const auto [f, i] = edges[ei];
      const auto g = f->neighbor(i);
      if (rt.is_infinite(f) || rt.is_infinite(g)) continue;
      const auto mirror = g->vertex(rt.mirror_index(f, i));
      int s = side_filter.sign(f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point(), mirror->point());
      if (s == 0) s = certain_sign(power_side(E(f->vertex(0)), E(f->vertex(1)), E(f->vertex(2)), E(mirror)));
      if (s == -1) continue;
      const int quad[4] = {f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info(), mirror->info()};
      edge_status[ei] = s == 1 || !identically_coplanar(in.candidates, quad) ? kUncertain : kDegenerate;
    }
  });
  for (std::size_t ei = 0; ei < edges.size(); ++ei) {
    if (edge_status[ei] == kUncertain) return Fallback{"edge regularity"};
    if (edge_status[ei] == kDegenerate) {
      // Either diagonal is regular; both faces share one centre, which must be away from Q.
      const auto [f, i] = edges[ei];
      degenerate_faces.push_back(f->info());
      degenerate_faces.push_back(f->neighbor(i)->info());
    }
  }
  auto& hidden_status = work.hidden_status;
  hidden_status.assign(hidden.size(), kCertified);
  for_chunks(in.parallel, static_cast<int>(hidden.size()), 1024, [&](int begin, int end) {
    CGAL::Protect_FPU_rounding<true> upward;
    for (int hi = begin; hi < end; ++hi) {
      const auto hv = hidden[hi];
      const auto f = hv->face();
      char& status = hidden_status[hi];
      if (f == RT::Face_handle() || rt.is_infinite(f)) {
        status = kHiddenFace;
        continue;
      }
      const IWeighted& p = E(hv);
      for (int i = 0; i < 3 && status == kCertified; ++i) {
        const IWeighted &a = E(f->vertex(RT::ccw(i))), &b = E(f->vertex(RT::cw(i)));
        if (certain_sign(orient(a.x, a.y, b.x, b.y, p.x, p.y)) != 1) status = kHiddenLocation;
      }
      if (status != kCertified) continue;
      int s = side_filter.sign(f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point(), hv->point());
      if (s == 0) s = certain_sign(power_side(E(f->vertex(0)), E(f->vertex(1)), E(f->vertex(2)), p));
      if (s == -1) continue;
      const int quad[4] = {f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info(), hv->info()};
      status = s == 1 || !identically_coplanar(in.candidates, quad) ? kUncertain : kDegenerate;
    }
  });
  for (std::size_t hi = 0; hi < hidden.size(); ++hi) {
    if (hidden_status[hi] == kHiddenFace) return Fallback{"hidden point's face"};
    if (hidden_status[hi] == kHiddenLocation) return Fallback{"hidden point location"};
    if (hidden_status[hi] == kUncertain) return Fallback{"hidden point power"};
    // On the face's lifted plane: at most a point cell, at the face's centre, away from Q.
    if (hidden_status[hi] == kDegenerate) degenerate_faces.push_back(hidden[hi]->face()->info());
  }

  // A warm start stands only for a unique triangulation (a degenerate edge could go either way,
  // and a fresh build might take the other diagonal); and only such a level is kept as one.
  if (lt.warm && !degenerate_faces.empty()) return Fallback{"warm start"};
  return std::monostate{};
}

}  // namespace

Certified<std::vector<std::pair<RT::Weighted_point, int>>> weighted_midpoints(const LevelInput& in,
                                                                             CertifiedScratch& work) {
  const int m = in.candidates.size();
  const int j = in.candidates.j;
  const auto& pos = in.locations.position;
  // Enclosures of the exact weighted points, and their midpoints for the double triangulation.
  auto& exact = work.exact;
  reset(exact, m);
  std::vector<std::pair<RT::Weighted_point, int>> input(m);
  auto& finite = work.finite;
  reset(finite, m);
  for_chunks(in.parallel, m, 2048, [&](int begin, int end) {
    CGAL::Protect_FPU_rounding<true> upward;
    for (int c = begin; c < end; ++c) {
      const int* t = in.candidates.tuple(c);
      // w_T = |s|^2 - j sum |p|^2 = |sum d|^2 - j sum |d|^2 with d = p - p_first: the same
      // value, but its cancellation is at the scale of T's spread, not of the coordinates.
      I sx(0), sy(0), dx(0), dy(0), dd(0);
      const I rx(pos[t[0]].x()), ry(pos[t[0]].y());
      for (int i = 0; i < j; ++i) {
        const I x(pos[t[i]].x()), y(pos[t[i]].y());
        sx += x;
        sy += y;
        const I ex = x - rx, ey = y - ry;
        dx += ex;
        dy += ey;
        dd += CGAL::square(ex) + CGAL::square(ey);
      }
      const I w = j == 1 ? I(0) : CGAL::square(dx) + CGAL::square(dy) - j * dd;
      exact[c] = {sx, sy, w};
    }
  });
  // Midpoints in the default rounding mode (outside the upward guard).
  for_chunks(in.parallel, m, 4096, [&](int begin, int end) {
    for (int c = begin; c < end; ++c) {
      const IWeighted& e = exact[c];
      finite[c] = std::isfinite(e.x.inf()) && std::isfinite(e.x.sup()) && std::isfinite(e.y.inf()) &&
                  std::isfinite(e.y.sup()) && std::isfinite(e.w.inf()) && std::isfinite(e.w.sup());
      if (finite[c])
        input[c] = {RT::Weighted_point(RT::Bare_point(CGAL::median(e.x), CGAL::median(e.y)), CGAL::median(e.w)), c};
    }
  });
  if (std::find(finite.begin(), finite.end(), 0) != finite.end()) return Fallback{"non-finite enclosure"};
  return input;
}

Certified<> certify_triangulation(const LevelInput& in, const std::vector<std::pair<RT::Weighted_point, int>>& input,
                                  const std::vector<RT::Weighted_point>& points, LevelTriangulation& lt) {
  if (auto built = triangulate(in, input, points, lt); !built) return built;
  if (auto faces = certify_faces(in, lt); !faces) return faces;
  find_neighbours(in, lt);
  return certify_regularity(in, lt);
}

}  // namespace hovcov::detail
