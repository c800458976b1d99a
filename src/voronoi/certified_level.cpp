// Fast path of a level. The regular triangulation is built by CGAL over Epick on the weighted
// points rounded to double, then certified for the exact weighted points: every predicate the
// triangulation rests on is re-evaluated in interval arithmetic on enclosures of the exact sums
// and must come out with the same, certain, non-zero sign:
//   - every finite face is counter-clockwise and the hull polygon is strictly convex, so the
//     combinatorial triangulation is a geometric one;
//   - every interior edge is strictly locally regular (its mirror vertex outside the power
//     circle), so the triangulation is the regular triangulation of its vertices, every vertex's
//     power cell has interior and no four weighted points are co-circular;
//   - every hidden point lies strictly inside a face and strictly above its lifted plane.
// The power tests of the last two go first through a semi-static filter (PowerSideFilter: one
// double evaluation on the triangulation's points with one error bound per level), and to the
// intervals only where it is not certain.
// Cells whose power centres are certainly strictly inside Q are exact as they stand; the other
// cells are clipped to Q in intervals (a bounded cell's own polygon by Q's edges, a hull cell Q
// by its axes), and exactly (Epeck) where a sign is uncertain. Any uncertain certificate makes
// the level fall back to the exact path. Level 1 between levels is CGAL's plain Delaunay
// triangulation instead (first_level: exact predicates on the sites themselves).
// Warm start (LevelInput::hint_faces): the triangulation is made from an earlier build's faces
// (triangulation_from_faces, no insertion) and must pass the same certificates, strictly (no
// degenerate edge), with the hull also turning exactly once: then it is the unique regular
// (Delaunay) triangulation, the one a fresh build finds. Everything computed from it starts
// from canonical faces and rings (canonical_face, ring_start, sorted neighbours), so both give
// the same bits.
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Interval_nt.h>
#include <CGAL/Regular_triangulation_2.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <span>

#include "epeck_power.hpp"
#include "filtered_power_traits.hpp"
#include "for_chunks.hpp"
#include "insert_in_hilbert_order.hpp"
#include "power_side_filter.hpp"
#include "scratch_pool.hpp"
#include "hovcov/config.hpp"
#include "hovcov/geometry/convex_polygon.hpp"

