// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// One segment's terms of the exact distance integrals (internal to src/quadrature): by the
// divergence and gradient theorems, integral over a polygon of |q - p| = 1/3 sum over its edges
// of h I and integral of (p - q)/|q - p| = -sum of I n, with n the edge's outward unit normal,
// h = (a - p).n and I = integral along the edge of |q - p| (distance_moments.hpp).
#include <cmath>

#include "hovcov/geometry/vec2.hpp"

namespace hovcov::detail {

// ln(t + rho), rho = sqrt(h^2 + t^2), without cancellation for t < 0 (h != 0 there).
inline double log_t_plus_rho(double t, double rho, double log_abs_h) {
  return t >= 0 ? std::log(t + rho) : 2.0 * log_abs_h - std::log(rho - t);
}

// ln((tb + rb) / (ta + ra)) on an edge a -> b of length len at distance |h| > 0 from p. With
// both ends on one side of the foot the ratio is near 1 for a short edge far from p: log1p of
// its excess, rb - ra = (b - a).(b + a) / (ra + rb) and tb - ta = len, so no cancellation.
inline double log_ratio(const Vec2& a, double ta, double ra, const Vec2& b, double tb, double rb,
                        double len, double h) {
  const double drho = (b - a).dot(b + a) / (ra + rb);
  if (ta >= 0 && tb >= 0) return std::log1p((len + drho) / (ta + ra));
  if (ta < 0 && tb < 0) return std::log1p((len - drho) / (rb - tb));  // (ra - ta)/(rb - tb)
  const double log_abs_h = std::log(std::abs(h));
  return log_t_plus_rho(tb, rb, log_abs_h) - log_t_plus_rho(ta, ra, log_abs_h);
}

// Adds w times the terms of the segment a -> b (both relative to p, ra = |a|, rb = |b|), its
// outward side on the right (a counter-clockwise outline): distance3 += w h I (3 x the distance
// integral), towards -= w I n.
inline void add_distance_edge_term(const Vec2& a, double ra, const Vec2& b, double rb, double w,
                                   double& distance3, Vec2& towards) {
  const Vec2 e = b - a;
  const double len = e.norm();
  if (!(len > 0)) return;
  const Vec2 u = e / len;
  const Vec2 n(u.y(), -u.x());
  const double h = a.dot(n), ta = a.dot(u), tb = b.dot(u);
  double I = tb * rb - ta * ra;
  if (h != 0 && ra > 0 && rb > 0) I += h * h * log_ratio(a, ta, ra, b, tb, rb, len, h);
  I *= 0.5 * w;
  distance3 += h * I;
  towards -= I * n;
}

}  // namespace hovcov::detail
