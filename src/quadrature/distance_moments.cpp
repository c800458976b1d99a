// SPDX-License-Identifier: GPL-3.0-or-later
#include "hovcov/quadrature/distance_moments.hpp"

#include <algorithm>
#include <cmath>

#include "hovcov/quadrature/polygon_moments.hpp"
#include "hovcov/quadrature/quadrature_config.hpp"

namespace hovcov {
namespace {

// ln(t + rho), rho = sqrt(h^2 + t^2), without cancellation for t < 0 (h != 0 there).
double log_t_plus_rho(double t, double rho, double log_abs_h) {
  return t >= 0 ? std::log(t + rho) : 2.0 * log_abs_h - std::log(rho - t);
}

// ln((tb + rb) / (ta + ra)) on an edge a -> b of length len at distance |h| > 0 from p. With
// both ends on one side of the foot the ratio is near 1 for a short edge far from p: log1p of
// its excess, rb - ra = (b - a).(b + a) / (ra + rb) and tb - ta = len, so no cancellation.
double log_ratio(const Vec2& a, double ta, double ra, const Vec2& b, double tb, double rb,
                 double len, double h) {
  const double drho = (b - a).dot(b + a) / (ra + rb);
  if (ta >= 0 && tb >= 0) return std::log1p((len + drho) / (ta + ra));
  if (ta < 0 && tb < 0) return std::log1p((len - drho) / (rb - tb));  // (ra - ta)/(rb - tb)
  const double log_abs_h = std::log(std::abs(h));
  return log_t_plus_rho(tb, rb, log_abs_h) - log_t_plus_rho(ta, ra, log_abs_h);
}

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
    const Vec2 e = b - a;
    const double len = e.norm();
    if (len > 0) {
      const Vec2 u = e / len;
      const Vec2 n(u.y(), -u.x());  // outward for a counter-clockwise outline
      const double h = a.dot(n), ta = a.dot(u), tb = b.dot(u);
      double I = tb * rb - ta * ra;
      if (h != 0 && ra > 0 && rb > 0) I += h * h * log_ratio(a, ta, ra, b, tb, rb, len, h);
      I *= 0.5;
      distance3 += h * I;
      out.towards -= I * n;
    }
    a = b;
    ra = rb;
  }
  out.distance = orientation * distance3 / 3.0;
  out.towards *= orientation;
  return out;
}

}  // namespace hovcov
