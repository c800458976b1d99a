#pragma once
// Internal: CGAL Epick with a faster power test for the double-precision regular triangulation.
// Epick's Power_side_of_oriented_power_circle_2 has no static filter: every call evaluates in
// interval arithmetic with rounding-mode switches. This one first evaluates the determinant in
// plain double with a forward error bound, and only when the sign is not certain by that bound
// asks Epick's filtered (and, behind it, exact) predicate. So its answers are Epick's, exactly;
// only their cost changes.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <cmath>
#include <limits>

namespace hovcov::detail {

struct FilteredPowerTraits : CGAL::Epick {
  struct Power_side_of_oriented_power_circle_2 {
    using Base = CGAL::Epick::Power_side_of_oriented_power_circle_2;
    using result_type = CGAL::Oriented_side;
    using WP = CGAL::Epick::Weighted_point_2;

    // CGAL's power_side_of_oriented_power_circleC2(p, q, r, t): the sign of
    //   | dpx dpy dpz |
    //   | dqx dqy dqz |,  d = point - t, dz = dx^2 + dy^2 - w + w_t.
    //   | drx dry drz |
    // Error bound: with the differences d taken as the leaves, every monomial passes through at
    // most 13 roundings (products count the roundings of both factors), so
    // |computed - exact| <= gamma_13 * P, where P is the same expression on absolute values with
    // every subtraction made an addition; 16 u * P (computed) bounds it with room to spare. Tiny
    // or non-finite P (underflow, overflow) goes to the base predicate.
    CGAL::Oriented_side operator()(const WP& p, const WP& q, const WP& r, const WP& t) const {
      const double tx = t.x(), ty = t.y(), tw = t.weight();
      const double dpx = p.x() - tx, dpy = p.y() - ty;
      const double dqx = q.x() - tx, dqy = q.y() - ty;
      const double drx = r.x() - tx, dry = r.y() - ty;
      const double dpz = dpx * dpx + dpy * dpy - p.weight() + tw;
      const double dqz = dqx * dqx + dqy * dqy - q.weight() + tw;
      const double drz = drx * drx + dry * dry - r.weight() + tw;
      const double det = dpx * (dqy * drz - dqz * dry) - dpy * (dqx * drz - dqz * drx) + dpz * (dqx * dry - dqy * drx);
      const double atw = std::abs(tw);
      const double apx = std::abs(dpx), apy = std::abs(dpy), aqx = std::abs(dqx), aqy = std::abs(dqy);
      const double arx = std::abs(drx), ary = std::abs(dry);
      const double apz = dpx * dpx + dpy * dpy + std::abs(p.weight()) + atw;
      const double aqz = dqx * dqx + dqy * dqy + std::abs(q.weight()) + atw;
      const double arz = drx * drx + dry * dry + std::abs(r.weight()) + atw;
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
  };
  Power_side_of_oriented_power_circle_2 power_side_of_oriented_power_circle_2_object() const { return {}; }
};

}  // namespace hovcov::detail
