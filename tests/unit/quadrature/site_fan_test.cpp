// SPDX-License-Identifier: GPL-3.0-or-later
// site_fan: the signed triangles of a convex polygon about an apex anywhere add up to the
// polygon. Checked against exact polygon moments (area, first and second moments, by a rule
// exact for them) and, for the cone |q - p| and the unit vector (p - q)/|p - q| singular at the
// apex, against the exact distance integrals (distance_moments: divergence theorem, no
// quadrature), with the apex inside, on an edge, at a vertex, just outside and far away, for
// both orientations.
#include "hovcov/quadrature/site_fan.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "hovcov/quadrature/adaptive_integration.hpp"
#include "hovcov/quadrature/distance_moments.hpp"
#include "hovcov/quadrature/polygon_moments.hpp"
#include "hovcov/quadrature/triangle_rule.hpp"
#include "random_convex.hpp"
#include "support/test_budget.hpp"

namespace hovcov {
namespace {

using test::random_convex;

// Apexes of every kind for `poly` (counter-clockwise).
std::vector<std::pair<std::string, Vec2>> apexes(const Points& poly) {
  Vec2 c = Vec2::Zero();
  for (const Vec2& v : poly) c += v;
  c /= static_cast<double>(poly.size());
  const Vec2 mid = 0.5 * (poly[0] + poly[1]);
  return {{"inside", c},
          {"edge", mid},
          {"vertex", poly[2]},
          {"just outside", mid + 1e-3 * (mid - c)},
          {"outside", c + 3.0 * (poly[1] - c)},
          {"far", c + Vec2(40.0, -25.0)}};
}

// Sum over the signed fan of sign * (integral over the triangle).
template <class G>
auto signed_sum(const std::vector<SignedTriangle>& fan, G&& per_triangle) {
  decltype(per_triangle(fan[0].t)) sum = per_triangle(fan[0].t) * (fan[0].signed_area < 0 ? -1.0 : 1.0);
  for (std::size_t i = 1; i < fan.size(); ++i)
    sum += per_triangle(fan[i].t) * (fan[i].signed_area < 0 ? -1.0 : 1.0);
  return sum;
}

TEST(SiteFan, SignedTrianglesAddUpToThePolygonsMoments) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    Points poly = random_convex(rng, 3 + trial % 6, Vec2(0.3, -0.2), 0.7);
    const PolygonMoments exact = polygon_moments(poly);
    for (bool reversed : {false, true}) {
      if (reversed) std::reverse(poly.begin(), poly.end());
      for (const auto& [kind, p] : apexes(poly)) {
        SCOPED_TRACE(kind + (reversed ? " (clockwise)" : ""));
        const auto fan = site_fan(poly, p);
        ASSERT_FALSE(fan.empty());
        double area = 0;
        for (const SignedTriangle& st : fan) {
          EXPECT_EQ(st.t[0], p);  // apex first: the collapsed vertex
          area += st.signed_area;
        }
        EXPECT_NEAR(area, exact.area, 1e-13 * (1 + (p - poly[0]).squaredNorm()));
        // Degree-2 moments by a rule exact for them (degree 3).
        const Eigen::Vector4d m = signed_sum(fan, [&](const Triangle& t) {
          return integrate_triangle(triangle_rule(3), t[0], t[1], t[2], [](const Vec2& q) {
            return Eigen::Vector4d(1.0, q.x(), q.x() * q.y(), q.y() * q.y());
          });
        });
        const double tol = 1e-12 * (1 + std::pow((p - poly[0]).norm(), 4));
        EXPECT_NEAR(m[0], exact.area, tol);
        EXPECT_NEAR(m[1], exact.first.x(), tol);
        EXPECT_NEAR(m[2], exact.xy, tol);
        EXPECT_NEAR(m[3], exact.yy, tol);
      }
    }
  }
}

TEST(SiteFan, ConeAndUnitVectorAtTheApexMatchExactDistanceIntegrals) {
  std::mt19937 rng(11);
  AdaptiveOptions o;
  o.rel_tol = 0;  // an absolute target from the polygon's own integrals (below): the thin
                  // triangles of an apex just outside hold almost nothing
  o.max_triangles = 20000;
  // Sanitizer builds (support/test_budget.hpp): 3 polygons.
  for (int trial = 0; trial < test::full_or_sanitized(8, 3); ++trial) {
    const Points poly = random_convex(rng, 3 + trial % 5, Vec2(-0.1, 0.4), 0.5);
    for (const auto& [kind, apex] : apexes(poly)) {
      if (kind == "far") continue;  // smooth there; cancellation of long triangles only
      const Vec2 p = apex;  // a variable the lambdas can capture (clang 14: not a binding)
      SCOPED_TRACE(kind + " trial " + std::to_string(trial));
      const DistanceMoments exact = distance_moments(poly, p);
      const double scale = std::abs(exact.distance) + exact.towards.norm();
      o.abs_tol = 1e-12 * scale;
      const Eigen::Vector3d v = signed_sum(site_fan(poly, p), [&](const Triangle& t) {
        const auto r = integrate_triangles_adaptive({t}, [&](const Vec2& q) {
          const Vec2 d = p - q;
          const double n = d.norm();
          return Eigen::Vector3d(n, n > 0 ? d.x() / n : 0.0, n > 0 ? d.y() / n : 0.0);
        }, o);
        return Eigen::Vector3d(r.value);  // converged or at the cap: the values are checked
      });
      EXPECT_NEAR(v[0], exact.distance, 1e-9 * scale);
      EXPECT_NEAR(v[1], exact.towards.x(), 1e-9 * scale);
      EXPECT_NEAR(v[2], exact.towards.y(), 1e-9 * scale);
    }
  }
}

TEST(SiteFan, DegenerateInputGivesNoTriangles) {
  EXPECT_TRUE(site_fan({{0, 0}, {1, 0}}, Vec2(0.5, 0.5)).empty());
  EXPECT_TRUE(site_fan({{0, 0}, {1, 0}, {2, 0}}, Vec2(0.5, 0.5)).empty());
}

}  // namespace
}  // namespace hovcov
