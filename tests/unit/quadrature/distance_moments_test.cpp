// SPDX-License-Identifier: GPL-3.0-or-later
// distance_moments against a closed form (a square about its centre) and against the adaptive
// integration of |q - p| and (p - q)/|p - q| (a different method: collapsed Gauss rules on a
// fan, refined to 1e-12) on random convex polygons, with p inside, outside, on a vertex, on an
// edge, and far away.
#include "hovcov/quadrature/distance_moments.hpp"

#include <cmath>
#include <algorithm>
#include <random>
#include <string>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "hovcov/geometry/convex_polygon.hpp"
#include "hovcov/quadrature/adaptive_integration.hpp"
#include "random_convex.hpp"

namespace hovcov {
namespace {

using test::random_convex;

// The same integrals by adaptive quadrature, fanned from p when p is in the polygon.
DistanceMoments by_quadrature(const Points& poly, const Vec2& p) {
  AdaptiveOptions o;
  o.rel_tol = 1e-12;
  o.max_triangles = 200000;
  const auto r = integrate_convex_polygon(poly, p, [&](const Vec2& q) {
    Eigen::Vector3d v;
    const Vec2 d = p - q;
    const double n = d.norm();
    v << n, n > 0 ? d.x() / n : 0.0, n > 0 ? d.y() / n : 0.0;
    return v;
  }, o);
  EXPECT_TRUE(r.converged);
  return {r.value[0], Vec2(r.value[1], r.value[2])};
}

void expect_close(const DistanceMoments& a, const DistanceMoments& b, double area, double tol) {
  EXPECT_NEAR(a.distance, b.distance, tol * std::abs(b.distance));
  EXPECT_NEAR(a.towards.x(), b.towards.x(), tol * area);
  EXPECT_NEAR(a.towards.y(), b.towards.y(), tol * area);
}

TEST(DistanceMoments, SquareAboutItsCentre) {
  // integral over [-1/2, 1/2]^2 of |q| = (sqrt 2 + ln(1 + sqrt 2)) / 6; the unit vectors cancel.
  const Points sq{{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}};
  const double exact = (std::sqrt(2.0) + std::log(1 + std::sqrt(2.0))) / 6;
  for (const Points& poly : {sq, Points(sq.rbegin(), sq.rend())}) {
    const auto d = distance_moments(poly, Vec2(0, 0));
    EXPECT_NEAR(d.distance, exact, 1e-15);
    EXPECT_NEAR(d.towards.norm(), 0.0, 1e-15);
  }
  // Scaling by s: distance s^3, towards s^2.
  Points big(sq);
  for (auto& v : big) v *= 1e5;
  EXPECT_NEAR(distance_moments(big, Vec2(0, 0)).distance, exact * 1e15, 1e-14 * exact * 1e15);
}

TEST(DistanceMoments, AgainstAdaptiveQuadrature) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 40; ++trial) {
    const Points poly = random_convex(rng, 3 + trial % 6, Vec2(u(rng), u(rng)), 0.5 + 0.4 * u(rng));
    const AreaCentroid ac = polygon_area_centroid(poly);
    if (!(ac.area > 1e-6)) continue;  // angles too close together
    const double area = ac.area;
    const Vec2 c = ac.centroid;
    const Vec2 mid_edge = 0.5 * (poly[0] + poly[1]);
    const Points points{Vec2(c + 0.1 * Vec2(u(rng), u(rng))), Vec2(c + Vec2(3 * u(rng), 3)),
                        poly[1], mid_edge, Vec2(c + Vec2(40, -25))};
    for (std::size_t j = 0; j < points.size(); ++j) {
      const Vec2& p = points[j];
      SCOPED_TRACE("trial " + std::to_string(trial) + " point " + std::to_string(j));
      // The edge terms cancel by about R / diameter (see the header): the tolerance follows it.
      double nearest = 1e300, diameter = 0;
      for (const Vec2& v : poly) {
        nearest = std::min(nearest, (v - p).norm());
        for (const Vec2& w : poly) diameter = std::max(diameter, (v - w).norm());
      }
      expect_close(distance_moments(poly, p), by_quadrature(poly, p), area,
                   1e-11 * std::max(1.0, nearest / diameter));
    }
  }
}

TEST(DistanceMoments, FarAwayAndDegenerate) {
  // Far beyond config::distance_moments_far_ratio diameters: the centroid's values.
  const Points tiny{{0, 0}, {1e-9, 0}, {1e-9, 1e-9}, {0, 1e-9}};
  const Vec2 p(3, 4), r = p - Vec2(5e-10, 5e-10);  // from the centroid to p
  const auto d = distance_moments(tiny, p);
  EXPECT_NEAR(d.distance, 1e-18 * r.norm(), 1e-12 * 5e-18);
  EXPECT_NEAR(d.towards.x(), 1e-18 * r.x() / r.norm(), 1e-12 * 1e-18);
  EXPECT_NEAR(d.towards.y(), 1e-18 * r.y() / r.norm(), 1e-12 * 1e-18);
  // Fewer than 3 corners, or no area: zeros.
  EXPECT_EQ(distance_moments(Points{{0, 0}, {1, 0}}, Vec2(0, 0)).distance, 0.0);
  EXPECT_EQ(distance_moments(Points{{0, 0}, {1, 0}, {2, 0}}, Vec2(0, 1)).distance, 0.0);
}

}  // namespace
}  // namespace hovcov
