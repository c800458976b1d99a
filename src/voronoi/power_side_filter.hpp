// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Internal: a semi-static filter for the certified level's power tests on exact weighted points.
// In: enclosures [inf, sup] of the exact weighted points (x, y, w) of a level's candidates, and
// their midpoints as the double weighted points the triangulation was built on (each midpoint
// inside its enclosure). Out: the sign of CGAL's power_side_of_oriented_power_circleC2(p, q, r, t)
// on the EXACT points, from one double evaluation on the midpoints, when that sign is certain by
// one error bound valid for any four of the candidates; 0 when not certain (then the caller
// evaluates in interval arithmetic). The bound covers both the rounding of the double evaluation
// and the distance of the midpoints from the exact values (the enclosures' widths).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Interval_nt.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "filtered_power_traits.hpp"

namespace hovcov::detail {

struct WeightedEnclosure {
  CGAL::Interval_nt<false> x, y, w;
};

class PowerSideFilter {
 public:
  using WP = CGAL::Epick::Weighted_point_2;

  // A bound for any four of `enclosures` (a range of WeightedEnclosure). `bound_scale` is for
  // tests only: a value < 1 makes the bound too small, which the tests must be able to see.
  template <class Range>
  static PowerSideFilter for_enclosures(const Range& enclosures, double bound_scale = 1.0) {
    PowerSideFilter f;
    bool first = true;
    double x0 = 0, x1 = 0, y0 = 0, y1 = 0, w = 0, ex = 0, ey = 0, ew = 0;
    for (const auto& e : enclosures) {
      if (first) x0 = e.x.inf(), x1 = e.x.sup(), y0 = e.y.inf(), y1 = e.y.sup(), first = false;
      x0 = std::min(x0, e.x.inf()), x1 = std::max(x1, e.x.sup());
      y0 = std::min(y0, e.y.inf()), y1 = std::max(y1, e.y.sup());
      w = std::max({w, std::abs(e.w.inf()), std::abs(e.w.sup())});
      ex = std::max(ex, e.x.sup() - e.x.inf());
      ey = std::max(ey, e.y.sup() - e.y.inf());
      ew = std::max(ew, e.w.sup() - e.w.inf());
    }
    // Every bound below is a sum and product of non-negative doubles, each rounded to nearest
    // (relative error <= u per operation); the margins of 1e-6 relative cover those roundings.
    constexpr double m = 1 + 1e-6;
    // |differences| of x, y (exact or midpoint) <= X, Y; of the lifted coordinate <= Z.
    const double X = (x1 - x0) * m, Y = (y1 - y0) * m;
    const double Z = (X * X + Y * Y + 2 * w) * m;
    // A midpoint is within the enclosure's width of the exact value, so a difference of two is
    // within twice it: dx, dy by ax, ay; dz = dx^2 + dy^2 - w_p + w_t by az.
    const double ax = 2 * ex * m, ay = 2 * ey * m;
    const double az = (2 * X * ax + ax * ax + 2 * Y * ay + ay * ay + 2 * ew) * m;
    // The determinant is a sum of 6 products a b c (one x, one y, one lifted difference):
    // |abc - a'b'c'| <= |a - a'| B C + A |b - b'| C + A B |c - c'|.
    const double moved = 6 * (ax * Y * Z + X * ay * Z + X * Y * az) * m;
    // Rounding of the double evaluation (as FilteredPowerTraits): 16 u * 6 X Y Z.
    constexpr double u = std::numeric_limits<double>::epsilon() / 2;
    const double rounded = 16 * u * 6 * X * Y * Z * m;
    const double bound = (moved + rounded) * m * bound_scale;
    // Tiny or non-finite (false for NaN too): no filter, every test goes to the intervals.
    if (bound > 1e-280 && bound < 1e300) f.bound_ = bound;
    return f;
  }

  // +1 / -1: the certain sign on the exact points whose midpoints are p, q, r, t; 0: unknown.
  int sign(const WP& p, const WP& q, const WP& r, const WP& t) const {
    if (bound_ == 0) return 0;
    const double det = PowerDeterminant(p, q, r, t).det;
    if (det > bound_) return 1;
    if (det < -bound_) return -1;
    return 0;
  }

  double bound() const { return bound_; }

 private:
  double bound_ = 0.0;  // 0: none
};

}  // namespace hovcov::detail
