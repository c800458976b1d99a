// SPDX-License-Identifier: GPL-3.0-or-later
#include "support/brute_force_oracle.hpp"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_2_algorithms.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

namespace hovcov::test {
namespace {

using Kernel = CGAL::Epeck;
using FT = Kernel::FT;
using EPoint = Kernel::Point_2;
using ELine = Kernel::Line_2;
using EVector = Kernel::Vector_2;

/// A line a x + b y + c = 0, kept both exactly (for predicates and constructions) and in double
/// (for the heuristic pre-clip). For a bisector constraint the allowed side is a x + b y + c <= 0.
/// Every line (Q's edges too) is oriented so that the allowed side is a x + b y + c <= 0.
struct HalfPlane {
  ELine line;
  EVector direction;      ///< (b, -a): the outward normal (a, b) turned by -90 degrees
  EVector neg_direction;  ///< -direction
  double da = 0, db = 0, dc = 0;
};

HalfPlane make_line(const FT& a, const FT& b, const FT& c) {
  HalfPlane h{ELine(a, b, c), EVector(b, -a), EVector(-b, a)};
  h.da = CGAL::to_double(a);
  h.db = CGAL::to_double(b);
  h.dc = CGAL::to_double(c);
  return h;
}

/// The intersection of two non-parallel lines. One lazy construction from the original lines
/// (not a chain of arithmetic nodes), so that exact re-evaluation stays cheap and shallow
/// however many clips a polygon went through. CGAL's line intersection reports no point when
/// the interval approximation of the point overflows (lines of sites a subnormal distance
/// apart: it tests is_finite on the intervals); the point is then formed by Cramer's rule
/// from the lines' coefficients, in lazy exact arithmetic.
EPoint intersect(const HalfPlane& l1, const HalfPlane& l2) {
  const auto x = CGAL::intersection(l1.line, l2.line);
  if (const EPoint* p = x ? boost::get<EPoint>(&*x) : nullptr) return *p;
  const ELine &a = l1.line, &b = l2.line;
  const FT det = a.a() * b.b() - b.a() * a.b();
  if (CGAL::is_zero(det)) throw std::logic_error("brute_force_order_k: parallel lines do not meet");
  return EPoint((a.b() * b.c() - b.b() * a.c()) / det, (b.a() * a.c() - a.a() * b.c()) / det);
}

/// Exact convex polygon: vertex i and the index of the line carrying edge (i, i+1).
struct ExactPolygon {
  std::vector<EPoint> vertices;
  std::vector<int> edge_lines;
};

/// Clips `poly` by the closed half-plane a x + b y + c <= 0 of `lines[h]`. Returns false if the
/// result has zero area (the caller then discards the subset). Exact.
bool clip_exact(ExactPolygon& poly, int h, const std::vector<HalfPlane>& lines) {
  const ELine& line = lines[h].line;
  const std::size_t m = poly.vertices.size();
  // side: -1 strictly allowed, 0 on the line, +1 strictly forbidden.
  std::vector<int> side(m);
  bool any_inside = false;
  bool any_outside = false;
  for (std::size_t i = 0; i < m; ++i) {
    const CGAL::Oriented_side s = line.oriented_side(poly.vertices[i]);
    side[i] = s == CGAL::ON_POSITIVE_SIDE ? 1 : (s == CGAL::ON_NEGATIVE_SIDE ? -1 : 0);
    any_inside = any_inside || side[i] < 0;
    any_outside = any_outside || side[i] > 0;
  }
  // A convex polygon of positive area keeps positive area iff one vertex is strictly inside.
  if (!any_inside) return false;
  if (!any_outside) return true;
  ExactPolygon out;
  out.vertices.reserve(m + 1);
  out.edge_lines.reserve(m + 1);
  for (std::size_t i = 0; i < m; ++i) {
    const std::size_t j = (i + 1) % m;
    const int li = poly.edge_lines[i];
    if (side[i] <= 0) {
      out.vertices.push_back(poly.vertices[i]);
      out.edge_lines.push_back(side[i] == 0 && side[j] > 0 ? h : li);
      if (side[i] < 0 && side[j] > 0) {
        out.vertices.push_back(intersect(lines[li], lines[h]));
        out.edge_lines.push_back(h);
      }
    } else if (side[j] < 0) {
      out.vertices.push_back(intersect(lines[li], lines[h]));
      out.edge_lines.push_back(li);
    }
  }
  poly = std::move(out);
  return true;
}

/// Double-precision polygon with the line of each edge (i, i+1), as in `ExactPolygon`.
struct DoublePolygon {
  std::vector<Vec2> vertices;
  std::vector<int> edge_lines;
};

/// Double-precision twin of `clip_exact`: a heuristic only, it chooses which exact tests to do.
/// Returns false, leaving `poly` unchanged and the line's values at its vertices in `value`,
/// when no vertex is strictly inside; sets `cut` if the polygon changed.
bool clip_double(DoublePolygon& poly, DoublePolygon& scratch, std::vector<double>& value, int h,
                 const std::vector<HalfPlane>& lines, bool& cut) {
  const HalfPlane& hp = lines[static_cast<std::size_t>(h)];
  const std::size_t m = poly.vertices.size();
  value.assign(m, 0.0);
  bool any_inside = false;
  bool any_outside = false;
  for (std::size_t i = 0; i < m; ++i) {
    value[i] = hp.da * poly.vertices[i].x() + hp.db * poly.vertices[i].y() + hp.dc;
    any_inside = any_inside || value[i] < 0;
    any_outside = any_outside || value[i] > 0;
  }
  cut = any_outside;
  if (!any_inside) return false;
  if (!any_outside) return true;
  scratch.vertices.clear();
  scratch.edge_lines.clear();
  for (std::size_t i = 0; i < m; ++i) {
    const std::size_t j = (i + 1) % m;
    const int li = poly.edge_lines[i];
    const double vi = value[i], vj = value[j];
    auto crossing = [&] { return poly.vertices[i] + vi / (vi - vj) * (poly.vertices[j] - poly.vertices[i]); };
    if (vi <= 0) {
      scratch.vertices.push_back(poly.vertices[i]);
      scratch.edge_lines.push_back(vi == 0 && vj > 0 ? h : li);
      if (vi < 0 && vj > 0) {
        scratch.vertices.push_back(crossing());
        scratch.edge_lines.push_back(h);
      }
    } else if (vj < 0) {
      scratch.vertices.push_back(crossing());
      scratch.edge_lines.push_back(li);
    }
  }
  std::swap(poly, scratch);
  return true;
}

/// Exact certificate that lines l1, l2 (non-parallel) and h leave no area: with X = l1 ∩ l2 and
/// the cone C = {l1 <= 0, l2 <= 0}, if -n_h is a non-negative combination of n1 and n2 then
/// h(x) - h(X) = -λ1 l1(x) - λ2 l2(x) >= 0 on C, so h(X) >= 0 puts C ∩ {h <= 0} inside the
/// line h = 0. (Cross products of directions equal those of the normals they are turned from.)
bool certify_no_area(int l1, int l2, int h, const std::vector<HalfPlane>& lines) {
  const HalfPlane& a = lines[static_cast<std::size_t>(l1)];
  const HalfPlane& b = lines[static_cast<std::size_t>(l2)];
  const HalfPlane& c = lines[static_cast<std::size_t>(h)];
  const CGAL::Orientation s = CGAL::orientation(a.direction, b.direction);
  if (s == CGAL::COLLINEAR) return false;
  const CGAL::Orientation s1 = CGAL::orientation(a.direction, c.neg_direction);
  const CGAL::Orientation s2 = CGAL::orientation(c.neg_direction, b.direction);
  if ((s1 != s && s1 != CGAL::COLLINEAR) || (s2 != s && s2 != CGAL::COLLINEAR)) return false;
  return c.line.oriented_side(intersect(a, b)) != CGAL::ON_NEGATIVE_SIDE;
}

double rounded(const FT& x) {
  x.exact();  // refines the cached interval to the exact value, so to_double is accurate
  return CGAL::to_double(x);
}

/// Removes vertices lying on the segment between their neighbours (exact).
void drop_collinear(std::vector<EPoint>& v) {
  bool changed = true;
  while (changed && v.size() >= 3) {
    changed = false;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const std::size_t m = v.size();
      const EPoint& prev = v[(i + m - 1) % m];
      const EPoint& next = v[(i + 1) % m];
      if (v[i] == prev || CGAL::orientation(prev, v[i], next) == CGAL::COLLINEAR) {
        v.erase(v.begin() + static_cast<std::ptrdiff_t>(i));
        changed = true;
        break;
      }
    }
  }
}

/// Exact separating-edge test for closed convex ccw polygons (no repeated vertices): they are
/// disjoint iff some edge of one has the whole other polygon strictly on its outer (right) side.
/// (The Minkowski difference A - B is a convex polygon whose edges are edges of A and of -B; the
/// origin lies outside it iff one of those edge lines strictly separates it.)
bool touch_exact(const std::vector<EPoint>& a, const std::vector<EPoint>& b) {
  auto separated_by_edge_of = [](const std::vector<EPoint>& p, const std::vector<EPoint>& q) {
    for (std::size_t i = 0; i < p.size(); ++i) {
      const EPoint& s = p[i];
      const EPoint& t = p[(i + 1) % p.size()];
      bool all_right = true;
      for (const EPoint& x : q) {
        if (CGAL::orientation(s, t, x) != CGAL::RIGHT_TURN) {
          all_right = false;
          break;
        }
      }
      if (all_right) return true;
    }
    return false;
  };
  return !separated_by_edge_of(a, b) && !separated_by_edge_of(b, a);
}

std::vector<EPoint> to_exact(const Points& pts) {
  std::vector<EPoint> out;
  out.reserve(pts.size());
  for (const Vec2& p : pts) out.emplace_back(p.x(), p.y());
  return out;
}

/// Cleans and orients the region outline exactly: drops repeats and collinear corners, makes it ccw.
std::vector<EPoint> clean_region(const Points& region) {
  for (const Vec2& p : region) {
    if (!std::isfinite(p.x()) || !std::isfinite(p.y())) {
      throw std::invalid_argument("brute_force_order_k: region vertex is not finite");
    }
  }
  std::vector<EPoint> v = to_exact(region);
  drop_collinear(v);
  if (v.size() < 3) throw std::invalid_argument("brute_force_order_k: region has zero area");
  FT twice_area = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const EPoint& p = v[i];
    const EPoint& q = v[(i + 1) % v.size()];
    twice_area += p.x() * q.y() - q.x() * p.y();
  }
  if (CGAL::sign(twice_area) == CGAL::NEGATIVE) std::reverse(v.begin(), v.end());
  return v;
}

