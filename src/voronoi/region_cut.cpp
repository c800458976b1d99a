// SPDX-License-Identifier: GPL-3.0-or-later
#include "region_cut.hpp"

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/Polygon_triangulation_decomposition_2.h>
#include <CGAL/Polygon_with_holes_2.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>

#include "epeck_power.hpp"
#include "direct_clip.hpp"
#include "for_chunks.hpp"

namespace hovcov::detail {
namespace {

using EPolygon = CGAL::Polygon_2<Epeck>;
using EPwh = CGAL::Polygon_with_holes_2<Epeck>;
using EPolygonSet = CGAL::Polygon_set_2<Epeck>;
using ESegment = Epeck::Segment_2;

EPoint exact(const Vec2& v) { return EPoint(v.x(), v.y()); }

struct Box {
  static constexpr double inf = std::numeric_limits<double>::infinity();
  double x0 = inf, y0 = inf, x1 = -inf, y1 = -inf;
  void add(const Vec2& v) {
    x0 = std::min(x0, v.x()), y0 = std::min(y0, v.y()), x1 = std::max(x1, v.x()), y1 = std::max(y1, v.y());
  }
  bool meets(const Box& o) const { return x0 <= o.x1 && o.x0 <= x1 && y0 <= o.y1 && o.y0 <= y1; }
  bool contains(const Vec2& v) const { return x0 <= v.x() && v.x() <= x1 && y0 <= v.y() && v.y() <= y1; }
  Box widened(double m) const { return {x0 - m, y0 - m, x1 + m, y1 + m}; }
};
Box box_of(const Points& p) {
  Box b;
  for (const Vec2& v : p) b.add(v);
  return b;
}

// An edge of Q's outer ring on C's boundary (no corner of C on its right).
bool on_hull(const Vec2& a, const Vec2& b, const Points& hull) {
  for (const Vec2& h : hull)
    if (CGAL::orientation(exact(a), exact(b), exact(h)) == CGAL::RIGHT_TURN) return false;
  return true;
}

// How a cell of C lies in Q: `inside` clear of Q's boundary (by the filter, so the closed cell
// lies in Q's interior), `touching` in closed Q but perhaps touching its boundary (the exact cut
// found the whole cell), `cut` by Q's boundary, `outside` with no interior in Q.
enum class Placement : char { inside, touching, outside, cut };

// Q's boundary as far as it can cut a cell of C (the outer ring's edges off C's boundary and
// every hole's edges), binned on a grid over C's box for the filter.
class Boundary {
 public:
  Boundary(const Region& q, const Box& extent) : extent_(extent) {
    const Points& hull = q.hull().vertices();
    auto add_ring = [&](const Points& ring, bool outer) {
      for (std::size_t i = 0; i < ring.size(); ++i) {
        const Vec2 a = ring[i], b = ring[(i + 1) % ring.size()];
        if (outer && on_hull(a, b, hull)) continue;
        Box box;
        box.add(a), box.add(b);
        boxes_.push_back(box);
        edges_.push_back({a, b});
      }
    };
    add_ring(q.outer(), true);
    for (const Points& h : q.holes()) add_ring(h, false);
    if (q.outer().size() != hull.size()) rings_.push_back(q.outer());
    for (const Points& h : q.holes()) rings_.push_back(h);
    for (const Points& r : rings_) ring_boxes_.push_back(box_of(r));
    outer_is_hull_ = q.outer().size() == hull.size();
    bins_.resize(static_cast<std::size_t>(kGrid * kGrid));
    for (int e = 0; e < static_cast<int>(boxes_.size()); ++e) {
      const auto [i0, j0, i1, j1] = bin_range(boxes_[e]);
      for (int i = i0; i <= i1; ++i)
        for (int j = j0; j <= j1; ++j) bins_[static_cast<std::size_t>(i * kGrid + j)].push_back(e);
    }
  }
  // Exact: some boundary edge meets the closed convex polygon `poly` (ccw, >= 3 corners, in
  // the box `b`): an end of the edge lies in it, or the edge meets one of its edges.
  bool meets(const std::vector<EPoint>& poly, const Box& b) const {
    const auto [i0, j0, i1, j1] = bin_range(b);
    for (int i = i0; i <= i1; ++i)
      for (int j = j0; j <= j1; ++j)
        for (int e : bins_[static_cast<std::size_t>(i * kGrid + j)]) {
          if (!boxes_[e].meets(b)) continue;
          const auto& [ea, eb] = edges_[static_cast<std::size_t>(e)];
          const ESegment edge(exact(ea), exact(eb));  // per call: no lazy object shared by threads
          bool in = true;
          for (std::size_t v = 0; v < poly.size() && in; ++v)
            in = CGAL::orientation(poly[v], poly[(v + 1) % poly.size()], edge.source()) != CGAL::RIGHT_TURN;
          if (in) return true;
          for (std::size_t v = 0; v < poly.size(); ++v)
            if (CGAL::do_intersect(edge, ESegment(poly[v], poly[(v + 1) % poly.size()]))) return true;
        }
    return false;
  }
  // Exact, for a point off Q's boundary: it lies in Q.
  bool in_region(const EPoint& p) const {
    const CGAL::Interval_nt<false> x = CGAL::approx(p.x()), y = CGAL::approx(p.y());
    auto side = [&](std::size_t r) {
      std::vector<EPoint> ring;
      for (const Vec2& v : rings_[r]) ring.push_back(exact(v));
      return CGAL::bounded_side_2(ring.begin(), ring.end(), p, Epeck());
    };
    const std::size_t first_hole = outer_is_hull_ ? 0 : 1;
    if (first_hole == 1 && side(0) != CGAL::ON_BOUNDED_SIDE) return false;
    for (std::size_t r = first_hole; r < rings_.size(); ++r) {
      const Box& b = ring_boxes_[r];  // a point surely outside a ring's box is outside the ring
      if (x.sup() < b.x0 || x.inf() > b.x1 || y.sup() < b.y0 || y.inf() > b.y1) continue;
      if (side(r) == CGAL::ON_BOUNDED_SIDE) return false;
    }
    return true;
  }
  // True when some edge's box meets `b`.
  bool near(const Box& b) const {
    const auto [i0, j0, i1, j1] = bin_range(b);
    for (int i = i0; i <= i1; ++i)
      for (int j = j0; j <= j1; ++j)
        for (int e : bins_[static_cast<std::size_t>(i * kGrid + j)])
          if (boxes_[e].meets(b)) return true;
    return false;
  }