namespace hovcov::detail {
namespace {

using Traits = FilteredPowerTraits;  // Epick with a statically filtered power test
using Vb = CGAL::Triangulation_vertex_base_with_info_2<int, Traits, CGAL::Regular_triangulation_vertex_base_2<Traits>>;
using Fb = CGAL::Triangulation_face_base_with_info_2<int, Traits, CGAL::Regular_triangulation_face_base_2<Traits>>;
using RT = CGAL::Regular_triangulation_2<Traits, CGAL::Triangulation_data_structure_2<Vb, Fb>>;

// Interval arithmetic without per-operation rounding-mode switches: callers hold a
// CGAL::Protect_FPU_rounding<true> guard.
using I = CGAL::Interval_nt<false>;

int certain_sign(const I& v) {
  if (v.inf() > 0) return 1;
  if (v.sup() < 0) return -1;
  return 0;
}

using IWeighted = WeightedEnclosure;

// For sign tests against Q's edges, most often axis-parallel: a product with an exactly zero
// factor is exactly zero when the other factor is finite, and adding or subtracting it changes
// no bound but perhaps the sign of a zero one, which certain_sign does not see. So such terms
// are left out (`small` guards the finiteness of the factor they would multiply).
bool is_zero(const I& v) { return v.inf() == 0 && v.sup() == 0; }
bool small(const I& v) { return v.inf() > -1e300 && v.sup() < 1e300; }

// qdx (y - qy) - qdy (x - qx): positive when (x, y) is left of Q's edge from (qx, qy) along
// (qdx, qdy); for certain_sign only.
I edge_side(const I& qdx, const I& qdy, const I& qx, const I& qy, const I& x, const I& y) {
  if (is_zero(qdy) && small(x)) return qdx * (y - qy);
  if (is_zero(qdx) && small(y)) return -(qdy * (x - qx));
  return qdx * (y - qy) - qdy * (x - qx);
}

// The certain sign of edge_side. Along an axis (an exactly zero component: both ends' other
// coordinate is then one point c) it is the edge's direction times the side of c the interval
// lies on: two comparisons, where the products could also round a tiny difference to zero.
int edge_sign(const I& qdx, const I& qdy, const I& qx, const I& qy, const I& x, const I& y) {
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

I orient(const I& ax, const I& ay, const I& bx, const I& by, const I& cx, const I& cy) {
  return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
}

// The determinant of CGAL's power_side_of_oriented_power_circleC2(p, q, r, t).
I power_side(const IWeighted& p, const IWeighted& q, const IWeighted& r, const IWeighted& t) {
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

// A line n . y = h in coordinates y = x - s_c local to the clipped cell.
struct ILine {
  I nx, ny, h;
};

struct IVertex {
  I x, y;  // local coordinates
  Tags tags;
};

// Buffers of interval_clip, reused across the calls of one chunk (one per boundary cell).
struct ClipScratch {
  std::vector<ILine> q_edge, axis_of;
  std::vector<IVertex> poly, next;  // poly: the result
  std::vector<int> side;
};

// Q's edges as lines local to s_c (wc): Q lies to the left of edge i, n . y > h with n its left
// normal.
void local_q_edges(const std::vector<I>& qx, const std::vector<I>& qy, const IWeighted& wc, std::vector<ILine>& q_edge) {
  const int nq = static_cast<int>(qx.size());
  q_edge.resize(nq);
  for (int i = 0; i < nq; ++i) {
    const int i1 = (i + 1) % nq;
    const I ax = qx[i] - wc.x, ay = qy[i] - wc.y;
    const I nx = -(qy[i1] - qy[i]), ny = qx[i1] - qx[i];
    q_edge[i] = {nx, ny, nx * ax + ny * ay};
  }
}

// How a line splits a polygon whose every vertex is on a certain side of it.
enum class Split { uncertain, none_in, all_in, crossed };

// The certain side (+1 in, -1 out) of every vertex of `poly`, by the interval `inside(v)`, into
// `side`; uncertain when one is a vertex on (or too near) the line.
template <class Inside>
Split split_by(const std::vector<IVertex>& poly, const Inside& inside, std::vector<int>& side) {
  side.clear();
  bool any_in = false, any_out = false;
  for (const auto& v : poly) {
    const int sign = certain_sign(inside(v));
    if (sign == 0) return Split::uncertain;
    side.push_back(sign);
    any_in |= sign > 0;
    any_out |= sign < 0;
  }
  if (!any_in) return Split::none_in;
  return any_out ? Split::crossed : Split::all_in;
}

// True when the convex polygon (vertices ccw) certainly has positive area.
bool certainly_positive_area(const std::vector<IVertex>& poly) {
  for (std::size_t i = 1; i + 1 < poly.size(); ++i)
    if (certain_sign(orient(poly[0].x, poly[0].y, poly[i].x, poly[i].y, poly[i + 1].x, poly[i + 1].y)) > 0)
      return true;
  return false;
}

// Q ∩ power cell of c, decided with interval arithmetic: every side test must be certain. The
// result (in s.poly) matches clip_power_cell (same vertices, same tags); false when a test is
// uncertain. Runs under the caller's upward-rounding guard. `empty` is set when the cell has no
// interior.
bool interval_clip(const LevelInput& in, const std::vector<IWeighted>& exact, const std::vector<I>& qx,
                   const std::vector<I>& qy, int c, std::span<const int> neighbors, ClipScratch& s,
                   bool& empty) {
  empty = false;
  const IWeighted& wc = exact[c];
  const int nq = static_cast<int>(qx.size());
  auto& q_edge = s.q_edge;
  auto& axis_of = s.axis_of;
  auto& poly = s.poly;
  auto& next = s.next;
  auto& side = s.side;
  local_q_edges(qx, qy, wc, q_edge);
  poly.clear();
  for (int i = 0; i < nq; ++i) poly.push_back({qx[i] - wc.x, qy[i] - wc.y, {-1 - ((i + nq - 1) % nq), -1 - i}});
  axis_of.resize(neighbors.size());
  auto line_of_tag = [&](int t, std::size_t& slot) -> const ILine* {
    if (t < 0) return &q_edge[-1 - t];
    for (slot = 0; slot < neighbors.size(); ++slot)
      if (neighbors[slot] == t) return &axis_of[slot];
    return nullptr;
  };
  auto intersect = [](const ILine& a, const ILine& b, I& x, I& y) {
    const I det = a.nx * b.ny - a.ny * b.nx;
    if (certain_sign(det) == 0) return false;
    x = (a.h * b.ny - b.h * a.ny) / det;
    y = (a.nx * b.h - b.nx * a.h) / det;
    return true;
  };
  for (std::size_t slot_u = 0; slot_u < neighbors.size(); ++slot_u) {
    const int u = neighbors[slot_u];
    I ex, ey;
    tuple_difference(in.candidates, in.locations.position, u, c, ex, ey);
    // pow_c(x) <= pow_u(x)  <=>  2 y.e <= |e|^2 - (w_u - w_c)
    const ILine axis{2 * ex, 2 * ey, CGAL::square(ex) + CGAL::square(ey) - (exact[u].w - wc.w)};
    axis_of[slot_u] = axis;
    const Split split = split_by(poly, [&](const IVertex& v) { return axis.h - axis.nx * v.x - axis.ny * v.y; }, side);
    if (split == Split::uncertain) return false;
    if (split == Split::none_in) {
      empty = true;
      poly.clear();
      return true;
    }
    if (split == Split::all_in) continue;
    next.clear();
    const std::size_t m = poly.size();
    for (std::size_t i = 0; i < m; ++i) {
      const std::size_t i1 = (i + 1) % m;
      if (side[i] > 0) next.push_back(poly[i]);
      if (side[i] != side[i1]) {
        const ILine* edge = nullptr;
        std::size_t slot = 0;
        for (int t : poly[i].tags)
          if (std::find(poly[i1].tags.begin(), poly[i1].tags.end(), t) != poly[i1].tags.end()) {
            edge = line_of_tag(t, slot);
            break;
          }
        IVertex v;
        if (edge == nullptr || !intersect(*edge, axis, v.x, v.y)) return false;
        for (int t : poly[i].tags)
          if (std::find(poly[i1].tags.begin(), poly[i1].tags.end(), t) != poly[i1].tags.end()) v.tags.push_back(t);
        v.tags.push_back(u);
        next.push_back(std::move(v));
      }
    }
    std::swap(poly, next);
  }
  return certainly_positive_area(poly);
}

// The same polygon as interval_clip for a bounded power cell, found the other way round: the
// cell's own polygon (its face centres, ccw, each tagged with the two neighbours whose axes
// meet there) clipped by Q's few edges instead of Q clipped by every neighbour's axis. Centres
// come in scaled coordinates (cx, cy); the result is in coordinates local to s_c, like
// interval_clip's. Same contract: false when a side test is uncertain, `empty` when no interior.
bool clip_cell_to_q(const LevelInput& in, const std::vector<IWeighted>& exact, const std::vector<I>& qx,
                    const std::vector<I>& qy, int c, const std::vector<IVertex>& cell, ClipScratch& s,
                    bool& empty) {
  empty = false;
  const IWeighted& wc = exact[c];
  const int nq = static_cast<int>(qx.size());
  auto& q_edge = s.q_edge;
  auto& poly = s.poly;
  auto& next = s.next;
  auto& side = s.side;
  local_q_edges(qx, qy, wc, q_edge);
  poly = cell;
  auto line_of_tag = [&](int t, ILine& line) {
    if (t < 0) {
      line = q_edge[-1 - t];
      return;
    }
    I ex, ey;
    tuple_difference(in.candidates, in.locations.position, t, c, ex, ey);
    line = {2 * ex, 2 * ey, CGAL::square(ex) + CGAL::square(ey) - (exact[t].w - wc.w)};
  };
  for (int e = 0; e < nq; ++e) {
    const ILine& edge = q_edge[e];
    // (The terms with a zero normal component left out, as in edge_side: for certain_sign only.)
    const Split split = split_by(poly, [&](const IVertex& v) {
      if (is_zero(edge.nx) && small(v.x)) return edge.ny * v.y - edge.h;
      if (is_zero(edge.ny) && small(v.y)) return edge.nx * v.x - edge.h;
      return edge.nx * v.x + edge.ny * v.y - edge.h;
    }, side);
    if (split == Split::uncertain) return false;
    if (split == Split::none_in) {
      empty = true;
      poly.clear();
      return true;
    }
    if (split == Split::all_in) continue;
    next.clear();
    const std::size_t m = poly.size();
    for (std::size_t i = 0; i < m; ++i) {
      const std::size_t i1 = (i + 1) % m;
      if (side[i] > 0) next.push_back(poly[i]);
      if (side[i] == side[i1]) continue;
      int common = 0;
      bool found = false;
      for (int t : poly[i].tags)
        if (std::find(poly[i1].tags.begin(), poly[i1].tags.end(), t) != poly[i1].tags.end()) {
          common = t;
          found = true;
          break;
        }
      if (!found) return false;
      ILine line;
      line_of_tag(common, line);
      const I det = line.nx * edge.ny - line.ny * edge.nx;
      if (certain_sign(det) == 0) return false;
      IVertex v;
      v.x = (line.h * edge.ny - edge.h * line.ny) / det;
      v.y = (line.nx * edge.h - edge.nx * line.h) / det;
      v.tags = {common, -1 - e};
      next.push_back(std::move(v));
    }
    std::swap(poly, next);
  }
  return certainly_positive_area(poly);
}

// Warm start: makes the empty triangulation `tr` the one with the given finite faces
// (LevelStructure::faces over `points`), its hull closed by infinite faces, vertex infos the
// point indices. False when the faces are not a closed-up triangulated disk that uses every
// point once (then `tr` is to be discarded). Only the combinatorics is built here; that it is
// the right triangulation is for the caller's certificates.
template <class Tr, class Point>
bool triangulation_from_faces(Tr& tr, const std::vector<Point>& points, const std::vector<int>& faces,
                              std::vector<typename Tr::Vertex_handle>& vertex_of) {
  using VH = typename Tr::Vertex_handle;
  using FH = typename Tr::Face_handle;
  const int m = static_cast<int>(points.size());
  const int nf = static_cast<int>(faces.size() / 3);
  if (m < 3 || nf == 0 || faces.size() % 3 != 0) return false;
  for (int v : faces)
    if (v < 0 || v >= m) return false;
  // The finite faces' directed edges (face f's edge i runs from corner i+1 to corner i+2),
  // bucketed by their first vertex: a twin is found among its second vertex's few edges.
  constexpr int next[5] = {0, 1, 2, 0, 1};
  auto corner = [&](int f, int i) { return faces[3 * f + next[i]]; };
  struct Out {
    int to, face_edge;  // 3 f + i
  };
  std::vector<int> start(m + 1, 0);
  std::vector<Out> edge(3 * static_cast<std::size_t>(nf));
  for (int v : faces) ++start[v + 1];  // every corner starts one edge of its face
  std::partial_sum(start.begin(), start.end(), start.begin());
  {
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (int f = 0; f < nf; ++f)
      for (int i = 0; i < 3; ++i) edge[fill[corner(f, i + 1)]++] = {corner(f, i + 2), 3 * f + i};
  }
  auto twin = [&](int f, int i) {  // the finite face-edge from corner i+2 to corner i+1, or -1
    const int a = corner(f, i + 2), b = corner(f, i + 1);
    int found = -1;
    for (int e = start[a]; e < start[a + 1]; ++e)
      if (edge[e].to == b) {
        if (found >= 0) return -2;  // an edge twice the same way: no surface
        found = edge[e].face_edge;
      }
    return found;
  };
  // Hull edges (no twin) a -> b, each closed by the infinite face (inf, b, a); its other two
  // neighbours are the infinite faces of the hull edges ending at a and starting at b.
  std::vector<int> twin_of(3 * static_cast<std::size_t>(nf));
  std::vector<int> hull_from(m, -1), hull_to(m, -1);  // infinite face of the hull edge from / to v
  int hull = 0;
  for (int f = 0; f < nf; ++f)
    for (int i = 0; i < 3; ++i) {
      const int t = twin(f, i);
      if (t == -2) return false;
      twin_of[3 * f + i] = t;
      if (t >= 0) continue;
      const int a = corner(f, i + 1), b = corner(f, i + 2);
      if (hull_from[a] >= 0 || hull_to[b] >= 0) return false;  // the hull is no simple cycle
      hull_from[a] = hull_to[b] = hull++;
      twin_of[3 * f + i] = -1 - (hull - 1);
    }
  // A sphere (the disk closed by the infinite vertex): V - E + F = 2 with E = 3F/2.
  if (2 * (m + 1) != nf + hull + 4) return false;
  auto& tds = tr.tds();
  const VH inf = tr.infinite_vertex();
  vertex_of.assign(m, VH());
  for (int c = 0; c < m; ++c) {
    vertex_of[c] = tds.create_vertex();
    vertex_of[c]->set_point(points[c]);
    vertex_of[c]->info() = c;
  }
  tds.set_dimension(2);
  std::vector<FH> finite(nf), infinite(hull);
  for (int f = 0; f < nf; ++f)
    finite[f] = tds.create_face(vertex_of[corner(f, 0)], vertex_of[corner(f, 1)], vertex_of[corner(f, 2)]);
  std::vector<int> hull_a(hull);  // the hull edge's first vertex
  for (int f = 0; f < nf; ++f)
    for (int i = 0; i < 3; ++i) {
      const int t = twin_of[3 * f + i];
      if (t >= 0) {
        finite[f]->set_neighbor(i, finite[t / 3]);
        continue;
      }
      const int h = -1 - t, a = corner(f, i + 1), b = corner(f, i + 2);
      hull_a[h] = a;
      infinite[h] = tds.create_face(inf, vertex_of[b], vertex_of[a]);
      infinite[h]->set_neighbor(0, finite[f]);
      finite[f]->set_neighbor(i, infinite[h]);
    }
  for (int h = 0; h < hull; ++h) {
    const int a = hull_a[h], b = infinite[h]->vertex(1)->info();
    if (hull_to[a] < 0 || hull_from[b] < 0) return false;
    infinite[h]->set_neighbor(1, infinite[hull_to[a]]);
    infinite[h]->set_neighbor(2, infinite[hull_from[b]]);
  }
  for (int f = 0; f < nf; ++f)
    for (int i = 0; i < 3; ++i) finite[f]->vertex(i)->set_face(finite[f]);
  if (hull == 0) return false;
  inf->set_face(infinite[0]);
  for (int c = 0; c < m; ++c)
    if (vertex_of[c]->face() == FH()) return false;
  return true;
}

// True when the closed polygon whose edge vectors are given (dx[i], dy[i] as certain-sign
// tests) turns around once: its edge directions pass from the lower to the upper half-plane
// exactly once. A polygon whose every turn has one sign is convex iff so (a pentagram is not).
// `upper(i)`: 1 upper, 0 lower, -1 uncertain.
template <class Upper>
bool winds_once(std::size_t h, const Upper& upper) {
  int changes = 0, first = upper(0), previous = first;
  if (first < 0) return false;
  for (std::size_t i = 1; i <= h; ++i) {
    const int u = i == h ? first : upper(i);
    if (u < 0) return false;
    changes += u != previous;
    previous = u;
  }
  return changes == 2;
}

// Level 1 between levels (k >= 2): the Delaunay triangulation of the distinct locations, by
// CGAL's plain Delaunay triangulation, about half the cost of the regular one. Epick's
// predicates are exact on the given doubles, so the triangulation needs no interval certificate,
// only the absence of ties, checked exactly: no four co-circular sites, no three collinear
// consecutive hull sites. nullopt otherwise (and for collinear input): the general path decides.
std::optional<LevelCells> first_level(const LevelInput& in, const std::vector<I>& qx, const std::vector<I>& qy,
                                      const std::vector<I>& qdx, const std::vector<I>& qdy) {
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
  for (const auto& [f, i] : dt.finite_edges()) {
    const auto g = f->neighbor(i);
    if (dt.is_infinite(f) || dt.is_infinite(g)) continue;
    const auto side = dt.side_of_oriented_circle(f, g->vertex(dt.mirror_index(f, i))->point());
    if (side == CGAL::ON_ORIENTED_BOUNDARY || (warm && side != CGAL::ON_NEGATIVE_SIDE)) return std::nullopt;
  }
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
  faces.reserve(dt.number_of_faces());
  for (auto f : dt.all_face_handles()) f->info() = -1;
  for (auto f : dt.finite_face_handles()) {
    f->info() = static_cast<int>(faces.size());
    faces.push_back(f);
  }
  const int face_count = static_cast<int>(faces.size());
  std::vector<char> inside(face_count, 0);
  // Bit e (e < 64): the circumcentre is certainly strictly outside Q's edge e (as in
  // certified_level: a bounded cell whose centres share a bit lies outside Q).
  std::vector<std::uint64_t> outside_edges(face_count, 0);
  for_chunks(in.parallel, face_count, 1024, [&](int begin, int end) {
    CGAL::Protect_FPU_rounding<true> upward;
    for (int fi = begin; fi < end; ++fi) {
      const auto [a, b, c] = canonical_face(faces[fi]);
      I orientation, x, y;
      local_power_center(in.candidates, pos, exact, a, b, c, orientation, x, y);
      x += exact[a].x;
      y += exact[a].y;
      const bool oriented = certain_sign(orientation) == 1;
      bool in_q = oriented;
      std::uint64_t mask = 0;
      for (std::size_t i = 0; i < qx.size() && oriented; ++i) {
        const int side = edge_sign(qdx[i], qdy[i], qx[i], qy[i], x, y);
        in_q &= side == 1;
        if (side == -1 && i < 64) mask |= std::uint64_t{1} << i;
      }
      inside[fi] = in_q;
      outside_edges[fi] = mask;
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
  for (const auto& [f, i] : dt.finite_edges())
    ++nb.start[f->vertex(DT::cw(i))->info() + 1], ++nb.start[f->vertex(DT::ccw(i))->info() + 1];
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

}  // namespace

// The per-level arrays of certified_level, leased (scratch_pool.hpp) so that a small level
// reuses the capacity of the last one on its thread; each is reset before it is read.
struct CertifiedScratch {
  std::vector<I> qx, qy, qdx, qdy;
  std::vector<IWeighted> exact;
  std::vector<char> finite, inside, outside, oriented, edge_status, hidden_status, degenerate, kind,
      degenerate_vertex;
  std::vector<RT::Face_handle> faces;
  std::vector<I> cx, cy;
  std::vector<std::uint64_t> outside_edges;
  std::vector<int> degenerate_faces, hull, nbr_start, nbr, fill;
  std::vector<RT::Edge> edges;
  std::vector<std::vector<int>> clip_tags;  // inner capacities kept too
  Points center_of;  // final level: face centres rounded, and whether tight enough
  std::vector<char> tight_of;
};

// Pass 1's per-chunk buffers, leased likewise.
struct ClipChunkScratch {
  ClipScratch clip;
  std::vector<IVertex> cell;
};

#define HOVCOV_UNCERTAIN(reason) \
  do {                           \
    fallback_reason = reason;    \
    return std::nullopt;         \
  } while (false)

std::optional<LevelCells> certified_level(const LevelInput& in, const char*& fallback_reason) {
  const int m = in.candidates.size();
  const int j = in.candidates.j;
  const auto& pos = in.locations.position;
  Lease<CertifiedScratch> lease;
  CertifiedScratch& work = *lease;
  if (m > kKeptScratchItems) lease.discard();
  auto &qx = work.qx, &qy = work.qy, &qdx = work.qdx, &qdy = work.qdy;  // Q scaled by j; qd: edge vectors
  qx.clear(), qy.clear(), qdx.clear(), qdy.clear();
  {
    CGAL::Protect_FPU_rounding<true> upward;
    for (const Vec2& q : in.region) {
      qx.push_back(I(q.x()) * j);
      qy.push_back(I(q.y()) * j);
    }
    for (std::size_t i = 0; i < qx.size(); ++i) {
      qdx.push_back(qx[(i + 1) % qx.size()] - qx[i]);
      qdy.push_back(qy[(i + 1) % qy.size()] - qy[i]);
    }
  }
  if (j == 1 && !in.final_level) {
    if (auto first = first_level(in, qx, qy, qdx, qdy)) return first;
    if (in.hint_faces != nullptr) HOVCOV_UNCERTAIN("warm start");
  }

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
  if (std::find(finite.begin(), finite.end(), 0) != finite.end()) HOVCOV_UNCERTAIN("non-finite enclosure");
  std::vector<RT::Weighted_point> points;
  points.reserve(m);
  for (const auto& entry : input) points.push_back(entry.first);
  RT rt(Traits::for_points(points));
  const bool warm = in.hint_faces != nullptr;
  std::vector<RT::Vertex_handle> vertex_of(m);
  if (warm) {
    // The earlier triangulation; the certificates below decide whether it is this one's.
    if (!triangulation_from_faces(rt, points, *in.hint_faces, vertex_of)) HOVCOV_UNCERTAIN("warm start");
  } else {
    insert_in_candidate_order(rt, input);
  }
  if (rt.dimension() != 2) HOVCOV_UNCERTAIN("not two-dimensional");

  // Every candidate must be a vertex or a hidden vertex exactly once.
  std::vector<char> seen(m, 0);
  for (auto v : rt.finite_vertex_handles()) {
    vertex_of[v->info()] = v;
    ++seen[v->info()];
  }
  std::vector<RT::Vertex_handle> hidden;
  for (auto it = rt.hidden_vertices_begin(); it != rt.hidden_vertices_end(); ++it) {
    hidden.push_back(RT::Vertex_handle(it));
    ++seen[it->info()];
  }
  for (int c = 0; c < m; ++c)
    if (seen[c] != 1) HOVCOV_UNCERTAIN("candidate merged");

  // The certificates below are independent per face, edge and hidden point: each writes only
  // its own slots, and the first failure in the fixed (serial) order names the reason, so the
  // outcome does not depend on the number of threads.
  auto& faces = work.faces;
  faces.clear();
  faces.reserve(rt.number_of_faces());
  for (auto f : rt.all_face_handles()) f->info() = -1;
  for (auto f : rt.finite_face_handles()) {
    f->info() = static_cast<int>(faces.size());
    faces.push_back(f);
  }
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
  auto& degenerate_faces = work.degenerate_faces;  // centres shared by exactly degenerate quadruples
  degenerate_faces.clear();
  auto& hull = work.hull;
  hull.clear();
  {
    auto vc = rt.incident_vertices(rt.infinite_vertex()), done = vc;
    do hull.push_back(vc->info());
    while (++vc != done);
  }
  auto E = [&](RT::Vertex_handle v) -> const IWeighted& { return exact[v->info()]; };
  // Power tests on the exact points: one double evaluation on the triangulation's points (the
  // enclosures' midpoints) where one bound for the level makes it certain, else intervals.
  const PowerSideFilter side_filter = PowerSideFilter::for_enclosures(exact);
  for_chunks(in.parallel, face_count, 1024, [&](int begin, int end) {
    CGAL::Protect_FPU_rounding<true> upward;
    for (int fi = begin; fi < end; ++fi) {
      const auto [a, b, c] = canonical_face(faces[fi]);
      I orientation, x, y;
      local_power_center(in.candidates, pos, exact, a, b, c, orientation, x, y);
      oriented[fi] = certain_sign(orientation) == 1;
      if (!oriented[fi]) continue;
      x += exact[a].x;
      y += exact[a].y;
      cx[fi] = x;
      cy[fi] = y;
      // One orientation per edge of Q decides both inside and outside.
      bool in_q = true, out_q = false;
      std::uint64_t mask = 0;
      for (std::size_t i = 0; i < qx.size(); ++i) {
        const int side = edge_sign(qdx[i], qdy[i], qx[i], qy[i], x, y);
        in_q &= side == 1;
        if (side == -1) {
          out_q = true;
          if (i < 64) mask |= std::uint64_t{1} << i;
        }
        if (!in_q && out_q && i >= 63) break;
      }
      inside[fi] = in_q;
      outside[fi] = out_q;
      outside_edges[fi] = mask;
    }
  });
  if (std::find(oriented.begin(), oriented.end(), 0) != oriented.end()) HOVCOV_UNCERTAIN("face orientation");
  {
    CGAL::Protect_FPU_rounding<true> upward;
    // The hull polygon turns the same way, certainly, at every vertex.
    const std::size_t h = hull.size();
    int turn = 0;
    for (std::size_t i = 0; i < h; ++i) {
      const IWeighted &a = exact[hull[i]], &b = exact[hull[(i + 1) % h]], &c = exact[hull[(i + 2) % h]];
      const int s = certain_sign(orient(a.x, a.y, b.x, b.y, c.x, c.y));
      if (s == 0 || (turn != 0 && s != turn)) HOVCOV_UNCERTAIN("hull convexity");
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
      HOVCOV_UNCERTAIN("warm start");
  }

  // Triangulation neighbours of each candidate, in one array (nbr_start[c] .. nbr_start[c + 1]).
  auto& edges = work.edges;
  edges.clear();
  edges.reserve(rt.number_of_vertices() * 3);
  for (auto e : rt.finite_edges()) edges.push_back(e);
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
  auto neighbors = [&](int c) { return std::span<const int>(nbr.data() + nbr_start[c], nbr.data() + nbr_start[c + 1]); };
  // Ascending, so that the clipping (which takes the axes in this order) does not depend on
  // CGAL's edge order.
  for_chunks(in.parallel, m, 2048, [&](int begin, int end) {
    for (int c = begin; c < end; ++c) std::sort(nbr.begin() + nbr_start[c], nbr.begin() + nbr_start[c + 1]);
  });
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
    if (edge_status[ei] == kUncertain) HOVCOV_UNCERTAIN("edge regularity");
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
    if (hidden_status[hi] == kHiddenFace) HOVCOV_UNCERTAIN("hidden point's face");
    if (hidden_status[hi] == kHiddenLocation) HOVCOV_UNCERTAIN("hidden point location");
    if (hidden_status[hi] == kUncertain) HOVCOV_UNCERTAIN("hidden point power");
    // On the face's lifted plane: at most a point cell, at the face's centre, away from Q.
    if (hidden_status[hi] == kDegenerate) degenerate_faces.push_back(hidden[hi]->face()->info());
  }

  // A warm start stands only for a unique triangulation (a degenerate edge could go either way,
  // and a fresh build might take the other diagonal); and only such a level is kept as one.
  if (warm && !degenerate_faces.empty()) HOVCOV_UNCERTAIN("warm start");
  LevelCells out;
  if (in.record && hidden.empty() && degenerate_faces.empty()) {
    out.faces.resize(3 * faces.size());
    for (std::size_t fi = 0; fi < faces.size(); ++fi) {
      const auto t = canonical_face(faces[fi]);
      std::copy(t.begin(), t.end(), out.faces.begin() + 3 * fi);
    }
  }
  // A degenerate power vertex inside or near Q would need the exact path's cluster handling.
  auto& degenerate = work.degenerate;
  degenerate.assign(face_count, 0);
  auto& degenerate_vertex = work.degenerate_vertex;  // a vertex of a degenerate face
  degenerate_vertex.assign(m, 0);
  for (int f : degenerate_faces) {
    if (in.final_level && !outside[f]) HOVCOV_UNCERTAIN("degenerate power vertex near Q");
    degenerate[f] = 1;
    for (int i = 0; i < 3; ++i) degenerate_vertex[faces[f]->vertex(i)->info()] = 1;
  }

  out.has_cell.assign(m, 0);
  out.interior.assign(m, 0);
  if (in.final_level) {
    out.polygon.assign(m, {});
    out.moments.assign(m, std::nullopt);
  }
  const double scale = region_scale(in.region);
  const double tol = config::vertex_rounding_rel_precision;
  // A centre rounded to double, when its enclosure is tight enough.
  // (Once per face at the final level, not once per cell around it.)
  auto& center_of = work.center_of;
  auto& tight_of = work.tight_of;
  if (in.final_level) {
    reset(center_of, face_count), reset(tight_of, face_count);
    for (int fi = 0; fi < face_count; ++fi) {
      const I &x = cx[fi], &y = cy[fi];
      const double mx = CGAL::median(x), my = CGAL::median(y);
      center_of[fi] = Vec2(mx / j, my / j);
      tight_of[fi] = x.sup() - x.inf() <= tol * (std::abs(mx) + j * scale) &&
                     y.sup() - y.inf() <= tol * (std::abs(my) + j * scale);
    }
  }
  auto tight_center = [&](RT::Face_handle f, Vec2& center) {
    center = center_of[f->info()];
    return tight_of[f->info()] != 0;
  };
  auto tiny = [&](const Points& poly) { return too_thin_for_rounding(poly, scale); };

  // Pass 1, per candidate and independent (parallel): everything that intervals decide. What
  // needs exact arithmetic is only marked, and done in pass 2, serially in candidate order: the
  // lazy exact values (ExactWeights) are shared between cells and not thread-safe, and their
  // evaluation order affects their cached approximations, hence the rounding.
  enum : char {
    kNone,            // no cell (or not a triangulation vertex)
    kInterior,        // certified inside Q, polygon from rounded centres (final level)
    kInteriorExact,   // inside Q, but a centre's enclosure is too wide or the cell tiny
    kClipped,         // boundary cell clipped in intervals
    kClippedExact,    // boundary cell to clip exactly (its interval tags, if any, kept)
  };
  auto& kind = work.kind;
  kind.assign(m, kNone);
  auto& clip_tags = work.clip_tags;  // kClipped*: the touching candidates
  if (clip_tags.size() > static_cast<std::size_t>(m)) clip_tags.resize(m);
  for (auto& tags : clip_tags) tags.clear();
  clip_tags.resize(m);
  for_chunks(in.parallel, m, 512, [&](int begin, int end) {
    Lease<ClipChunkScratch> chunk_lease;
    ClipScratch& scratch = chunk_lease->clip;
    std::vector<IVertex>& cell = chunk_lease->cell;  // a bounded power cell: its centres, local to s_c
    for (int c = begin; c < end; ++c) {
      const auto v = vertex_of[c];
      if (v == RT::Vertex_handle()) continue;
      bool interior = true, bounded = true;
      std::uint64_t outside_all = ~std::uint64_t{0};
      {
        auto fc = rt.incident_faces(v), done = fc;
        do {
          if (rt.is_infinite(fc)) {
            interior = bounded = false;
            break;
          }
          interior &= inside[fc->info()] && !degenerate[fc->info()];
          outside_all &= outside_edges[fc->info()];
        } while (++fc != done);
      }
      if (!in.final_level) {
        // Between levels a superset of the cells in Q suffices: every vertex of the certified
        // triangulation (its power cell has interior) but the bounded cells certainly outside Q.
        out.has_cell[c] = !(bounded && outside_all != 0);
        out.interior[c] = interior;
        continue;
      }
      if (interior) {
        // Certified: the power cell has interior, lies strictly inside Q, and touches every
        // triangulation neighbour along an edge.
        out.has_cell[c] = 1;
        kind[c] = kInterior;
        auto fc = rt.incident_faces(v, ring_start(rt, v)), done = fc;
        out.polygon[c].reserve(neighbors(c).size());
        Vec2 center;
        do {
          if (!tight_center(fc, center)) kind[c] = kInteriorExact;
          out.polygon[c].push_back(center);
        } while (++fc != done);
        if (kind[c] == kInterior && tiny(out.polygon[c])) kind[c] = kInteriorExact;
        continue;
      }
      // A bounded power cell is the hull of its centres: all strictly outside one edge of Q
      // puts it outside Q.
      if (bounded && outside_all != 0) continue;
      // Boundary cell: clipped in intervals when every side is certain, else exactly.
      bool empty = false, tight = true;
      bool clipped = false;
      const std::vector<IVertex>& corners = scratch.poly;
      Points rounded;
      {
        CGAL::Protect_FPU_rounding<true> upward;
        if (bounded) {
          // Q's few edges clip the cell's polygon; Q by every axis only if that is uncertain.
          cell.clear();
          auto fc = rt.incident_faces(v, ring_start(rt, v)), done = fc;
          do {
            const int at = fc->index(v);
            cell.push_back({cx[fc->info()] - exact[c].x, cy[fc->info()] - exact[c].y,
                            {fc->vertex(RT::ccw(at))->info(), fc->vertex(RT::cw(at))->info()}});
          } while (++fc != done);
          clipped = clip_cell_to_q(in, exact, qx, qy, c, cell, scratch, empty);
        }
        if (!clipped) clipped = interval_clip(in, exact, qx, qy, c, neighbors(c), scratch, empty);
        if (clipped && !empty) rounded.reserve(corners.size());
        if (clipped && !empty)
          for (const IVertex& corner : corners) {
            const I x = (corner.x + exact[c].x) / j, y = (corner.y + exact[c].y) / j;
            const double mx = CGAL::median(x), my = CGAL::median(y);
            tight &= x.sup() - x.inf() <= tol * (std::abs(mx) + scale) && y.sup() - y.inf() <= tol * (std::abs(my) + scale);
            rounded.emplace_back(mx, my);
          }
      }
      if (clipped && empty) continue;
      if (!clipped || !tight) {
        kind[c] = kClippedExact;
        continue;
      }
      out.has_cell[c] = 1;
      kind[c] = kClipped;
      {
        std::size_t tags = 0;
        for (const IVertex& corner : corners) tags += corner.tags.size();
        clip_tags[c].reserve(tags);
      }
      for (const IVertex& corner : corners)
        for (int u : corner.tags)
          if (u >= 0) clip_tags[c].push_back(u);
      // Corners only: the interval clip keeps no vertex in the middle of an edge, since a
      // vertex on an axis is uncertain and sent to the exact path.
      out.polygon[c] = std::move(rounded);
      if (tiny(out.polygon[c])) {
        out.polygon[c].clear();
        out.has_cell[c] = 0;
        kind[c] = kClippedExact;
      }
    }
  });

  // Pass 2, serial in candidate order: touching pairs and the exact work.
  std::optional<ExactWeights> weights;  // only for the cells marked exact
  auto exact_center = [&](RT::Face_handle f) {
    const auto [a, b, c] = canonical_face(f);
    const EPoint p = Epeck().construct_weighted_circumcenter_2_object()((*weights)(a), (*weights)(b), (*weights)(c));
    return p;
  };
  for (int c = 0; c < m; ++c) {
    if (kind[c] == kNone) continue;
    if (kind[c] == kInterior || kind[c] == kInteriorExact) {
      // Each pair from its lower index only: an interior neighbour reports it likewise, and a
      // clipped neighbour reports it from the tags of the corners it shares with this cell.
      for (int u : neighbors(c))
        if (c < u) out.touching.emplace_back(c, u);
      if (kind[c] == kInterior) continue;
      if (!weights) weights.emplace(in);
      const auto v = vertex_of[c];
      auto fc = rt.incident_faces(v, ring_start(rt, v)), done = fc;
      // Centres with wide enclosures rounded from the exact ones.
      std::size_t i = 0;
      do {
        Vec2 center;
        if (!tight_center(fc, center)) {
          const EPoint p = exact_center(fc);
          center = Vec2(round_exact(p.x(), j * scale) / j, round_exact(p.y(), j * scale) / j);
        }
        out.polygon[c][i++] = center;
      } while (++fc != done);
      if (tiny(out.polygon[c])) {
        // Too small for its rounded centres: take the exact ones.
        std::vector<EPoint> poly;
        do poly.push_back(exact_center(fc));
        while (++fc != done);
        finish_final_cell(out, c, poly, j, scale);
      }
      continue;
    }
    for (int u : clip_tags[c]) out.touching.emplace_back(std::min(c, u), std::max(c, u));
    if (kind[c] == kClipped) continue;
    if (!weights) weights.emplace(in);
    const auto tagged = clip_power_cell(*weights, c, neighbors(c));
    if (tagged.empty()) {
      // A vertex of degenerate faces can have a power cell without interior, all of its
      // centres outside Q: a lifted point on the segment between two others, e.g. T + {a, b}
      // between T + {a, a} and T + {b, b} for coincident copies at a and at b. Its cell is then
      // the edge that those two share, which crosses Q though they are no triangulation
      // neighbours, so no clip tag records it (regressions/order_k_diagram/
      // zero_area_power_cell_between_copies). The exact level tests such pairs directly.
      if (degenerate_vertex[c]) HOVCOV_UNCERTAIN("zero-area power cell near Q");
      continue;
    }
    out.has_cell[c] = 1;
    std::vector<EPoint> poly;
    for (const auto& tv : tagged) {
      poly.push_back(tv.p);
      for (int u : tv.tags)
        if (u >= 0) out.touching.emplace_back(std::min(c, u), std::max(c, u));
    }
    finish_final_cell(out, c, poly, j, scale);
  }
  if (!in.final_level) {  // the next level's candidates read them
    out.empty_circle_neighbors.start.assign(nbr_start.begin(), nbr_start.end());
    out.empty_circle_neighbors.list.assign(nbr.begin(), nbr.end());
  }
  return out;
}

}  // namespace hovcov::detail