struct ExactAreaCentroid {
  FT area;
  FT cx, cy;
};

ExactAreaCentroid exact_area_centroid(const std::vector<EPoint>& v) {
  FT twice_area = 0, mx = 0, my = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const EPoint& p = v[i];
    const EPoint& q = v[(i + 1) % v.size()];
    const FT cross = p.x() * q.y() - q.x() * p.y();
    twice_area += cross;
    mx += (p.x() + q.x()) * cross;
    my += (p.y() + q.y()) * cross;
  }
  return {twice_area / 2, mx / (3 * twice_area), my / (3 * twice_area)};
}

}  // namespace

std::size_t binomial(int n, int k) {
  if (k < 0 || k > n) return 0;
  k = std::min(k, n - k);
  std::size_t r = 1;
  for (int i = 1; i <= k; ++i) {
    const std::size_t num = static_cast<std::size_t>(n - k + i);
    if (r > std::numeric_limits<std::size_t>::max() / num) {
      return std::numeric_limits<std::size_t>::max();
    }
    r = r * num / static_cast<std::size_t>(i);  // exact: r * num is divisible by i
  }
  return r;
}

bool convex_polygons_touch(const Points& a, const Points& b) {
  std::vector<EPoint> ea = to_exact(a), eb = to_exact(b);
  drop_collinear(ea);
  drop_collinear(eb);
  return touch_exact(ea, eb);
}