 private:
  static constexpr int kGrid = 48;
  int bin(double v, double lo, double hi) const {
    if (!(hi > lo)) return 0;
    const double t = (v - lo) / (hi - lo) * kGrid;
    return static_cast<int>(std::clamp(std::floor(t), 0.0, static_cast<double>(kGrid - 1)));
  }
  std::array<int, 4> bin_range(const Box& b) const {
    return {bin(b.x0, extent_.x0, extent_.x1), bin(b.y0, extent_.y0, extent_.y1), bin(b.x1, extent_.x0, extent_.x1),
            bin(b.y1, extent_.y0, extent_.y1)};
  }
  Box extent_;
  std::vector<Box> boxes_;
  std::vector<std::pair<Vec2, Vec2>> edges_;  // the edges whose boxes are boxes_
  std::vector<Points> rings_;  // the outer ring (when not C's boundary), the holes
  std::vector<Box> ring_boxes_;
  bool outer_is_hull_ = true;
  std::vector<std::vector<int>> bins_;
};

CGAL::Bounded_side side_of_ring(const Points& ring, const Vec2& q) {
  std::vector<CGAL::Epick::Point_2> p;
  p.reserve(ring.size());
  for (const Vec2& v : ring) p.emplace_back(v.x(), v.y());
  return CGAL::bounded_side_2(p.begin(), p.end(), CGAL::Epick::Point_2(q.x(), q.y()), CGAL::Epick());
}

// The filter: a cell whose widened box meets no boundary edge lies wholly on one side of Q's
// boundary; one exact point test (a point of the box strictly inside C) says which side.
Placement place_by_filter(const Points& polygon, const Region& q, const Boundary& boundary,
                          const std::vector<Box>& hole_boxes, double margin) {
  if (polygon.size() < 3) return Placement::cut;
  if (boundary.near(box_of(polygon).widened(margin))) return Placement::cut;
  Vec2 r = Vec2::Zero();
  for (const Vec2& v : polygon) r += v;
  r /= static_cast<double>(polygon.size());
  const Points& hull = q.hull().vertices();
  for (std::size_t i = 0; i < hull.size(); ++i)
    if (CGAL::orientation(exact(hull[i]), exact(hull[(i + 1) % hull.size()]), exact(r)) != CGAL::LEFT_TURN)
      return Placement::cut;
  if (q.outer().size() != hull.size()) {  // outer ring not convex
    const CGAL::Bounded_side s = side_of_ring(q.outer(), r);
    if (s == CGAL::ON_BOUNDARY) return Placement::cut;
    if (s == CGAL::ON_UNBOUNDED_SIDE) return Placement::outside;
  }
  for (std::size_t h = 0; h < q.holes().size(); ++h) {
    if (!hole_boxes[h].contains(r)) continue;
    const CGAL::Bounded_side s = side_of_ring(q.holes()[h], r);
    if (s == CGAL::ON_BOUNDARY) return Placement::cut;
    if (s == CGAL::ON_BOUNDED_SIDE) return Placement::outside;
  }
  return Placement::inside;
}

// A convex polygon kept with the line of each edge (edge i from corner i to corner i + 1), so
// that a clip forms each new corner from two lines of the input: the lazy values stay shallow
// (clipping a segment whose ends were formed by earlier clips nests them, and evaluating such a
// nest exactly, as the Boolean operations then do, dominated the cut).
struct LinedPolygon {
  std::vector<EPoint> corner;
  std::vector<Epeck::Line_2> edge;
  std::vector<LineLabel> label;
  void push(const EPoint& p, const Epeck::Line_2& e, const LineLabel& l) {
    corner.push_back(p), edge.push_back(e), label.push_back(l);
  }
};

// The corner between lines `e0` and `e1`, the bisectors of {a, b} and {a, c}, is equidistant
// from a, b and c, so the bisector `l` of two of them passes through it: known without
// arithmetic. (Every Voronoi vertex is such a corner; the exact test would evaluate it exactly.)
bool passes_through_corner(const LineLabel& e0, const LineLabel& e1, const LineLabel& l) {
  if (e0[0] < 0 || e1[0] < 0 || e0 == e1) return false;
  std::array<int, 4> u = {e0[0], e0[1], e1[0], e1[1]};
  std::sort(u.begin(), u.end());
  const auto end = std::unique(u.begin(), u.end());
  if (end - u.begin() != 3) return false;
  return std::find(u.begin(), end, l[0]) != end && std::find(u.begin(), end, l[1]) != end;
}

// `poly` becomes its part on the closed positive side of `line`.
void clip_lined(LinedPolygon& poly, const Epeck::Line_2& line, const LineLabel& label) {
  const std::size_t m = poly.corner.size();
  std::vector<CGAL::Oriented_side> side(m);
  bool any_out = false;
  for (std::size_t i = 0; i < m; ++i) {
    side[i] = passes_through_corner(poly.label[(i + m - 1) % m], poly.label[i], label)
                  ? CGAL::ON_ORIENTED_BOUNDARY
                  : line.oriented_side(poly.corner[i]);
    any_out |= side[i] == CGAL::ON_NEGATIVE_SIDE;
  }
  if (!any_out) return;
  LinedPolygon out;
  for (std::size_t i = 0; i < m; ++i) {
    const std::size_t i1 = (i + 1) % m;
    const bool in = side[i] != CGAL::ON_NEGATIVE_SIDE, next_out = side[i1] == CGAL::ON_NEGATIVE_SIDE;
    if (in) {
      const bool turn = side[i] == CGAL::ON_ORIENTED_BOUNDARY && next_out;
      out.push(poly.corner[i], turn ? line : poly.edge[i], turn ? label : poly.label[i]);
    }
    if (side[i] == CGAL::ON_POSITIVE_SIDE && next_out)
      out.push(crossing_point(poly.edge[i], line), line, label);
    else if (!in && side[i1] == CGAL::ON_POSITIVE_SIDE)
      out.push(crossing_point(poly.edge[i], line), poly.edge[i], poly.label[i]);
  }
  poly = std::move(out);
}

// The bisector of p and q, p on its positive side (as CGAL::bisector), its coefficients formed
// from q - p and q + p: for nearby sites the difference is exact in doubles, so the lazy
// intervals of the corners (and of the crossings formed from these lines) stay far tighter than
// from |q|^2 - |p|^2, which cancels; rounding a piece's corner then rarely needs its exact value.
Epeck::Line_2 bisector_of(const Vec2& p, const Vec2& q) {
  const EFT dx = EFT(p.x()) - EFT(q.x()), dy = EFT(p.y()) - EFT(q.y());
  const EFT sx = EFT(p.x()) + EFT(q.x()), sy = EFT(p.y()) + EFT(q.y());
  return Epeck::Line_2(2 * dx, 2 * dy, -(dx * sx + dy * sy));
}

// V(T) ∩ C exactly: C clipped by the bisectors of each t in T with each member s of an adjacent
// cell outside T (the cell across each edge of V(T) is adjacent, so these include every edge),
// with the line of each edge.
LinedPolygon exact_lined_cell(const KSetResult& raw, int c, const Points& sites, const Points& hull) {
  const std::vector<int>& T = raw.cells[static_cast<std::size_t>(c)].sites;
  std::vector<int> others;
  for (int d : raw.adjacency[static_cast<std::size_t>(c)])
    for (int s : raw.cells[static_cast<std::size_t>(d)].sites)
      if (!std::binary_search(T.begin(), T.end(), s)) others.push_back(s);
  std::sort(others.begin(), others.end());
  others.erase(std::unique(others.begin(), others.end()), others.end());
  LinedPolygon poly;
  for (std::size_t i = 0; i < hull.size(); ++i)
    poly.push(exact(hull[i]), Epeck::Line_2(exact(hull[i]), exact(hull[(i + 1) % hull.size()])),
              {-1 - static_cast<int>(i), -1 - static_cast<int>(i)});
  for (int t : T)
    for (int s : others) {
      const Vec2 &pt = sites[static_cast<std::size_t>(t)], &ps = sites[static_cast<std::size_t>(s)];
      if (pt == ps) continue;  // coincident: the tie rule, decided by the build
      clip_lined(poly, bisector_of(pt, ps), {std::min(t, s), std::max(t, s)});
      if (poly.corner.size() < 3) break;
    }
  LinedPolygon kept;  // a cell without interior can repeat a corner: its edge then has no length
  for (std::size_t i = 0; i < poly.corner.size(); ++i) {
    if (!kept.corner.empty() && kept.corner.back() == poly.corner[i]) {
      kept.edge.back() = poly.edge[i], kept.label.back() = poly.label[i];
      continue;
    }
    kept.push(poly.corner[i], poly.edge[i], poly.label[i]);
  }
  while (kept.corner.size() > 1 && kept.corner.back() == kept.corner.front())
    kept.corner.pop_back(), kept.edge.pop_back(), kept.label.pop_back();
  return kept;
}

EPolygon ccw_polygon(const Points& ring) {
  EPolygon p;
  for (const Vec2& v : ring) p.push_back(exact(v));
  if (p.is_clockwise_oriented()) p.reverse_orientation();
  return p;
}

// A ring rounded, consecutive repeats merged, started at its lowest (then leftmost) corner.
template <class Range>
Points rounded_ring(const Range& ring, double scale) {
  Points out;
  for (const EPoint& p : ring) {
    const Vec2 v(round_exact(p.x(), scale), round_exact(p.y(), scale));
    if (out.empty() || out.back() != v) out.push_back(v);
  }
  while (out.size() > 1 && out.back() == out.front()) out.pop_back();
  std::rotate(out.begin(), std::min_element(out.begin(), out.end(), [](const Vec2& a, const Vec2& b) {
                return a.y() != b.y() ? a.y() < b.y() : a.x() < b.x();
              }), out.end());
  return out;
}

// A cell's exact boundary edges, each with the label of its line (direct_clip.hpp).
struct BoundaryEdges {
  std::vector<ESegment> segment;
  std::vector<LineLabel> line;
};

// The exact edges of a ring (no closing repeat), their lines unknown.
template <class Range>
void add_edges(const Range& ring, BoundaryEdges& edges) {
  const auto begin = std::begin(ring), end = std::end(ring);
  for (auto v = begin; v != end; ++v) {
    edges.segment.emplace_back(*v, std::next(v) == end ? *begin : *std::next(v));
    edges.line.push_back(kUnknownLine);
  }
}

// What the cut needs of Q besides the filter: the holes and their boxes, and the outer ring
// (when not convex) as the chains of the direct clip: its runs of edges off C's boundary, each
// from one point of C's boundary to another, or the whole ring when no edge lies on C's
// boundary. Doubles only: each cell forms its own exact points (no lazy object is shared by
// threads).
struct CutContext {
  const Region& q;
  double scale;
  CutOptions options;
  std::vector<Box> hole_boxes, run_boxes;
  std::vector<Points> runs;
  bool outer_closed = false;

