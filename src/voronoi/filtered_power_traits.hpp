// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Internal: CGAL Epick with a faster power test for the double-precision regular triangulation.
// Epick's Power_side_of_oriented_power_circle_2 has no static filter: every call evaluates in
// interval arithmetic with rounding-mode switches. This one first evaluates the determinant in
// plain double with a forward error bound, and only when the sign is not certain by that bound
// asks Epick's filtered (and, behind it, exact) predicate. So its answers are Epick's, exactly;
// only their cost changes. A triangulation whose points are all known in advance can first
// use one error bound for every call (semi-static, `for_points`), which saves computing the
// per-call bound for nearly every test. The orientation test (of the bare points, in every
// flip and every step of point location) gets the same semi-static first step before Epick's.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace hovcov::detail {

// CGAL's power_side_of_oriented_power_circleC2(p, q, r, t) in plain double: the sign of
//   | dpx dpy dpz |
//   | dqx dqy dqz |,  d = point - t, dz = dx^2 + dy^2 - w + w_t,
//   | drx dry drz |
// with the differences kept for the callers' error bounds.
struct PowerDeterminant {
  double dpx, dpy, dqx, dqy, drx, dry, dpz, dqz, drz, det;
  template <class WP>
  PowerDeterminant(const WP& p, const WP& q, const WP& r, const WP& t) {
    const double tx = t.x(), ty = t.y(), tw = t.weight();
    dpx = p.x() - tx, dpy = p.y() - ty;
    dqx = q.x() - tx, dqy = q.y() - ty;
    drx = r.x() - tx, dry = r.y() - ty;
    dpz = dpx * dpx + dpy * dpy - p.weight() + tw;
    dqz = dqx * dqx + dqy * dqy - q.weight() + tw;
    drz = drx * drx + dry * dry - r.weight() + tw;
    det = dpx * (dqy * drz - dqz * dry) - dpy * (dqx * drz - dqz * drx) + dpz * (dqx * dry - dqy * drx);
  }
};

struct FilteredPowerTraits : CGAL::Epick {
  // Bound on |computed - exact| of the determinant below valid for every four of the points
  // (0: none known). P <= 6 X Y Z for differences |dx| <= X, |dy| <= Y, |dz| <= Z.
  double static_bound = 0.0;
  // Bound on |computed - exact| of the orientation determinant for any three of the points'
  // bare points (0: none known).
  double orientation_bound = 0.0;

  // Traits whose semi-static bounds hold for any four of `points` (a range of Weighted_point_2).
  template <class Range>
  static FilteredPowerTraits for_points(const Range& points) {
    FilteredPowerTraits traits;
    bool first = true;
    double x0 = 0, x1 = 0, y0 = 0, y1 = 0, w = 0;
    for (const auto& p : points) {
      const double x = p.x(), y = p.y();
      if (first) x0 = x1 = x, y0 = y1 = y, first = false;
      x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
      w = std::max(w, std::abs(p.weight()));
    }
    // Margins of 1e-6 relative cover the roundings of these very bounds.
    const double dx = (x1 - x0) * (1 + 1e-6), dy = (y1 - y0) * (1 + 1e-6);
    const double z = (dx * dx + dy * dy + 2 * w) * (1 + 1e-6);
    const double perm = 6 * dx * dy * z * (1 + 1e-6);
    constexpr double u = std::numeric_limits<double>::epsilon() / 2;
    if (perm > 1e-200 && perm < 1e300) traits.static_bound = 16 * u * perm;  // false for NaN too
    // (q - p) x (r - p) from exact differences |dx| <= dx, |dy| <= dy: each of its two products
    // and the subtraction pass through 4 roundings, |computed - exact| <= gamma_4 * 2 dx dy;
    // 10 u * dx dy bounds it, also for underflowed products when dx dy > 1e-200.
    const double area = dx * dy * (1 + 1e-6);
    if (area > 1e-200 && area < 1e300) traits.orientation_bound = 10 * u * area;
    return traits;
  }

  struct Orientation_2 {
    using result_type = CGAL::Orientation;
    using P = CGAL::Epick::Point_2;
    CGAL::Orientation operator()(const P& p, const P& q, const P& r) const {
      if (bound > 0) {
        const double det = (q.x() - p.x()) * (r.y() - p.y()) - (q.y() - p.y()) * (r.x() - p.x());
        if (det > bound) return CGAL::LEFT_TURN;
        if (det < -bound) return CGAL::RIGHT_TURN;
      }
      return CGAL::Epick::Orientation_2()(p, q, r);
    }
    double bound = 0.0;
  };
  Orientation_2 orientation_2_object() const {
    Orientation_2 orientation;
    orientation.bound = orientation_bound;
    return orientation;
  }

  struct Power_side_of_oriented_power_circle_2 {
    using Base = CGAL::Epick::Power_side_of_oriented_power_circle_2;
    using result_type = CGAL::Oriented_side;
    using WP = CGAL::Epick::Weighted_point_2;

    // The sign of PowerDeterminant. Error bound: with the differences d taken as the leaves,
    // every monomial passes through at most 13 roundings (products count both factors'), so
    // |computed - exact| <= gamma_13 * P, where P is the same expression on absolute values with
    // every subtraction made an addition; 16 u * P (computed) bounds it with room to spare. Tiny
    // or non-finite P (underflow, overflow) goes to the base predicate.
    CGAL::Oriented_side operator()(const WP& p, const WP& q, const WP& r, const WP& t) const {
      const PowerDeterminant d(p, q, r, t);
      const double det = d.det;
      if (static_bound > 0) {
        if (det > static_bound) return CGAL::ON_POSITIVE_SIDE;
        if (det < -static_bound) return CGAL::ON_NEGATIVE_SIDE;
      }
      const double atw = std::abs(t.weight());
      const double apx = std::abs(d.dpx), apy = std::abs(d.dpy), aqx = std::abs(d.dqx), aqy = std::abs(d.dqy);
      const double arx = std::abs(d.drx), ary = std::abs(d.dry);
      const double apz = d.dpx * d.dpx + d.dpy * d.dpy + std::abs(p.weight()) + atw;
      const double aqz = d.dqx * d.dqx + d.dqy * d.dqy + std::abs(q.weight()) + atw;
      const double arz = d.drx * d.drx + d.dry * d.dry + std::abs(r.weight()) + atw;
      const double perm = apx * (aqy * arz + aqz * ary) + apy * (aqx * arz + aqz * arx) + apz * (aqx * ary + aqy * arx);
      constexpr double u = std::numeric_limits<double>::epsilon() / 2;
      if (perm > 1e-200 && perm < 1e300) {  // false for NaN too
        const double bound = 16 * u * perm;
        if (det > bound) return CGAL::ON_POSITIVE_SIDE;
        if (det < -bound) return CGAL::ON_NEGATIVE_SIDE;
      }
      return Base()(p, q, r, t);
    }
    // The lower-dimensional tests (collinear and coincident points) are rare: Epick's.
    CGAL::Oriented_side operator()(const WP& p, const WP& q, const WP& t) const { return Base()(p, q, t); }
    CGAL::Oriented_side operator()(const WP& p, const WP& t) const { return Base()(p, t); }
    double static_bound = 0.0;
  };
  Power_side_of_oriented_power_circle_2 power_side_of_oriented_power_circle_2_object() const {
    Power_side_of_oriented_power_circle_2 side;
    side.static_bound = static_bound;
    return side;
  }
};

}  // namespace hovcov::detail
