// SPDX-License-Identifier: GPL-3.0-or-later
#include "hovcov/quadrature/distance_moments.hpp"

#include <algorithm>
#include <cmath>

#include "distance_edge_term.hpp"
#include "hovcov/quadrature/polygon_moments.hpp"
#include "hovcov/quadrature/quadrature_config.hpp"

namespace hovcov {
namespace {

// Twice the signed area and the bounding box's diagonal.
double twice_area(std::span<const Vec2> p) {
  double s = 0;
  for (std::size_t i = 1; i + 1 < p.size(); ++i) {
    const Vec2 u = p[i] - p[0], v = p[i + 1] - p[0];
    s += u.x() * v.y() - u.y() * v.x();
  }
  return s;
}

}  // namespace

DistanceMoments distance_moments(std::span<const Vec2> polygon, const Vec2& p) {
  DistanceMoments out;
  const std::size_t m = polygon.size();
  if (m < 3) return out;
  const double area2 = twice_area(polygon);
  if (!(area2 != 0)) return out;
  Vec2 lo = polygon[0], hi = polygon[0];
  double nearest = (polygon[0] - p).squaredNorm();
  for (const Vec2& v : polygon) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
    nearest = std::min(nearest, (v - p).squaredNorm());
  }
  const double diameter = (hi - lo).norm();
  if (std::sqrt(nearest) > config::distance_moments_far_ratio * diameter) {
    const PolygonMoments mom = polygon_moments(polygon, 0, polygon[0]);  // small local sums
    const Vec2 r = (mom.centroid() + polygon[0]) - p;
    out.distance = mom.area * r.norm();
    out.towards = -mom.area * r.normalized();
    return out;
  }
  const double orientation = area2 > 0 ? 1.0 : -1.0;
  double distance3 = 0;  // 3 * distance
  Vec2 a = polygon[m - 1] - p;
  double ra = a.norm();
  for (std::size_t i = 0; i < m; ++i) {
    const Vec2 b = polygon[i] - p;
    const double rb = b.norm();
    detail::add_distance_edge_term(a, ra, b, rb, 1.0, distance3, out.towards);
    a = b;
    ra = rb;
  }
  out.distance = orientation * distance3 / 3.0;
  out.towards *= orientation;
  return out;
}

}  // namespace hovcov