  CutContext(const Region& region, double s, const CutOptions& o) : q(region), scale(s), options(o) {
    for (const Points& h : q.holes()) hole_boxes.push_back(box_of(h));
    const Points &outer = q.outer(), &hull = q.hull().vertices();
    if (outer.size() == hull.size()) return;
    const std::size_t n = outer.size();
    std::size_t first = n;  // an edge on C's boundary
    for (std::size_t i = 0; i < n && first == n; ++i)
      if (on_hull(outer[i], outer[(i + 1) % n], hull)) first = i;
    if (first == n) {
      runs.push_back(outer), outer_closed = true;
    } else {
      Points run;
      for (std::size_t k = 1; k <= n; ++k) {
        const std::size_t i = (first + k) % n;
        if (k < n && !on_hull(outer[i], outer[(i + 1) % n], hull)) {
          if (run.empty()) run.push_back(outer[i]);
          run.push_back(outer[(i + 1) % n]);
        } else if (!run.empty()) {
          runs.push_back(std::move(run));
          run.clear();
        }
      }
    }
    for (const Points& r : runs) run_boxes.push_back(box_of(r));
  }
  // The chains whose boxes meet `b`, exact.
  std::vector<BoundaryChain> chains_near(const Box& b) const {
    std::vector<BoundaryChain> out;
    auto add = [&](const Points& ring, bool closed, bool hole) {
      BoundaryChain& c = out.emplace_back();
      c.closed = closed, c.hole = hole;
      for (const Vec2& v : ring) c.points.push_back(exact(v));
    };
    for (std::size_t r = 0; r < runs.size(); ++r)
      if (run_boxes[r].meets(b)) add(runs[r], outer_closed, false);
    for (std::size_t h = 0; h < q.holes().size(); ++h)
      if (hole_boxes[h].meets(b)) add(q.holes()[h], true, true);
    return out;
  }
};

// P ∩ Q by CGAL's regularised Boolean operations (the exact path for every configuration).
std::vector<EPwh> boolean_parts(const EPolygon& p, const CutContext& ctx, const Box& pbox) {
  EPolygonSet set(p);
  if (ctx.q.outer().size() != ctx.q.hull().size()) set.intersection(ccw_polygon(ctx.q.outer()));
  for (std::size_t h = 0; h < ctx.q.holes().size(); ++h)
    if (ctx.hole_boxes[h].meets(pbox)) set.difference(ccw_polygon(ctx.q.holes()[h]));
  std::vector<EPwh> parts;
  set.polygons_with_holes(std::back_inserter(parts));
  return parts;
}

bool lower(const EPoint& a, const EPoint& b) { return CGAL::compare_yx(a, b) == CGAL::SMALLER; }

void start_lowest(EPolygon& p) {
  auto& c = p.container();
  std::rotate(c.begin(), std::min_element(c.begin(), c.end(), lower), c.end());
}

// Each ring started at its lowest (then leftmost) exact point, the holes and the pieces sorted
// by theirs: the triangulation, and so the triangles and their order, then depends on the
// pieces only, not on the path (direct clip or Boolean operations) that found them.
void canonical_parts(std::vector<EPwh>& parts) {
  for (EPwh& part : parts) {
    start_lowest(part.outer_boundary());
    for (auto h = part.holes_begin(); h != part.holes_end(); ++h) start_lowest(*h);
    std::sort(part.holes_begin(), part.holes_end(), [](const EPolygon& a, const EPolygon& b) { return lower(a[0], b[0]); });
  }
  std::sort(parts.begin(), parts.end(),
            [](const EPwh& a, const EPwh& b) { return lower(a.outer_boundary()[0], b.outer_boundary()[0]); });
}

// The cell's pieces, triangles, exact moments and (unless null) exact boundary edges from the
// parts of P ∩ Q.
void fill_cut_cell(KSetCell& cell, const std::vector<EPwh>& parts, double scale, BoundaryEdges* edges) {
  cell.polygon.clear();
  cell.pieces.clear();
  cell.triangles.clear();
  double area = 0.0;
  Vec2 moment = Vec2::Zero();
  CGAL::Polygon_triangulation_decomposition_2<Epeck> triangulate;
  for (const EPwh& part : parts) {
    CellPiece piece{rounded_ring(part.outer_boundary(), scale), {}};
    if (edges) add_edges(part.outer_boundary().vertices(), *edges);
    for (auto h = part.holes_begin(); h != part.holes_end(); ++h) {
      piece.holes.push_back(rounded_ring(*h, scale));
      if (edges) add_edges(h->vertices(), *edges);
    }
    cell.pieces.push_back(std::move(piece));
    std::vector<EPolygon> tris;
    triangulate(part, std::back_inserter(tris));
    for (EPolygon& t : tris) {
      if (t.is_clockwise_oriented()) t.reverse_orientation();  // integration wants ccw
      const EFT a = t.area();
      const EPoint g = CGAL::centroid(t[0], t[1], t[2]);
      area += CGAL::to_double(a);
      moment += CGAL::to_double(a) * Vec2(CGAL::to_double(g.x()), CGAL::to_double(g.y()));
      Points tri;
      for (const EPoint& v : t.vertices()) tri.emplace_back(round_exact(v.x(), scale), round_exact(v.y(), scale));
      cell.triangles.push_back(std::move(tri));
    }
  }
  std::sort(cell.pieces.begin(), cell.pieces.end(), [](const CellPiece& a, const CellPiece& b) {
    const Vec2 &u = a.outer[0], &v = b.outer[0];
    return u.y() != v.y() ? u.y() < v.y() : u.x() < v.x();
  });
  cell.moments = std::make_pair(area, area > 0 ? Vec2(moment / area) : Vec2(cell.pieces[0].outer[0]));
}

// The cut cell's pieces, triangles, moments and exact boundary edges (`edges`); false when
// V(T) ∩ Q has no interior, or when it is the whole of V(T) ∩ C (then `wholly_inside`). The
// direct clip first; the Boolean operations when it declines (`how` says which and why).
bool cut_cell(KSetCell& cell, const LinedPolygon& lined, const CutContext& ctx, bool& wholly_inside,
              BoundaryEdges& edges, ClipOutcome& how) {
  wholly_inside = false;
  how = ClipOutcome::not_tried;
  const std::vector<EPoint>& poly = lined.corner;
  EPolygon p(poly.begin(), poly.end());
  if (poly.size() < 3 || p.area() <= 0) return false;
  Box pbox;
  for (const EPoint& v : poly) pbox.add(Vec2(CGAL::to_double(v.x()), CGAL::to_double(v.y())));
  pbox = pbox.widened(1e-9 * ctx.scale);
  std::vector<EPwh> parts;
  if (!ctx.options.boolean_operations_only) {
    std::vector<EPoint> outer;
    if (ctx.q.outer().size() != ctx.q.hull().size())
      for (const Vec2& v : ctx.q.outer()) outer.push_back(exact(v));
    DirectClip direct = clip_convex_cell(poly, lined.edge, lined.label, ctx.chains_near(pbox), outer);
    how = direct.outcome;
    if (how == ClipOutcome::empty) return false;
    wholly_inside = how == ClipOutcome::whole;
    if (how == ClipOutcome::pieces || wholly_inside) {
      parts = std::move(direct.parts);
      edges = {std::move(direct.cell_arcs), std::move(direct.arc_lines)};
    }
  }
  const bool direct = how == ClipOutcome::pieces || wholly_inside;
  if (!direct) {
    parts = boolean_parts(p, ctx, pbox);
    if (parts.empty()) return false;
    wholly_inside = parts.size() == 1 && !parts[0].has_holes() && parts[0].outer_boundary().area() == p.area();
    if (wholly_inside) {
      add_edges(poly, edges);
      edges.line = lined.label;  // P's own edges: their lines are known
    }
  }
  if (wholly_inside) return false;
  canonical_parts(parts);
  fill_cut_cell(cell, parts, ctx.scale, direct ? nullptr : &edges);
  return true;
}

// The sign of orientation(a, b, c) when the lazy intervals decide it.
std::optional<CGAL::Orientation> orientation_by_intervals(const EPoint& a, const EPoint& b, const EPoint& c) {
  using I = CGAL::Interval_nt<true>;
  auto in = [](const EFT& v) {
    const CGAL::Interval_nt<false> i = CGAL::approx(v);
    return I(i.inf(), i.sup());
  };
  const CGAL::Uncertain<CGAL::Orientation> o =
      CGAL::orientationC2(in(a.x()), in(a.y()), in(b.x()), in(b.y()), in(c.x()), in(c.y()));
  if (CGAL::is_certain(o)) return CGAL::get_certain(o);
  return std::nullopt;
}

// Two collinear segments overlap in more than a point, as the intervals of their ends show (an
// overlap of positive length in x or in y is one along the line); false when they do not show it.
bool overlap_by_intervals(const ESegment& e, const ESegment& f) {
  for (int axis = 0; axis < 2; ++axis) {
    auto range = [axis](const ESegment& s) {  // {an upper bound of the low end, a lower bound of the high end}
      // copies: x() and y() are temporaries
      const CGAL::Interval_nt<false> a = CGAL::approx(axis ? s.source().y() : s.source().x());
      const CGAL::Interval_nt<false> b = CGAL::approx(axis ? s.target().y() : s.target().x());
      return std::make_pair(std::min(a.sup(), b.sup()), std::max(a.inf(), b.inf()));
    };
    const auto u = range(e), v = range(f);
    if (std::min(u.second, v.second) > std::max(u.first, v.first)) return true;
  }
  return false;
}

// Two collinear segments overlap in more than a point, exactly (lexicographic order is the
// order along the line).
bool collinear_overlap(const ESegment& e, const ESegment& f) {
  if (overlap_by_intervals(e, f)) return true;
  const EPoint lo = std::max(std::min(e.source(), e.target()), std::min(f.source(), f.target()));
  const EPoint hi = std::min(std::max(e.source(), e.target()), std::max(f.source(), f.target()));
  return lo < hi;
}

// Two regularised cells (T = `ta`, `tb`) whose boundaries (exact edges) share a segment of
// positive length: two collinear edges that overlap in more than a point. Edges on the same
// labelled line are collinear by construction, and share nothing when both cells lie on the
// same side of it (interiors disjoint; a bisector's side is that of its site in T; C's edges
// have all cells on one side); others that the intervals show apart are skipped; the rest are
// decided exactly.
bool share_boundary_segment(const BoundaryEdges& a, const std::vector<int>& ta, const BoundaryEdges& b,
                            const std::vector<int>& tb) {
  auto side = [](const std::vector<int>& t, const LineLabel& l) { return std::binary_search(t.begin(), t.end(), l[0]); };
  // 1: same line, opposite sides; 0: same line, same side; -1: not known to be the same line
  auto facing = [&](std::size_t i, std::size_t j) {
    if (a.line[i] == kUnknownLine || a.line[i] != b.line[j]) return -1;
    return a.line[i][0] >= 0 && side(ta, a.line[i]) != side(tb, b.line[j]) ? 1 : 0;
  };
  // First the facing pairs whose overlap the intervals show (an adjacent pair's shared edge,
  // as a rule): no exact evaluation; then every pair, exactly.
  for (std::size_t i = 0; i < a.segment.size(); ++i)
    for (std::size_t j = 0; j < b.segment.size(); ++j)
      if (facing(i, j) == 1 && overlap_by_intervals(a.segment[i], b.segment[j])) return true;
  for (std::size_t i = 0; i < a.segment.size(); ++i) {
    const ESegment& e = a.segment[i];
    const CGAL::Bbox_2 eb = e.bbox();
    for (std::size_t j = 0; j < b.segment.size(); ++j) {
      const ESegment& f = b.segment[j];
      if (!CGAL::do_overlap(eb, f.bbox())) continue;
      if (const int on_line = facing(i, j); on_line >= 0) {
        if (on_line == 1 && collinear_overlap(e, f)) return true;
        continue;
      }
      auto apart = [&](const EPoint& p) {
        const auto o = orientation_by_intervals(e.source(), e.target(), p);
        return o && *o != CGAL::COLLINEAR;
      };
      if (apart(f.source()) || apart(f.target())) continue;
      if (CGAL::orientation(e.source(), e.target(), f.source()) == CGAL::COLLINEAR &&
          CGAL::orientation(e.source(), e.target(), f.target()) == CGAL::COLLINEAR && collinear_overlap(e, f))
        return true;
    }
  }
  return false;
}

// The closed convex cells P and R (exact, ccw, disjoint interiors, their edges' lines labelled)
// share a segment of positive length: it lies along an edge of each (predicates only: no
// point is constructed).
bool share_segment(const std::vector<EPoint>& p, const std::vector<LineLabel>& lp, const std::vector<int>& tp,
                   const std::vector<EPoint>& r, const std::vector<LineLabel>& lr, const std::vector<int>& tr) {
  BoundaryEdges a, b;
  add_edges(p, a);
  add_edges(r, b);
  a.line = lp, b.line = lr;
  return share_boundary_segment(a, tp, b, tr);
}

// Closed cells V(T) and V(T') meet in a point at most when T △ T' holds three sites at
// distinct places: a common point is equidistant from all of them (each site of T \ T' is no
// farther from it than each of T' \ T, and the reverse), so it is their circumcentre, if any.
bool meet_in_a_point_at_most(const std::vector<int>& a, const std::vector<int>& b, const Points& sites) {
  std::vector<int> diff;
  std::set_symmetric_difference(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(diff));
  Points at;
  for (int s : diff) {
    const Vec2& p = sites[static_cast<std::size_t>(s)];
    if (std::find(at.begin(), at.end(), p) == at.end()) at.push_back(p);
    if (at.size() == 3) return true;
  }
  return false;
}

// Adjacency in Q (issue 20): a shared boundary segment of positive length inside Q. The pieces
// of a cut or touching cell are regularised (the direct clip or CGAL's Boolean operations), so
// that where two cells meet only inside an obstacle, across its corner or along its edge, their
// pieces share no boundary segment (the direct clip's cells keep only their edges along P's
// boundary: a segment along Q's boundary is never shared, direct_clip.hpp). A cell clear of Q's boundary lies in Q's interior: with it, a segment
// shared in C is one inside Q.
class AdjacencyInRegion {
 public:
  AdjacencyInRegion(const KSetResult& raw, const Points& sites, const std::vector<Placement>& placement,
                    const std::vector<std::vector<EPoint>>& exact_polygon,
                    const std::vector<std::vector<LineLabel>>& exact_lines, const std::vector<BoundaryEdges>& edges)
      : raw_(raw), sites_(sites), placement_(placement), exact_polygon_(exact_polygon), exact_lines_(exact_lines),
        edges_(edges) {}
  // The cells (indices into raw) whose exact polygon the test of a pair will need beyond those
  // the cut computed: a cell clear of Q's boundary with a neighbour, neither certified.
  bool needs_exact_polygon(int c) const {
    const KSetCell& cell = raw_.cells[static_cast<std::size_t>(c)];
    if (placement_[static_cast<std::size_t>(c)] != Placement::inside || cell.edges_certified) return false;
    for (int d : raw_.adjacency[static_cast<std::size_t>(c)])
      if (!raw_.cells[static_cast<std::size_t>(d)].edges_certified) return true;
    return false;
  }
  // Cells c and d (kept, adjacent in C) are adjacent in Q.
  bool operator()(int c, int d) const {
    const auto uc = static_cast<std::size_t>(c), ud = static_cast<std::size_t>(d);
    if (placement_[uc] == Placement::inside || placement_[ud] == Placement::inside) {
      if (raw_.cells[uc].edges_certified || raw_.cells[ud].edges_certified) return true;
      if (meet_in_a_point_at_most(raw_.cells[uc].sites, raw_.cells[ud].sites, sites_)) return false;
      return share_segment(exact_polygon_[uc], exact_lines_[uc], raw_.cells[uc].sites, exact_polygon_[ud],
                           exact_lines_[ud], raw_.cells[ud].sites);
    }
    if (meet_in_a_point_at_most(raw_.cells[uc].sites, raw_.cells[ud].sites, sites_)) return false;
    return share_boundary_segment(edges_[uc], raw_.cells[uc].sites, edges_[ud], raw_.cells[ud].sites);
  }

