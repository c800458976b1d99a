// SPDX-License-Identifier: GPL-3.0-or-later
#include "hovcov/geometry/convex_polygon.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "hovcov/error.hpp"
#include "point_text.hpp"

namespace hovcov {
namespace {

using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using P2 = Epick::Point_2;

P2 to_cgal(const Vec2& v) { return P2(v.x(), v.y()); }

std::string describe(const Vec2& v) { return detail::point_text(v); }

// Lexicographic (y, x) comparison: exact on doubles.
int compare_yx(const Vec2& a, const Vec2& b) {
  if (a.y() != b.y()) return a.y() < b.y() ? -1 : 1;
  if (a.x() != b.x()) return a.x() < b.x() ? -1 : 1;
  return 0;
}

}  // namespace

AreaCentroid polygon_area_centroid(const Points& ccw) {
  const std::size_t m = ccw.size();
  if (m < 3) {
    Vec2 mean = Vec2::Zero();
    for (const auto& v : ccw) mean += v;
    return {0.0, m ? Vec2(mean / static_cast<double>(m)) : Vec2(Vec2::Zero())};
  }
  // Shoelace about the first vertex: cancellation stays relative to the polygon's size.
  const Vec2 o = ccw[0];
  double twice_area = 0.0;
  Vec2 moment = Vec2::Zero();
  for (std::size_t i = 1; i + 1 < m; ++i) {
    const Vec2 a = ccw[i] - o;
    const Vec2 b = ccw[i + 1] - o;
    const double cross = a.x() * b.y() - a.y() * b.x();
    twice_area += cross;
    moment += cross * (a + b);
  }
  if (twice_area == 0.0) {
    Vec2 mean = Vec2::Zero();
    for (const auto& v : ccw) mean += v;
    return {0.0, mean / static_cast<double>(m)};
  }
  return {0.5 * twice_area, o + moment / (3.0 * twice_area)};
}

double largest_abs_coordinate(const Points& points) {
  double s = 0.0;
  for (const Vec2& q : points) s = std::max({s, std::abs(q.x()), std::abs(q.y())});
  return s;
}

double polygon_perimeter(const Points& polygon) {
  double p = 0.0;
  for (std::size_t i = 0; i < polygon.size(); ++i) p += (polygon[(i + 1) % polygon.size()] - polygon[i]).norm();
  return p;
}

ConvexPolygon::ConvexPolygon(const Points& input) {
  if (input.size() < 3)
    throw InvalidInput("region: a polygon needs at least 3 vertices (got " +
                       std::to_string(input.size()) + ")");
  for (std::size_t i = 0; i < input.size(); ++i)
    if (!std::isfinite(input[i].x()) || !std::isfinite(input[i].y()))
      throw InvalidInput("region: vertex " + std::to_string(i) + " " + describe(input[i]) +
                         " is not finite");

  // Drop consecutive duplicates (a repeated closing vertex among them).
  Points v;
  for (std::size_t i = 0; i < input.size(); ++i)
    if (v.empty() || v.back() != input[i]) v.push_back(input[i]);
  while (v.size() > 1 && v.back() == v.front()) v.pop_back();
  if (v.size() < 3)
    throw InvalidInput("region: fewer than 3 distinct vertices (zero area)");

  bool all_collinear = true;
  for (std::size_t i = 2; i < v.size() && all_collinear; ++i)
    all_collinear = CGAL::collinear(to_cgal(v[0]), to_cgal(v[1]), to_cgal(v[i]));
  if (all_collinear) throw InvalidInput("region: zero area (all vertices are collinear)");

  // Drop vertices in the middle of a straight edge; a collinear vertex that is not between its
  // neighbours folds the outline back onto itself.
  bool removed = true;
  while (removed && v.size() >= 3) {
    removed = false;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const Vec2& a = v[(i + v.size() - 1) % v.size()];
      const Vec2& b = v[i];
      const Vec2& c = v[(i + 1) % v.size()];
      if (CGAL::collinear(to_cgal(a), to_cgal(b), to_cgal(c))) {
        if (!CGAL::collinear_are_strictly_ordered_along_line(to_cgal(a), to_cgal(b), to_cgal(c)))
          throw InvalidInput("region: self-intersecting, the outline folds back at vertex " +
                             describe(b));
        v.erase(v.begin() + static_cast<std::ptrdiff_t>(i));
        removed = true;
        break;
      }
    }
  }

  // Locally convex: every turn has the same sign.
  const std::size_t m = v.size();
  int turn_sign = 0;
  for (std::size_t i = 0; i < m; ++i) {
    const auto o = CGAL::orientation(to_cgal(v[i]), to_cgal(v[(i + 1) % m]), to_cgal(v[(i + 2) % m]));
    const int s = o == CGAL::LEFT_TURN ? 1 : -1;
    if (turn_sign == 0) turn_sign = s;
    if (s != turn_sign)
      throw InvalidInput("region: not convex (the turn at vertex " + describe(v[(i + 1) % m]) +
                         " goes the other way)");
  }
  // A locally convex closed outline is simple iff it winds once, i.e. has exactly one
  // lowest and one highest vertex along the cycle (a pentagram has two of each).
  int direction_changes = 0;
  for (std::size_t i = 0; i < m; ++i) {
    const int before = compare_yx(v[(i + m - 1) % m], v[i]);
    const int after = compare_yx(v[i], v[(i + 1) % m]);
    if (before != after) ++direction_changes;
  }
  if (direction_changes != 2)
    throw InvalidInput("region: self-intersecting (the outline winds around more than once)");

  if (turn_sign < 0) std::reverse(v.begin(), v.end());
  vertices_ = std::move(v);
  const AreaCentroid ac = polygon_area_centroid(vertices_);
  area_ = ac.area;
  centroid_ = ac.centroid;
}

bool ConvexPolygon::contains(const Vec2& q) const {
  const std::size_t m = vertices_.size();
  for (std::size_t i = 0; i < m; ++i)
    if (CGAL::orientation(to_cgal(vertices_[i]), to_cgal(vertices_[(i + 1) % m]), to_cgal(q)) ==
        CGAL::RIGHT_TURN)
      return false;
  return true;
}

}  // namespace hovcov