namespace {
// Every k-subset's exact cell V(T) ∩ Q of positive area, in lexicographic order of T (the
// body of brute_force_order_k before rounding).
struct ExactCells {
  std::vector<std::vector<int>> subsets;
  std::vector<std::vector<EPoint>> cells;
};
ExactCells enumerate_exact_cells(const Points& sites, const std::vector<EPoint>& region, int k);
}  // namespace

namespace {
ExactCells enumerate_exact_cells(const Points& sites, const std::vector<EPoint>& region, int k) {

  const int n = static_cast<int>(sites.size());
  if (n < 2 || k < 1 || k > n - 1) {
    throw std::invalid_argument("brute_force_order_k: need n >= 2 and 1 <= k <= n-1, got n = " +
                                std::to_string(n) + ", k = " + std::to_string(k));
  }
  for (const Vec2& p : sites) {
    if (!std::isfinite(p.x()) || !std::isfinite(p.y())) {
      throw std::invalid_argument("brute_force_order_k: site is not finite");
    }
  }
  const int m = static_cast<int>(region.size());

  // Lines 0..m-1: Q's edges (edge i from corner i to i+1). Line m + v*n + w: the bisector
  // constraint "q is at least as close to v as to w", 2 q·(w - v) - (|w|^2 - |v|^2) <= 0.
  std::vector<HalfPlane> lines;
  lines.reserve(static_cast<std::size_t>(m + n * n));
  for (int i = 0; i < m; ++i) {
    const EPoint& p = region[static_cast<std::size_t>(i)];
    const EPoint& q = region[static_cast<std::size_t>((i + 1) % m)];
    // The interior (left of p->q) is where a x + b y + c < 0 with (a, b) = (q.y - p.y, p.x - q.x).
    const FT a = q.y() - p.y(), b = p.x() - q.x();
    lines.push_back(make_line(a, b, -(a * p.x() + b * p.y())));
  }
  std::vector<FT> sx, sy, sq;
  for (const Vec2& p : sites) {
    sx.emplace_back(p.x());
    sy.emplace_back(p.y());
    sq.push_back(sx.back() * sx.back() + sy.back() * sy.back());
  }
  std::vector<char> coincident(static_cast<std::size_t>(n * n), 0);
  for (int v = 0; v < n; ++v) {
    for (int w = 0; w < n; ++w) {
      coincident[static_cast<std::size_t>(v * n + w)] = sites[static_cast<std::size_t>(v)] ==
                                                        sites[static_cast<std::size_t>(w)];
      if (v == w || coincident[static_cast<std::size_t>(v * n + w)]) {
        lines.push_back(make_line(FT(1), FT(0), FT(0)));  // placeholder, never used
        continue;
      }
      const auto vi = static_cast<std::size_t>(v), wi = static_cast<std::size_t>(w);
      lines.push_back(make_line(2 * (sx[wi] - sx[vi]), 2 * (sy[wi] - sy[vi]), sq[vi] - sq[wi]));
    }
  }

  ExactPolygon region_poly;
  region_poly.vertices = region;
  DoublePolygon region_double;
  for (int i = 0; i < m; ++i) {
    region_poly.edge_lines.push_back(i);
    region_double.edge_lines.push_back(i);
    const EPoint& p = region[static_cast<std::size_t>(i)];
    region_double.vertices.emplace_back(CGAL::to_double(p.x()), CGAL::to_double(p.y()));
  }

  ExactCells result;

  std::vector<int> subset(static_cast<std::size_t>(k));
  for (int i = 0; i < k; ++i) subset[static_cast<std::size_t>(i)] = i;
  std::vector<char> in_subset(static_cast<std::size_t>(n), 0);
  std::vector<int> constraints, order;
  std::vector<char> cutting;
  DoublePolygon dpoly, scratch;
  std::vector<double> values;
  while (true) {
    std::fill(in_subset.begin(), in_subset.end(), 0);
    for (int v : subset) in_subset[static_cast<std::size_t>(v)] = 1;

    // The constraints of T, with the tie rule for coincident sites.
    constraints.clear();
    bool tie_rule_kills = false;
    for (int v : subset) {
      for (int w = 0; w < n && !tie_rule_kills; ++w) {
        if (in_subset[static_cast<std::size_t>(w)]) continue;
        if (coincident[static_cast<std::size_t>(v * n + w)]) {
          if (v > w) tie_rule_kills = true;  // w is closer than v everywhere
          continue;                          // v < w: holds everywhere
        }
        constraints.push_back(m + v * n + w);
      }
      if (tie_rule_kills) break;
    }
    if (tie_rule_kills) constraints.clear();

    bool dead = tie_rule_kills;
    if (!dead) {
      // Heuristic pre-clip in double, remembering which constraints cut.
      dpoly = region_double;
      cutting.assign(constraints.size(), 0);
      int killer = -1;
      for (std::size_t c = 0; c < constraints.size(); ++c) {
        bool cut = false;
        if (!clip_double(dpoly, scratch, values, constraints[c], lines, cut)) {
          killer = static_cast<int>(c);
          break;
        }
        cutting[c] = cut;
      }
      if (killer >= 0) {
        // Double says no area: certify exactly with the killer and the two lines at the vertex
        // of the double polygon that the killer excludes least.
        const std::size_t mv = dpoly.vertices.size();
        const std::size_t best = static_cast<std::size_t>(
            std::min_element(values.begin(), values.end()) - values.begin());
        dead = certify_no_area(dpoly.edge_lines[(best + mv - 1) % mv], dpoly.edge_lines[best],
                               constraints[static_cast<std::size_t>(killer)], lines);
        if (!dead) cutting[static_cast<std::size_t>(killer)] = 1;
      }
    }
    if (!dead) {
      // Exact clipping by every constraint: those that cut in double first.
      order.clear();
      for (std::size_t c = 0; c < constraints.size(); ++c) {
        if (cutting[c]) order.push_back(constraints[c]);
      }
      for (std::size_t c = 0; c < constraints.size(); ++c) {
        if (!cutting[c]) order.push_back(constraints[c]);
      }
      ExactPolygon poly = region_poly;
      for (int c : order) {
        if (!clip_exact(poly, c, lines)) {
          dead = true;
          break;
        }
      }
      if (!dead) {
        std::vector<EPoint> verts = poly.vertices;
        drop_collinear(verts);
        if (verts.size() >= 3) {
          result.subsets.push_back(subset);
          result.cells.push_back(std::move(verts));
        }
      }
    }

    // Next k-subset in lexicographic order.
    int i = k - 1;
    while (i >= 0 && subset[static_cast<std::size_t>(i)] == n - k + i) --i;
    if (i < 0) break;
    ++subset[static_cast<std::size_t>(i)];
    for (int j = i + 1; j < k; ++j) {
      subset[static_cast<std::size_t>(j)] = subset[static_cast<std::size_t>(j - 1)] + 1;
    }
  }

  return result;
}
}  // namespace

