// SPDX-License-Identifier: GPL-3.0-or-later
#include "hovcov/quadrature/site_fan.hpp"

#include <cmath>

#include "hovcov/quadrature/quadrature_config.hpp"

namespace hovcov {
namespace {

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

}  // namespace

std::vector<SignedTriangle> site_fan(const Points& polygon, const Vec2& apex) {
  std::vector<SignedTriangle> out;
  const std::size_t m = polygon.size();
  if (m < 3) return out;
  double twice_area = 0;
  for (std::size_t i = 0; i < m; ++i)
    twice_area += cross(polygon[i] - polygon[0], polygon[(i + 1) % m] - polygon[0]);
  if (!(std::abs(twice_area) > 0)) return out;
  const bool ccw = twice_area > 0;
  // Near-zero triangles (apex on an edge's line) hold an integral of ~0; the same threshold as
  // fan_triangulation, relative to the polygon's area.
  const double min_area = config::fan_triangle_min_rel_area * 0.5 * std::abs(twice_area);
  for (std::size_t j = 0; j < m; ++j) {
    // Counter-clockwise order whatever the input's orientation.
    const std::size_t i0 = ccw ? j : m - 1 - j;
    const std::size_t i1 = ccw ? (j + 1) % m : (2 * m - 2 - j) % m;
    const Vec2& a = polygon[i0];
    const Vec2& b = polygon[i1];
    const double area = 0.5 * cross(a - apex, b - apex);
    if (std::abs(area) > min_area) out.push_back({{apex, a, b}, area});
  }
  return out;
}

}  // namespace hovcov
