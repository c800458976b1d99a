// SPDX-License-Identifier: GPL-3.0-or-later
#include "hovcov/quadrature/fan_triangulation.hpp"

#include <algorithm>
#include <cmath>

#include "hovcov/quadrature/quadrature_config.hpp"

namespace hovcov {
namespace {

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

double signed_area(const Points& p) {
  double s = 0;
  for (std::size_t i = 0; i < p.size(); ++i) s += cross(p[i] - p[0], p[(i + 1) % p.size()] - p[0]);
  return 0.5 * s;
}

Points counter_clockwise(const Points& polygon) {
  Points ccw = polygon;
  if (signed_area(ccw) < 0) std::reverse(ccw.begin(), ccw.end());
  return ccw;
}

double diameter(const Points& p) {
  Vec2 lo = p[0], hi = p[0];
  for (const auto& v : p) { lo = lo.cwiseMin(v); hi = hi.cwiseMax(v); }
  return (hi - lo).norm();
}

bool contains_ccw(const Points& ccw, const Vec2& point) {
  const double slack = config::fan_point_inside_rel_tol * diameter(ccw);
  for (std::size_t i = 0; i < ccw.size(); ++i) {
    const Vec2 a = ccw[i], b = ccw[(i + 1) % ccw.size()];
    const double len = (b - a).norm();
    if (len == 0) continue;
    // Signed distance of the point to the left of edge a->b.
    if (cross(b - a, point - a) / len < -slack) return false;
  }
  return true;
}

}  // namespace

bool convex_polygon_contains(const Points& polygon, const Vec2& point) {
  if (polygon.size() < 3) return false;
  return contains_ccw(counter_clockwise(polygon), point);
}

std::vector<Triangle> fan_triangulation(const Points& polygon, const Vec2& fan_point) {
  std::vector<Triangle> out;
  if (polygon.size() < 3) return out;
  const Points ccw = counter_clockwise(polygon);
  const double area = std::abs(signed_area(ccw));
  if (!(area > 0)) return out;
  Vec2 c = fan_point;
  if (!contains_ccw(ccw, c)) {
    c = Vec2::Zero();
    for (const auto& v : ccw) c += v;
    c /= static_cast<double>(ccw.size());
  }
  const double min_area = config::fan_triangle_min_rel_area * area;
  for (std::size_t i = 0; i < ccw.size(); ++i) {
    const Vec2& a = ccw[i];
    const Vec2& b = ccw[(i + 1) % ccw.size()];
    if (0.5 * cross(a - c, b - c) > min_area) out.push_back({c, a, b});
  }
  return out;
}

}  // namespace hovcov