OracleDiagram brute_force_order_k(const Points& sites, const Points& region_ccw, int k) {
  const std::vector<EPoint> region = clean_region(region_ccw);
  const ExactCells all = enumerate_exact_cells(sites, region, k);
  OracleDiagram result;
  const std::vector<std::vector<EPoint>>& exact_cells = all.cells;
  FT area_sum = 0;
  for (std::size_t c = 0; c < exact_cells.size(); ++c) {
    const std::vector<EPoint>& verts = exact_cells[c];
    const ExactAreaCentroid ac = exact_area_centroid(verts);
    area_sum += ac.area;
    OracleCell cell;
    cell.sites = all.subsets[c];
    for (const EPoint& p : verts) cell.polygon.emplace_back(rounded(p.x()), rounded(p.y()));
    cell.area = rounded(ac.area);
    cell.centroid = Vec2(rounded(ac.cx), rounded(ac.cy));
    result.cells.push_back(std::move(cell));
  }
  // Adjacency: interval bounding boxes (guaranteed to contain the exact polygons) filter out
  // far pairs; the rest are decided by the exact separating-edge test.
  const std::size_t num = exact_cells.size();
  std::vector<CGAL::Bbox_2> boxes;
  for (const auto& cell : exact_cells) {
    CGAL::Bbox_2 box = cell.front().bbox();
    for (const EPoint& p : cell) box += p.bbox();
    boxes.push_back(box);
  }
  result.adjacency.assign(num, {});
  for (std::size_t a = 0; a < num; ++a) {
    for (std::size_t b = a + 1; b < num; ++b) {
      if (!CGAL::do_overlap(boxes[a], boxes[b])) continue;
      if (touch_exact(exact_cells[a], exact_cells[b])) {
        result.adjacency[a].push_back(static_cast<int>(b));
        result.adjacency[b].push_back(static_cast<int>(a));
      }
    }
  }
  for (auto& list : result.adjacency) std::sort(list.begin(), list.end());

  result.exact_areas_tile_region = area_sum == exact_area_centroid(region).area;
  return result;
}