 private:
  const KSetResult& raw_;
  const Points& sites_;
  const std::vector<Placement>& placement_;
  const std::vector<std::vector<EPoint>>& exact_polygon_;
  const std::vector<std::vector<LineLabel>>& exact_lines_;
  const std::vector<BoundaryEdges>& edges_;
};

// A cell of C (exact, convex, ccw) that Q's boundary does not meet lies in Q's interior or
// outside closed Q: which, by one exact point test (its corners' mean is strictly inside it).
// nullopt when the boundary meets it (or it has no interior: the cut decides).
std::optional<Placement> clear_of_boundary(const std::vector<EPoint>& poly, const Boundary& boundary) {
  if (poly.size() < 3 || !has_positive_area(poly)) return std::nullopt;
  Box b;
  for (const EPoint& v : poly) {
    const CGAL::Interval_nt<false> x = CGAL::approx(v.x()), y = CGAL::approx(v.y());  // copies: x() is a temporary
    b.add(Vec2(x.inf(), y.inf())), b.add(Vec2(x.sup(), y.sup()));
  }
  if (boundary.meets(poly, b)) return std::nullopt;
  EFT sx = 0, sy = 0;
  for (const EPoint& v : poly) sx += v.x(), sy += v.y();
  const EFT m = static_cast<int>(poly.size());
  return boundary.in_region(EPoint(sx / m, sy / m)) ? Placement::inside : Placement::outside;
}

}  // namespace

void cut_to_region(KSetResult& raw, const Points& sites, const Region& region, const Parallelism& parallel,
                   const CutOptions& options) {
  const int nc = static_cast<int>(raw.cells.size());
  const Points& hull = region.hull().vertices();
  const double scale = largest_abs_coordinate(hull);
  const double margin = 1e-11 * scale;  // ~1000 times the rounding of the cells' corners
  const Boundary boundary(region, box_of(hull));
  const CutContext ctx(region, scale, options);
  std::vector<Placement> placement(static_cast<std::size_t>(nc));
  std::vector<std::vector<EPoint>> exact_polygon(static_cast<std::size_t>(nc));
  std::vector<std::vector<LineLabel>> exact_lines(static_cast<std::size_t>(nc));  // of exact_polygon's edges
  std::vector<BoundaryEdges> edges(static_cast<std::size_t>(nc));  // of the cut or touching cells
  std::vector<ClipOutcome> how(static_cast<std::size_t>(nc), ClipOutcome::not_tried);
  for_chunks(parallel, nc, 64, [&](int begin, int end) {
    for (int c = begin; c < end; ++c) {
      KSetCell& cell = raw.cells[static_cast<std::size_t>(c)];
      Placement& where = placement[static_cast<std::size_t>(c)];
      where = place_by_filter(cell.polygon, region, boundary, ctx.hole_boxes, margin);
      if (where != Placement::cut) continue;
      const LinedPolygon lined = exact_lined_cell(raw, c, sites, hull);
      std::vector<EPoint>& poly = exact_polygon[static_cast<std::size_t>(c)];
      poly = lined.corner;
      exact_lines[static_cast<std::size_t>(c)] = lined.label;
      if (const auto clear = clear_of_boundary(poly, boundary)) {
        where = *clear;  // most cells the box filter sends here: exact and cheap
        continue;
      }
      bool wholly_inside = false;
      if (!cut_cell(cell, lined, ctx, wholly_inside, edges[static_cast<std::size_t>(c)], how[static_cast<std::size_t>(c)]))
        where = wholly_inside ? Placement::touching : Placement::outside;
    }
  });
  if (options.outcomes) {
    options.outcomes->assign(static_cast<std::size_t>(ClipOutcome::not_tried) + 1, 0);
    for (ClipOutcome o : how) ++(*options.outcomes)[static_cast<std::size_t>(o)];
  }
  const AdjacencyInRegion adjacent(raw, sites, placement, exact_polygon, exact_lines, edges);
  for_chunks(parallel, nc, 64, [&](int begin, int end) {
    for (int c = begin; c < end; ++c)
      if (adjacent.needs_exact_polygon(c)) {
        LinedPolygon lined = exact_lined_cell(raw, c, sites, hull);
        exact_polygon[static_cast<std::size_t>(c)] = std::move(lined.corner);
        exact_lines[static_cast<std::size_t>(c)] = std::move(lined.label);
      }
  });
  // Renumber the kept cells (still sorted by T) and decide their adjacency in Q.
  std::vector<int> renumber(static_cast<std::size_t>(nc), -1);
  int kept = 0;
  for (int c = 0; c < nc; ++c)
    if (placement[static_cast<std::size_t>(c)] != Placement::outside) renumber[static_cast<std::size_t>(c)] = kept++;
  KSetResult out;
  out.stats = std::move(raw.stats);
  out.cells.resize(static_cast<std::size_t>(kept));
  out.adjacency.resize(static_cast<std::size_t>(kept));
  for (int c = 0; c < nc; ++c) {
    const int nc_new = renumber[static_cast<std::size_t>(c)];
    if (nc_new < 0) continue;
    for (int d : raw.adjacency[static_cast<std::size_t>(c)]) {
      const int nd_new = renumber[static_cast<std::size_t>(d)];
      if (nd_new < 0 || d < c || !adjacent(c, d)) continue;
      out.adjacency[static_cast<std::size_t>(nc_new)].push_back(nd_new);
      out.adjacency[static_cast<std::size_t>(nd_new)].push_back(nc_new);
    }
  }
  for (int c = 0; c < nc; ++c)
    if (renumber[static_cast<std::size_t>(c)] >= 0)
      out.cells[static_cast<std::size_t>(renumber[static_cast<std::size_t>(c)])] = std::move(raw.cells[static_cast<std::size_t>(c)]);
  for (auto& list : out.adjacency) std::sort(list.begin(), list.end());
  raw = std::move(out);
}

}  // namespace hovcov::detail
