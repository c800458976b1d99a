// SPDX-License-Identifier: GPL-3.0-or-later
// The cells of a certified level. Cells whose power centres are certainly strictly inside Q are
// exact as they stand (their polygons are the rounded centres); the other cells are clipped to
// Q in intervals (a bounded cell's own polygon by Q's edges, a hull cell Q by its axes: both by
// clip_tagged), and exactly (Epeck) where a sign is uncertain.
//
// Pass 1, per candidate and independent (parallel): everything that intervals decide. What
// needs exact arithmetic is only marked, and done in pass 2, serially in candidate order: the
// lazy exact values (ExactWeights) are shared between cells and not thread-safe, and their
// evaluation order affects their cached approximations, hence the rounding.
#include <algorithm>
#include <cmath>
#include <optional>

#include "certified_triangulation.hpp"
#include "epeck_power.hpp"
#include "for_chunks.hpp"
#include "hovcov/config.hpp"
#include "scratch_pool.hpp"
#include "tagged_clip.hpp"

namespace hovcov::detail {
namespace {

// A line n . y = h in coordinates y = x - s_c local to the clipped cell.
struct ILine {
  I nx, ny, h;
};

struct IVertex {
  I x, y;  // local coordinates
  Tags tags;
};

// Buffers of the interval clips, reused across the calls of one chunk (one per boundary cell).
struct ClipScratch {
  std::vector<ILine> q_edge, axis_of;
  std::vector<IVertex> poly;  // the result
  ClipBuffers<IVertex> buffers;
};

// Pass 1's per-chunk buffers, leased (scratch_pool.hpp).
struct ClipChunkScratch {
  ClipScratch clip;
  std::vector<IVertex> cell;
};

// The interval policy's side: a sign it cannot certify is uncertain.
int certain_side(const I& v) {
  const int s = certain_sign(v);
  return s == 0 ? kUncertainSide : s;
}

// Where the cut edge's line a meets the cutting line b; nullopt when not certainly crossing.
std::optional<IVertex> meet(const ILine& a, const ILine& b) {
  const I det = a.nx * b.ny - a.ny * b.nx;
  if (certain_sign(det) == 0) return std::nullopt;
  IVertex v;
  v.x = (a.h * b.ny - b.h * a.ny) / det;
  v.y = (a.nx * b.h - b.nx * a.h) / det;
  return v;
}

// Q's edges as lines local to s_c (wc): Q lies to the left of edge i, n . y > h with n its left
// normal.
void local_q_edges(const ScaledRegion& q, const IWeighted& wc, std::vector<ILine>& q_edge) {
  const int nq = static_cast<int>(q.x.size());
  q_edge.resize(nq);
  for (int i = 0; i < nq; ++i) {
    const int i1 = (i + 1) % nq;
    const I ax = q.x[i] - wc.x, ay = q.y[i] - wc.y;
    const I nx = -(q.y[i1] - q.y[i]), ny = q.x[i1] - q.x[i];
    q_edge[i] = {nx, ny, nx * ax + ny * ay};
  }
}

// The radical axis of candidates c and u local to s_c: pow_c(x) <= pow_u(x) <=> 2 y.e <= |e|^2 -
// (w_u - w_c), e = s_u - s_c.
ILine power_axis(const LevelInput& in, const std::vector<IWeighted>& exact, int c, int u) {
  I ex, ey;
  tuple_difference(in.candidates, in.locations.position, u, c, ex, ey);
  return {2 * ex, 2 * ey, CGAL::square(ex) + CGAL::square(ey) - (exact[u].w - exact[c].w)};
}

// True when the convex polygon (vertices ccw) certainly has positive area.
bool certainly_positive_area(const std::vector<IVertex>& poly) {
  for (std::size_t i = 1; i + 1 < poly.size(); ++i)
    if (certain_sign(orient(poly[0].x, poly[0].y, poly[i].x, poly[i].y, poly[i + 1].x, poly[i + 1].y)) > 0)
      return true;
  return false;
}

// Q ∩ power cell of c in intervals (s.poly, local to s_c): Q clipped by every neighbour's axis.
// The result matches clip_power_cell (same vertices, same tags) unless uncertain. Runs under the
// caller's upward-rounding guard.
ClipStep interval_clip(const LevelInput& in, const std::vector<IWeighted>& exact, const ScaledRegion& q, int c,
                       std::span<const int> neighbors, ClipScratch& s) {
  const IWeighted& wc = exact[c];
  const int nq = static_cast<int>(q.x.size());
  local_q_edges(q, wc, s.q_edge);
  auto& poly = s.poly;
  poly.clear();
  for (int i = 0; i < nq; ++i) poly.push_back({q.x[i] - wc.x, q.y[i] - wc.y, {-1 - ((i + nq - 1) % nq), -1 - i}});
  s.axis_of.resize(neighbors.size());
  auto line_of_tag = [&](int t) -> const ILine* {
    if (t < 0) return &s.q_edge[-1 - t];
    for (std::size_t slot = 0; slot < neighbors.size(); ++slot)
      if (neighbors[slot] == t) return &s.axis_of[slot];
    return nullptr;
  };
  for (std::size_t slot_u = 0; slot_u < neighbors.size(); ++slot_u) {
    const int u = neighbors[slot_u];
    const ILine axis = s.axis_of[slot_u] = power_axis(in, exact, c, u);
    auto side = [&](const IVertex& v) { return certain_side(axis.h - axis.nx * v.x - axis.ny * v.y); };
    auto cut = [&](const IVertex&, const IVertex&, int t) -> std::optional<IVertex> {
      const ILine* edge = t == kNoTag ? nullptr : line_of_tag(t);
      if (edge == nullptr) return std::nullopt;
      return meet(*edge, axis);
    };
    if (const ClipStep step = clip_tagged(poly, u, side, cut, s.buffers); step != ClipStep::kept) return step;
  }
  return certainly_positive_area(poly) ? ClipStep::kept : ClipStep::uncertain;
}

// The same polygon as interval_clip for a bounded power cell, found the other way round: the
// cell's own polygon (its face centres, ccw, each tagged with the two neighbours whose axes
// meet there, local to s_c) clipped by Q's few edges instead of Q by every neighbour's axis.
ClipStep clip_cell_to_q(const LevelInput& in, const std::vector<IWeighted>& exact, const ScaledRegion& q, int c,
                        const std::vector<IVertex>& cell, ClipScratch& s) {
  const int nq = static_cast<int>(q.x.size());
  local_q_edges(q, exact[c], s.q_edge);
  auto& poly = s.poly;
  poly = cell;
  auto line_of_tag = [&](int t) { return t < 0 ? s.q_edge[-1 - t] : power_axis(in, exact, c, t); };
  for (int e = 0; e < nq; ++e) {
    const ILine& edge = s.q_edge[e];
    // The terms with a zero normal component left out (see edge_side): for certain_sign only.
    auto side = [&](const IVertex& v) {
      if (is_zero(edge.nx) && small(v.x)) return certain_side(edge.ny * v.y - edge.h);
      if (is_zero(edge.ny) && small(v.y)) return certain_side(edge.nx * v.x - edge.h);
      return certain_side(edge.nx * v.x + edge.ny * v.y - edge.h);
    };
    auto cut = [&](const IVertex&, const IVertex&, int t) -> std::optional<IVertex> {
      if (t == kNoTag) return std::nullopt;
      return meet(line_of_tag(t), edge);
    };
    if (const ClipStep step = clip_tagged(poly, -1 - e, side, cut, s.buffers); step != ClipStep::kept) return step;
  }
  return certainly_positive_area(poly) ? ClipStep::kept : ClipStep::uncertain;
}

// How pass 1 left a candidate for pass 2.
enum Kind : char {
  kNone,           // no cell (or not a triangulation vertex)
  kInterior,       // certified inside Q, polygon from rounded centres (final level)
  kInteriorExact,  // inside Q, but a centre's enclosure is too wide or the cell tiny
  kClipped,        // boundary cell clipped in intervals
  kClippedExact,   // boundary cell to clip exactly (its interval tags, if any, kept)
};

// What the cells of one level share.
struct CellContext {
  const LevelInput& in;
  LevelTriangulation& lt;
  LevelCells& out;
  double scale;  // Q's largest |coordinate|
  int j;
  bool tiny(const Points& poly) const { return too_thin_for_rounding(poly, scale); }
  // A face's centre rounded to double; false when its enclosure is too wide for that.
  bool tight_center(RT::Face_handle f, Vec2& center) const {
    center = lt.work.center_of[f->info()];
    return lt.work.tight_of[f->info()] != 0;
  }
};

// Final level: each face's centre rounded, and whether its enclosure is tight enough (once per
// face, not once per cell around it).
void round_centres(CellContext& x) {
  auto& work = x.lt.work;
  const int face_count = static_cast<int>(work.faces.size());
  const double tol = config::vertex_rounding_rel_precision;
  reset(work.center_of, face_count), reset(work.tight_of, face_count);
  for (int fi = 0; fi < face_count; ++fi) {
    const I &cx = work.cx[fi], &cy = work.cy[fi];
    const double mx = CGAL::median(cx), my = CGAL::median(cy);
    work.center_of[fi] = Vec2(mx / x.j, my / x.j);
    work.tight_of[fi] = cx.sup() - cx.inf() <= tol * (std::abs(mx) + x.j * x.scale) &&
                        cy.sup() - cy.inf() <= tol * (std::abs(my) + x.j * x.scale);
  }
}

// Faces shared by degenerate quadruples marked (and their vertices); a degenerate power vertex
// inside or near Q would need the exact path's cluster handling.
Certified<> mark_degenerate(CellContext& x) {
  auto& work = x.lt.work;
  work.degenerate.assign(work.faces.size(), 0);
  work.degenerate_vertex.assign(x.in.candidates.size(), 0);
  for (int f : work.degenerate_faces) {
    if (x.in.final_level && !work.outside[f]) return Fallback{"degenerate power vertex near Q"};
    work.degenerate[f] = 1;
    for (int i = 0; i < 3; ++i) work.degenerate_vertex[work.faces[f]->vertex(i)->info()] = 1;
  }
  return std::monostate{};
}

// Pass 1 for a boundary cell c (vertex v): clipped in intervals when every side is certain
// (then its polygon and touching tags are stored), else marked for the exact clip.
void boundary_cell(const CellContext& x, int c, RT::Vertex_handle v, bool bounded, ClipChunkScratch& chunk) {
  auto& work = x.lt.work;
  const auto& rt = x.lt.rt;
  const auto& exact = work.exact;
  const double tol = config::vertex_rounding_rel_precision;
  ClipScratch& scratch = chunk.clip;
  ClipStep step = ClipStep::uncertain;
  bool tight = true;
  Points rounded;
  {
    CGAL::Protect_FPU_rounding<true> upward;
    if (bounded) {
      // Q's few edges clip the cell's polygon; Q by every axis only if that is uncertain.
      auto& cell = chunk.cell;
      cell.clear();
      auto fc = rt.incident_faces(v, ring_start(rt, v)), done = fc;
      do {
        const int at = fc->index(v);
        cell.push_back({work.cx[fc->info()] - exact[c].x, work.cy[fc->info()] - exact[c].y,
                        {fc->vertex(RT::ccw(at))->info(), fc->vertex(RT::cw(at))->info()}});
      } while (++fc != done);
      step = clip_cell_to_q(x.in, exact, work.q, c, cell, scratch);
    }
    if (step == ClipStep::uncertain) step = interval_clip(x.in, exact, work.q, c, x.lt.neighbors(c), scratch);
    if (step == ClipStep::kept) {
      rounded.reserve(scratch.poly.size());
      for (const IVertex& corner : scratch.poly) {
        const I cx = (corner.x + exact[c].x) / x.j, cy = (corner.y + exact[c].y) / x.j;
        const double mx = CGAL::median(cx), my = CGAL::median(cy);
        tight &= cx.sup() - cx.inf() <= tol * (std::abs(mx) + x.scale) &&
                 cy.sup() - cy.inf() <= tol * (std::abs(my) + x.scale);
        rounded.emplace_back(mx, my);
      }
    }
  }
  if (step == ClipStep::empty) return;
  if (step == ClipStep::uncertain || !tight) {
    work.kind[c] = kClippedExact;
    return;
  }
  x.out.has_cell[c] = 1;
  work.kind[c] = kClipped;
  auto& tags = work.clip_tags[c];
  std::size_t count = 0;
  for (const IVertex& corner : scratch.poly) count += corner.tags.size();
  tags.reserve(count);
  for (const IVertex& corner : scratch.poly)
    for (int u : corner.tags)
      if (u >= 0) tags.push_back(u);
  // Corners only: the interval clip keeps no vertex in the middle of an edge, since a vertex on
  // an axis is uncertain and sent to the exact path.
  x.out.polygon[c] = std::move(rounded);
  if (x.tiny(x.out.polygon[c])) {
    x.out.polygon[c].clear();
    x.out.has_cell[c] = 0;
    work.kind[c] = kClippedExact;
  }
}

// Pass 1 for candidate c (see the file comment).
void decide_in_intervals(const CellContext& x, int c, ClipChunkScratch& chunk) {
  auto& work = x.lt.work;
  const auto& rt = x.lt.rt;
  const auto v = x.lt.vertex_of[c];
  if (v == RT::Vertex_handle()) return;
  bool interior = true, bounded = true;
  std::uint64_t outside_all = ~std::uint64_t{0};
  {
    auto fc = rt.incident_faces(v), done = fc;
    do {
      if (rt.is_infinite(fc)) {
        interior = bounded = false;
        break;
      }
      interior &= work.inside[fc->info()] && !work.degenerate[fc->info()];
      outside_all &= work.outside_edges[fc->info()];
    } while (++fc != done);
  }
  if (!x.in.final_level) {
    // Between levels a superset of the cells in Q suffices: every vertex of the certified
    // triangulation (its power cell has interior) but the bounded cells certainly outside Q.
    x.out.has_cell[c] = !(bounded && outside_all != 0);
    x.out.interior[c] = interior;
    return;
  }
  if (interior) {
    // Certified: the power cell has interior, lies strictly inside Q, and touches every
    // triangulation neighbour along an edge (`interior` tells region_cut.cpp so).
    x.out.has_cell[c] = 1;
    x.out.interior[c] = 1;
    work.kind[c] = kInterior;
    Points& polygon = x.out.polygon[c];
    polygon.reserve(x.lt.neighbors(c).size());
    auto fc = rt.incident_faces(v, ring_start(rt, v)), done = fc;
    Vec2 center;
    do {
      if (!x.tight_center(fc, center)) work.kind[c] = kInteriorExact;
      polygon.push_back(center);
    } while (++fc != done);
    if (work.kind[c] == kInterior && x.tiny(polygon)) work.kind[c] = kInteriorExact;
    return;
  }
  // A bounded power cell is the hull of its centres: all strictly outside one edge of Q puts it
  // outside Q.
  if (bounded && outside_all != 0) return;
  boundary_cell(x, c, v, bounded, chunk);
}

// Pass 2 for an interior cell marked exact: centres with wide enclosures rounded from the exact
// ones, or the exact polygon for a cell too small for its rounded centres.
void exact_interior_cell(const CellContext& x, int c, ExactWeights& weights) {
  const auto& rt = x.lt.rt;
  auto exact_center = [&](RT::Face_handle f) {
    const auto [a, b, d] = canonical_face(f);
    return Epeck().construct_weighted_circumcenter_2_object()(weights(a), weights(b), weights(d));
  };
  const auto v = x.lt.vertex_of[c];
  auto fc = rt.incident_faces(v, ring_start(rt, v)), done = fc;
  std::size_t i = 0;
  do {
    Vec2 center;
    if (!x.tight_center(fc, center)) {
      const EPoint p = exact_center(fc);
      center = Vec2(round_exact(p.x(), x.j * x.scale) / x.j, round_exact(p.y(), x.j * x.scale) / x.j);
    }
    x.out.polygon[c][i++] = center;
  } while (++fc != done);
  if (x.tiny(x.out.polygon[c])) {
    std::vector<EPoint> poly;
    do poly.push_back(exact_center(fc));
    while (++fc != done);
    finish_final_cell(x.out, c, poly, x.j, x.scale);
  }
}

// Pass 2, serial in candidate order: touching pairs and the exact work.
Certified<> decide_exactly(const CellContext& x) {
  auto& work = x.lt.work;
  auto& out = x.out;
  std::optional<ExactWeights> weights;  // only for the cells marked exact
  for (int c = 0; c < x.in.candidates.size(); ++c) {
    const char kind = work.kind[c];
    if (kind == kNone) continue;
    if (kind == kInterior || kind == kInteriorExact) {
      // Each pair from its lower index only: an interior neighbour reports it likewise, and a
      // clipped neighbour reports it from the tags of the corners it shares with this cell.
      for (int u : x.lt.neighbors(c))
        if (c < u) out.touching.emplace_back(c, u);
      if (kind == kInterior) continue;
      if (!weights) weights.emplace(x.in);
      exact_interior_cell(x, c, *weights);
      continue;
    }
    for (int u : work.clip_tags[c]) out.touching.emplace_back(std::min(c, u), std::max(c, u));
    if (kind == kClipped) continue;
    if (!weights) weights.emplace(x.in);
    const auto tagged = clip_power_cell(*weights, c, x.lt.neighbors(c));
    if (tagged.empty()) {
      // A vertex of degenerate faces can have a power cell without interior, all of its
      // centres outside Q: a lifted point on the segment between two others, e.g. T + {a, b}
      // between T + {a, a} and T + {b, b} for coincident copies at a and at b. Its cell is then
      // the edge that those two share, which crosses Q though they are no triangulation
      // neighbours, so no clip tag records it (regressions/order_k_diagram/
      // zero_area_power_cell_between_copies). The exact level tests such pairs directly.
      if (work.degenerate_vertex[c]) return Fallback{"zero-area power cell near Q"};
      continue;
    }
    out.has_cell[c] = 1;
    std::vector<EPoint> poly;
    for (const auto& tv : tagged) {
      poly.push_back(tv.p);
      for (int u : tv.tags)
        if (u >= 0) out.touching.emplace_back(std::min(c, u), std::max(c, u));
    }
    finish_final_cell(out, c, poly, x.j, x.scale);
  }
  return std::monostate{};
}

}  // namespace

Certified<LevelCells> certified_cells(const LevelInput& in, LevelTriangulation& lt) {
  auto& work = lt.work;
  const int m = in.candidates.size();
  LevelCells out;
  // Only a unique triangulation is kept as a warm start (a degenerate edge could go either way).
  if (in.record && lt.hidden.empty() && work.degenerate_faces.empty()) {
    out.faces.resize(3 * work.faces.size());
    for (std::size_t fi = 0; fi < work.faces.size(); ++fi) {
      const auto t = canonical_face(work.faces[fi]);
      std::copy(t.begin(), t.end(), out.faces.begin() + 3 * fi);
    }
  }
  CellContext x{in, lt, out, region_scale(in.region), in.candidates.j};
  if (auto marked = mark_degenerate(x); !marked) return marked.fallback();
  out.has_cell.assign(m, 0);
  out.interior.assign(m, 0);
  if (in.final_level) {
    out.polygon.assign(m, {});
    out.moments.assign(m, std::nullopt);
    round_centres(x);
  }
  work.kind.assign(m, kNone);
  auto& clip_tags = work.clip_tags;  // kClipped*: the touching candidates
  if (clip_tags.size() > static_cast<std::size_t>(m)) clip_tags.resize(m);
  for (auto& tags : clip_tags) tags.clear();
  clip_tags.resize(m);
  for_chunks(in.parallel, m, 512, [&](int begin, int end) {
    Lease<ClipChunkScratch> chunk;
    for (int c = begin; c < end; ++c) decide_in_intervals(x, c, *chunk);
  });
  if (auto decided = decide_exactly(x); !decided) return decided.fallback();
  if (!in.final_level) {  // the next level's candidates read them
    out.empty_circle_neighbors.start.assign(work.nbr_start.begin(), work.nbr_start.end());
    out.empty_circle_neighbors.list.assign(work.nbr.begin(), work.nbr.end());
  }
  return out;
}

}  // namespace hovcov::detail