namespace {

// Twice the signed area and twice-area-weighted first moments (times 3) of a closed chain.
struct ExactMoments {
  FT twice_area = 0, mx = 0, my = 0;
};
ExactMoments chain_moments(const std::vector<EPoint>& v) {
  ExactMoments m;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const EPoint& p = v[i];
    const EPoint& q = v[(i + 1) % v.size()];
    const FT cross = p.x() * q.y() - q.x() * p.y();
    m.twice_area += cross;
    m.mx += (p.x() + q.x()) * cross;
    m.my += (p.y() + q.y()) * cross;
  }
  return m;
}

// Sutherland-Hodgman: the closed chain `ring` (any simple polygon) clipped by the closed convex
// ccw `window`. Its shoelace moments are those of ring ∩ window (zero-width bridges add none).
std::vector<EPoint> clip_chain(std::vector<EPoint> ring, const std::vector<EPoint>& window) {
  for (std::size_t w = 0; w < window.size() && !ring.empty(); ++w) {
    const EPoint& a = window[w];
    const EPoint& b = window[(w + 1) % window.size()];
    const Kernel::Line_2 line(a, b);
    std::vector<EPoint> out;
    const std::size_t m = ring.size();
    for (std::size_t i = 0; i < m; ++i) {
      const EPoint& p = ring[i];
      const EPoint& q = ring[(i + 1) % m];
      const CGAL::Orientation sp = CGAL::orientation(a, b, p), sq = CGAL::orientation(a, b, q);
      if (sp != CGAL::RIGHT_TURN) out.push_back(p);
      if ((sp == CGAL::RIGHT_TURN && sq == CGAL::LEFT_TURN) || (sp == CGAL::LEFT_TURN && sq == CGAL::RIGHT_TURN)) {
        const auto x = CGAL::intersection(Kernel::Segment_2(p, q), line);
        out.push_back(*boost::get<EPoint>(&*x));
      }
    }
    ring = std::move(out);
  }
  return ring;
}

