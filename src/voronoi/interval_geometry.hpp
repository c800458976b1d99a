// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Internal: interval arithmetic on the exact values of a certified level. Enclosures of the
// exact weighted points s_T, w_T, of power centres and of side tests against Q's edges, and the
// canonical order of a triangulation's faces and rings that everything computed from a
// triangulation starts from. In: candidates and locations (level.hpp). Out: intervals whose
// certain_sign is the exact sign, or 0 when it is not certain.
#include <CGAL/Interval_nt.h>

#include <array>
#include <cstdint>
#include <vector>

#include "level.hpp"
#include "power_side_filter.hpp"

namespace hovcov::detail {

// Interval arithmetic without per-operation rounding-mode switches: callers hold a
// CGAL::Protect_FPU_rounding<true> guard.
using I = CGAL::Interval_nt<false>;

inline int certain_sign(const I& v) {
  if (v.inf() > 0) return 1;
  if (v.sup() < 0) return -1;
  return 0;
}

using IWeighted = WeightedEnclosure;

// For sign tests against Q's edges, most often axis-parallel: a product with an exactly zero
// factor is exactly zero when the other factor is finite, and adding or subtracting it changes
// no bound but perhaps the sign of a zero one, which certain_sign does not see. So such terms
// are left out (`small` guards the finiteness of the factor they would multiply).
inline bool is_zero(const I& v) { return v.inf() == 0 && v.sup() == 0; }
inline bool small(const I& v) { return v.inf() > -1e300 && v.sup() < 1e300; }

// qdx (y - qy) - qdy (x - qx): positive when (x, y) is left of Q's edge from (qx, qy) along
// (qdx, qdy); for certain_sign only.
inline I edge_side(const I& qdx, const I& qdy, const I& qx, const I& qy, const I& x, const I& y) {
  if (is_zero(qdy) && small(x)) return qdx * (y - qy);
  if (is_zero(qdx) && small(y)) return -(qdy * (x - qx));
  return qdx * (y - qy) - qdy * (x - qx);
}

// The certain sign of edge_side. Along an axis (an exactly zero component: both ends' other
// coordinate is then one point c) it is the edge's direction times the side of c the interval
// lies on: two comparisons, where the products could also round a tiny difference to zero.
inline int edge_sign(const I& qdx, const I& qdy, const I& qx, const I& qy, const I& x, const I& y) {
  auto side_of_point = [](const I& v, double c) { return v.inf() > c ? 1 : v.sup() < c ? -1 : 0; };
  if (is_zero(qdy))
    if (const int d = certain_sign(qdx)) return d * side_of_point(y, qy.inf());
  if (is_zero(qdx))
    if (const int d = certain_sign(qdy)) return -d * side_of_point(x, qx.inf());
  return certain_sign(edge_side(qdx, qdy, qx, qy, x, y));
}

// A face's vertex infos (candidates) counter-clockwise from the smallest. Everything computed
// from a face or a vertex's ring starts from here, so the results depend only on the
// triangulation, not on how CGAL happens to store it (a warm-started level stores it otherwise).
template <class FaceHandle>
std::array<int, 3> canonical_face(const FaceHandle& f) {
  const int a = f->vertex(0)->info(), b = f->vertex(1)->info(), c = f->vertex(2)->info();
  if (a < b && a < c) return {a, b, c};
  if (b < c) return {b, c, a};
  return {c, a, b};
}

// The face of v's ring at which its outlines start: the one whose vertex after v
// (counter-clockwise) has the smallest info, among finite faces (v's ring is all finite for the
// bounded cells this is used for).
template <class Tr>
typename Tr::Face_handle ring_start(const Tr& tr, typename Tr::Vertex_handle v) {
  auto fc = tr.incident_faces(v), done = fc;
  typename Tr::Face_handle best;
  int best_info = 0;
  do {
    if (tr.is_infinite(fc)) continue;
    const int u = fc->vertex(Tr::ccw(fc->index(v)))->info();
    if (best == typename Tr::Face_handle() || u < best_info) best = fc, best_info = u;
  } while (++fc != done);
  return best;
}

inline I orient(const I& ax, const I& ay, const I& bx, const I& by, const I& cx, const I& cy) {
  return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
}

// The determinant of CGAL's power_side_of_oriented_power_circleC2(p, q, r, t).
inline I power_side(const IWeighted& p, const IWeighted& q, const IWeighted& r, const IWeighted& t) {
  const I dpx = p.x - t.x, dpy = p.y - t.y, dpz = CGAL::square(dpx) + CGAL::square(dpy) - p.w + t.w;
  const I dqx = q.x - t.x, dqy = q.y - t.y, dqz = CGAL::square(dqx) + CGAL::square(dqy) - q.w + t.w;
  const I drx = r.x - t.x, dry = r.y - t.y, drz = CGAL::square(drx) + CGAL::square(dry) - r.w + t.w;
  return dpx * (dqy * drz - dqz * dry) - dpy * (dqx * drz - dqz * drx) + dpz * (dqx * dry - dqy * drx);
}

// s_u - s_c from the tuples, so that their common members cancel exactly.
[[gnu::always_inline]] inline void tuple_difference(const Candidates& cand, const Points& pos, int u, int c, I& ex, I& ey) {
  const int j = cand.j;
  const int *a = cand.tuple(u), *b = cand.tuple(c);
  ex = I(0), ey = I(0);
  int i = 0, k = 0;
  while (i < j || k < j) {
    if (k == j || (i < j && a[i] < b[k])) {
      ex += pos[a[i]].x(), ey += pos[a[i]].y(), ++i;
    } else if (i == j || b[k] < a[i]) {
      ex -= pos[b[k]].x(), ey -= pos[b[k]].y(), ++k;
    } else {
      ++i, ++k;
    }
  }
}

// Power centre of candidates a, b, c relative to s_a (CGAL's weighted_circumcenterC2 translated
// to a), with s_b - s_a and s_c - s_a taken from the tuples; also their orientation.
[[gnu::always_inline]] inline void local_power_center(const Candidates& cand, const Points& pos, const std::vector<IWeighted>& w, int a,
                        int b, int c, I& orientation, I& x, I& y) {
  I qx, qy, rx, ry;
  tuple_difference(cand, pos, b, a, qx, qy);
  tuple_difference(cand, pos, c, a, rx, ry);
  const I da = CGAL::square(qx) + CGAL::square(qy) - (w[b].w - w[a].w);
  const I db = CGAL::square(rx) + CGAL::square(ry) - (w[c].w - w[a].w);
  orientation = qx * ry - qy * rx;
  const I den = 2 * orientation;
  x = (da * ry - db * qy) / den;
  y = (db * qx - da * rx) / den;
}

// Q scaled by j, in intervals, with its edge vectors d (Q's edge i runs from (x, y)[i] along
// (dx, dy)[i]).
struct ScaledRegion {
  std::vector<I> x, y, dx, dy;
};

// The power centre (x, y) of a triangulation face, scaled by j, and the orientation of its three
// candidates, computed from the canonical first corner.
template <class FaceHandle>
void face_power_center(const Candidates& cand, const Points& pos, const std::vector<IWeighted>& w,
                       const FaceHandle& f, I& orientation, I& x, I& y) {
  const auto [a, b, c] = canonical_face(f);
  local_power_center(cand, pos, w, a, b, c, orientation, x, y);
  x += w[a].x;
  y += w[a].y;
}

// Where a power centre (x, y), scaled by j like Q, lies against Q: certainly strictly inside,
// certainly outside the closed Q, and bit e (e < 64) set when certainly strictly outside edge
// e. A bounded power cell whose centres all share a bit lies outside Q, with no clipping.
struct CentreSide {
  bool inside = true, outside = false;
  std::uint64_t outside_edges = 0;
};
inline CentreSide centre_side(const ScaledRegion& q, const I& x, const I& y) {
  CentreSide c;
  for (std::size_t i = 0; i < q.x.size(); ++i) {
    // One orientation per edge of Q decides both inside and outside.
    const int side = edge_sign(q.dx[i], q.dy[i], q.x[i], q.y[i], x, y);
    c.inside &= side == 1;
    if (side == -1) {
      c.outside = true;
      if (i < 64) c.outside_edges |= std::uint64_t{1} << i;
    }
    if (!c.inside && c.outside && i >= 63) break;
  }
  return c;
}

// The triangulation's finite faces in `faces`, each face's info() its index there (-1 for the
// infinite ones).
template <class Tr>
void number_faces(Tr& tr, std::vector<typename Tr::Face_handle>& faces) {
  faces.clear();
  faces.reserve(tr.number_of_faces());
  for (auto f : tr.all_face_handles()) f->info() = -1;
  for (auto f : tr.finite_face_handles()) {
    f->info() = static_cast<int>(faces.size());
    faces.push_back(f);
  }
}

}  // namespace hovcov::detail
