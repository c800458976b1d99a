// SPDX-License-Identifier: GPL-3.0-or-later
#include "hovcov/geometry/region.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/convex_hull_2.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "hovcov/error.hpp"
#include "point_text.hpp"

namespace hovcov {
namespace {

using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using P2 = Epick::Point_2;
using S2 = Epick::Segment_2;

P2 to_cgal(const Vec2& v) { return P2(v.x(), v.y()); }

std::string describe(const Vec2& v) { return detail::point_text(v); }

// A ring being cleaned: its corners and each one's index as given (for messages).
struct Ring {
  std::string name;  // "outer boundary" or "hole h"
  int id = -1;       // -1 outer, h for hole h
  Points v;
  std::vector<int> index;
  std::string corner(std::size_t i) const {
    return "vertex " + std::to_string(index[i]) + " " + describe(v[i]);
  }
  S2 edge(std::size_t i) const { return {to_cgal(v[i]), to_cgal(v[(i + 1) % v.size()])}; }
};

// `at`: the corner (in the cleaned ring) the message is about, or npos.
constexpr std::size_t npos = static_cast<std::size_t>(-1);
[[noreturn]] void fail(const Ring& r, std::size_t at, const std::string& what) {
  throw InvalidRegion("region: " + r.name + ": " + what, r.id, at == npos ? -1 : r.index[at]);
}

// Drops repeated corners and corners in the middle of a straight edge; a collinear corner not
// between its neighbours is a spike (the ring folds back on itself).
void clean(Ring& r) {
  Ring kept{r.name, r.id, {}, {}};
  for (std::size_t i = 0; i < r.v.size(); ++i)
    if (kept.v.empty() || kept.v.back() != r.v[i]) kept.v.push_back(r.v[i]), kept.index.push_back(r.index[i]);
  while (kept.v.size() > 1 && kept.v.back() == kept.v.front()) kept.v.pop_back(), kept.index.pop_back();
  r = std::move(kept);
  bool removed = true;
  while (removed && r.v.size() >= 3) {
    removed = false;
    const std::size_t m = r.v.size();
    for (std::size_t i = 0; i < m && !removed; ++i) {
      const P2 a = to_cgal(r.v[(i + m - 1) % m]), b = to_cgal(r.v[i]), c = to_cgal(r.v[(i + 1) % m]);
      if (!CGAL::collinear(a, b, c)) continue;
      if (!CGAL::collinear_are_strictly_ordered_along_line(a, b, c))
        fail(r, i, "not simple: the ring folds back on itself at " + r.corner(i));
      r.v.erase(r.v.begin() + static_cast<std::ptrdiff_t>(i));
      r.index.erase(r.index.begin() + static_cast<std::ptrdiff_t>(i));
      removed = true;
    }
  }
  if (r.v.size() < 3) fail(r, npos, "fewer than 3 distinct, non-collinear vertices (zero area)");
}

bool boxes_meet(const S2& a, const S2& b) { return CGAL::do_overlap(a.bbox(), b.bbox()); }

// Simple: no two edges meet except consecutive ones at their common corner (clean() has ruled
// out consecutive edges that overlap).
void check_simple(const Ring& r) {
  const std::size_t m = r.v.size();
  for (std::size_t i = 0; i < m; ++i)
    for (std::size_t j = i + 2; j < m; ++j) {
      if (i == 0 && j == m - 1) continue;  // consecutive across the closing corner
      const S2 a = r.edge(i), b = r.edge(j);
      if (boxes_meet(a, b) && CGAL::do_intersect(a, b))
        fail(r, j, "not simple: the edge from " + r.corner(i) + " meets the edge from " + r.corner(j));
    }
}

// No edge of `a` meets an edge of `b` (touching included).
void check_apart(const Ring& a, const Ring& b, const std::string& relation) {
  for (std::size_t i = 0; i < a.v.size(); ++i)
    for (std::size_t j = 0; j < b.v.size(); ++j) {
      const S2 ea = a.edge(i), eb = b.edge(j);
      if (boxes_meet(ea, eb) && CGAL::do_intersect(ea, eb))
        fail(a, i, relation + ": its edge from " + a.corner(i) + " meets the edge of the " + b.name + " from " +
                    b.corner(j));
    }
}

CGAL::Bounded_side side_of(const Points& ring, const Vec2& q) {
  std::vector<P2> p;
  p.reserve(ring.size());
  for (const Vec2& v : ring) p.push_back(to_cgal(v));
  return CGAL::bounded_side_2(p.begin(), p.end(), to_cgal(q), Epick());
}

bool counter_clockwise(const Points& ring) {
  std::vector<P2> p;
  for (const Vec2& v : ring) p.push_back(to_cgal(v));
  return CGAL::orientation_2(p.begin(), p.end(), Epick()) == CGAL::COUNTERCLOCKWISE;
}

Ring ring_of(const Points& input, std::string name, int id) {
  Ring r{std::move(name), id, input, {}};
  for (std::size_t i = 0; i < input.size(); ++i) {
    r.index.push_back(static_cast<int>(i));
    if (!std::isfinite(input[i].x()) || !std::isfinite(input[i].y())) fail(r, i, r.corner(i) + " is not finite");
  }
  if (input.size() < 3) fail(r, npos, "a ring needs at least 3 vertices (got " + std::to_string(input.size()) + ")");
  clean(r);
  check_simple(r);
  return r;
}

bool all_left_turns(const Points& v);

// The outer ring itself when convex (so that a convex Region builds exactly as its ConvexPolygon).
Points hull_of(const Points& outer) {
  if (all_left_turns(outer)) return outer;
  std::vector<P2> p, h;
  for (const Vec2& v : outer) p.push_back(to_cgal(v));
  CGAL::convex_hull_2(p.begin(), p.end(), std::back_inserter(h));
  Points out;
  for (const P2& q : h) out.emplace_back(q.x(), q.y());
  return out;
}

// The validated outer ring, counter-clockwise (the hull is taken from it).
Points validated_outer(const Points& outer) {
  Ring r = ring_of(outer, "outer boundary", -1);
  if (!counter_clockwise(r.v)) std::reverse(r.v.begin(), r.v.end());
  return r.v;
}

bool all_left_turns(const Points& v) {
  const std::size_t m = v.size();
  for (std::size_t i = 0; i < m; ++i)
    if (CGAL::orientation(to_cgal(v[i]), to_cgal(v[(i + 1) % m]), to_cgal(v[(i + 2) % m])) != CGAL::LEFT_TURN)
      return false;
  return true;
}

}  // namespace

Region::Region(const Points& outer, const std::vector<Points>& holes)
    : outer_(validated_outer(outer)), hull_(hull_of(outer_)) {
  Ring outer_ring{"outer boundary", -1, outer_, {}};
  // Messages name the corners as given; the orientation may have been reversed, so find them.
  for (const Vec2& v : outer_)
    outer_ring.index.push_back(static_cast<int>(std::find(outer.begin(), outer.end(), v) - outer.begin()));
  std::vector<Ring> rings;
  for (std::size_t h = 0; h < holes.size(); ++h) {
    Ring r = ring_of(holes[h], "hole " + std::to_string(h), static_cast<int>(h));
    check_apart(r, outer_ring, "not strictly inside the outer boundary");
    if (side_of(outer_, r.v[0]) != CGAL::ON_BOUNDED_SIDE)
      fail(r, 0, "not inside the outer boundary (" + r.corner(0) + " lies outside it)");
    for (const Ring& other : rings) {
      check_apart(r, other, "not disjoint from the " + other.name);
      if (side_of(other.v, r.v[0]) == CGAL::ON_BOUNDED_SIDE) fail(r, 0, "lies inside the " + other.name);
      if (side_of(r.v, other.v[0]) == CGAL::ON_BOUNDED_SIDE) fail(r, npos, "contains the " + other.name);
    }
    rings.push_back(std::move(r));
  }
  for (Ring& r : rings) {
    if (counter_clockwise(r.v)) std::reverse(r.v.begin(), r.v.end());
    holes_.push_back(std::move(r.v));
  }
  convex_ = holes_.empty() && all_left_turns(outer_);
  const AreaCentroid o = polygon_area_centroid(outer_);
  double area = o.area;
  Vec2 moment = o.area * o.centroid;
  for (const Points& h : holes_) {
    const AreaCentroid c = polygon_area_centroid(h);  // clockwise: negative area
    area += c.area;
    moment += c.area * c.centroid;
  }
  area_ = area;
  centroid_ = moment / area;
}

Region::Region(const ConvexPolygon& convex)
    : outer_(convex.vertices()), hull_(convex), convex_(true), area_(convex.area()), centroid_(convex.centroid()) {}

bool Region::contains(const Vec2& q) const {
  if (side_of(outer_, q) == CGAL::ON_UNBOUNDED_SIDE) return false;
  for (const Points& h : holes_)
    if (side_of(h, q) == CGAL::ON_BOUNDED_SIDE) return false;
  return true;
}

Vec2 nearest_point_in(const Region& region, const Vec2& q) {
  if (region.contains(q)) return q;
  Vec2 best = q;
  double best_d2 = std::numeric_limits<double>::infinity();
  auto scan = [&](const Points& ring) {
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const Vec2 a = ring[i], e = ring[(i + 1) % ring.size()] - a;
      const double t = std::clamp((q - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
      const Vec2 p = a + t * e;
      const double d2 = (p - q).squaredNorm();
      if (d2 < best_d2) best_d2 = d2, best = p;
    }
  };
  scan(region.outer());
  for (const Points& h : region.holes()) scan(h);
  return best;
}

}  // namespace hovcov