std::vector<EPoint> ccw_exact(const Points& ring) {
  std::vector<EPoint> v = to_exact(ring);
  if (CGAL::is_negative(chain_moments(v).twice_area)) std::reverse(v.begin(), v.end());
  return v;
}

// Strictly inside Q: strictly inside the outer ring and strictly outside every hole.
bool in_open_region(const EPoint& p, const std::vector<EPoint>& outer, const std::vector<std::vector<EPoint>>& holes) {
  if (CGAL::bounded_side_2(outer.begin(), outer.end(), p, Kernel()) != CGAL::ON_BOUNDED_SIDE) return false;
  for (const auto& h : holes)
    if (CGAL::bounded_side_2(h.begin(), h.end(), p, Kernel()) != CGAL::ON_UNBOUNDED_SIDE) return false;
  return true;
}

// The closed convex cells a and b share a segment of positive length inside Q (issue 20's
// rule). Their intersection s is a segment or a point (disjoint interiors). Where s runs in
// Q's interior the cells lie on both sides of it within Q; where it runs inside a hole, outside
// the outer ring or along Q's boundary (Q then on one side only) they do not meet in Q. So: cut
// s at every point where it meets a ring's edge (edges along s give both ends) and test the
// middle of each sub-segment for Q's interior.
bool share_segment_in_region(const std::vector<EPoint>& a, const std::vector<EPoint>& b,
                             const std::vector<EPoint>& outer, const std::vector<std::vector<EPoint>>& holes) {
  std::vector<EPoint> s = clip_chain(a, b);
  std::sort(s.begin(), s.end());
  s.erase(std::unique(s.begin(), s.end()), s.end());
  if (s.size() < 2) return false;
  const EPoint p = s.front(), q = s.back();  // lexicographic extremes: the segment's ends
  const Kernel::Segment_2 seg(p, q);
  std::vector<EPoint> cuts = {p, q};
  auto add_cuts = [&](const std::vector<EPoint>& ring) {
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const auto x = CGAL::intersection(seg, Kernel::Segment_2(ring[i], ring[(i + 1) % ring.size()]));
      if (!x) continue;
      if (const EPoint* pt = boost::get<EPoint>(&*x)) cuts.push_back(*pt);
      else if (const auto* overlap = boost::get<Kernel::Segment_2>(&*x)) {
        cuts.push_back(overlap->source());
        cuts.push_back(overlap->target());
      }
    }
  };
  add_cuts(outer);
  for (const auto& h : holes) add_cuts(h);
  std::sort(cuts.begin(), cuts.end());  // lexicographic order is the order along the segment
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i)
    if (in_open_region(CGAL::midpoint(cuts[i], cuts[i + 1]), outer, holes)) return true;
  return false;
}

}  // namespace

OracleDiagram brute_force_order_k_with_holes(const Points& sites, const Points& outer, const std::vector<Points>& holes,
                                             int k) {
  double x0 = outer[0].x(), x1 = x0, y0 = outer[0].y(), y1 = y0;
  for (const Vec2& p : outer) x0 = std::min(x0, p.x()), x1 = std::max(x1, p.x()), y0 = std::min(y0, p.y()), y1 = std::max(y1, p.y());
  const std::vector<EPoint> box = clean_region({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}});
  const ExactCells all = enumerate_exact_cells(sites, box, k);
  const std::vector<EPoint> q_outer = ccw_exact(outer);
  std::vector<std::vector<EPoint>> q_holes;
  for (const Points& h : holes) q_holes.push_back(ccw_exact(h));
  OracleDiagram result;
  std::vector<std::size_t> kept;
  FT area_sum = 0;
  for (std::size_t c = 0; c < all.cells.size(); ++c) {
    ExactMoments m = chain_moments(clip_chain(q_outer, all.cells[c]));
    for (const auto& h : q_holes) {
      const ExactMoments mh = chain_moments(clip_chain(h, all.cells[c]));
      m.twice_area -= mh.twice_area, m.mx -= mh.mx, m.my -= mh.my;
    }
    if (!CGAL::is_positive(m.twice_area)) continue;
    area_sum += m.twice_area;
    OracleCell cell;
    cell.sites = all.subsets[c];
    cell.area = rounded(m.twice_area / 2);
    cell.centroid = Vec2(rounded(m.mx / (3 * m.twice_area)), rounded(m.my / (3 * m.twice_area)));
    result.cells.push_back(std::move(cell));
    kept.push_back(c);
  }
  result.adjacency.assign(kept.size(), {});
  for (std::size_t a = 0; a < kept.size(); ++a)
    for (std::size_t b = a + 1; b < kept.size(); ++b) {
      const auto &ca = all.cells[kept[a]], &cb = all.cells[kept[b]];
      if (!touch_exact(ca, cb) || !share_segment_in_region(ca, cb, q_outer, q_holes)) continue;
      result.adjacency[a].push_back(static_cast<int>(b));
      result.adjacency[b].push_back(static_cast<int>(a));
    }
  FT q_twice = chain_moments(q_outer).twice_area;
  for (const auto& h : q_holes) q_twice -= chain_moments(h).twice_area;
  result.exact_areas_tile_region = area_sum == q_twice;
  return result;
}

}  // namespace hovcov::test
