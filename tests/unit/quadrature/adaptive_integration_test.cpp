// SPDX-License-Identifier: GPL-3.0-or-later
// Adaptive fan integration against closed forms: smooth, peaked and cone-singular integrands.
#include "hovcov/quadrature/adaptive_integration.hpp"

#include <cmath>
#include <numbers>
#include <tuple>

#include <gtest/gtest.h>

#include "hovcov/error.hpp"
#include "hovcov/quadrature/polygon_moments.hpp"

namespace hovcov {
namespace {

const Points unit_square{{0, 0}, {1, 0}, {1, 1}, {0, 1}};

// integral over [0,a] x [0,b] of sqrt(x^2 + y^2) (corner at the origin):
//   (2ab r + a^3 ln((b + r)/a) + b^3 ln((a + r)/b)) / 6, r = sqrt(a^2 + b^2).
double corner_rect_distance(double a, double b) {
  const double r = std::hypot(a, b);
  return (2 * a * b * r + a * a * a * std::log((b + r) / a) + b * b * b * std::log((a + r) / b)) / 6;
}

// integral of |q - p| over the triangle (p, u, v): polar coordinates about p with h the distance
// of p to the line uv and angles measured from the foot of the perpendicular:
//   h^3/6 [sec t tan t + ln(sec t + tan t)] from t_u to t_v.
double apex_triangle_distance(const Vec2& p, const Vec2& u, const Vec2& v) {
  const Vec2 e = (v - u).normalized();
  const Vec2 foot = u + (p - u).dot(e) * e;
  const double h = (p - foot).norm();
  auto F = [&](double t) {
    const double sec = 1 / std::cos(t), tan = std::tan(t);
    return sec * tan + std::log(sec + tan);
  };
  const double tu = std::atan2((u - foot).dot(e), h), tv = std::atan2((v - foot).dot(e), h);
  return h * h * h / 6 * (F(tv) - F(tu));
}

TEST(AdaptiveIntegration, SmoothExponentialToRequestedAccuracy) {
  const double exact = (std::numbers::e - 1) * (std::numbers::e - 1);
  // Default rules (7/11) down to 1e-13, and a low pair (3/5), which must refine a lot.
  for (auto [tol, low, high] : {std::tuple{1e-6, 7, 11}, std::tuple{1e-9, 7, 11}, std::tuple{1e-13, 7, 11},
                                std::tuple{1e-6, 3, 5}, std::tuple{1e-9, 3, 5}}) {
    AdaptiveOptions o;
    o.rel_tol = tol;
    o.low_degree = low;
    o.high_degree = high;
    const auto r = integrate_convex_polygon(unit_square, Vec2(0.5, 0.5),
                                            [](const Vec2& q) { return std::exp(q.x() + q.y()); }, o);
    EXPECT_TRUE(r.converged);
    EXPECT_LE(std::abs(r.value - exact), tol * exact) << "tol " << tol;
    EXPECT_LE(r.error, tol * std::abs(r.value) * (1 + 1e-12));
  }
}

TEST(AdaptiveIntegration, PeakedGaussianOnRectangle) {
  // integral over [0,1]^2 of exp(-|q - m|^2 / (2 s^2)) = 2 pi s^2 P_x P_y with
  // P = (erf((1 - m)/(s sqrt2)) + erf(m/(s sqrt2))) / 2.
  const double s = 0.03;
  const Vec2 m(0.31, 0.62);
  auto P = [&](double c) { return 0.5 * (std::erf((1 - c) / (s * std::sqrt(2.0))) + std::erf(c / (s * std::sqrt(2.0)))); };
  const double exact = 2 * std::numbers::pi * s * s * P(m.x()) * P(m.y());
  AdaptiveOptions o;
  o.rel_tol = 1e-10;
  const auto r = integrate_convex_polygon(unit_square, Vec2(0.9, 0.1), [&](const Vec2& q) {
    return std::exp(-(q - m).squaredNorm() / (2 * s * s));
  }, o);
  EXPECT_TRUE(r.converged);
  EXPECT_LE(std::abs(r.value - exact), 1e-10 * exact);
}

TEST(AdaptiveIntegration, ConeSingularityAtFanVertex) {
  const double exact = corner_rect_distance(1, 1);  // (sqrt2 + asinh 1)/3
  EXPECT_NEAR(exact, (std::sqrt(2.0) + std::asinh(1.0)) / 3, 1e-15);
  const Vec2 p(0, 0);
  auto g = [&](const Vec2& q) { return (q - p).norm(); };
  AdaptiveOptions o;
  o.rel_tol = 1e-12;
  const auto at_site = integrate_convex_polygon(unit_square, p, g, o);
  const auto at_centre = integrate_convex_polygon(unit_square, Vec2(0.5, 0.5), g, o);
  EXPECT_TRUE(at_site.converged);
  EXPECT_TRUE(at_centre.converged);
  EXPECT_LE(std::abs(at_site.value - exact), 1e-12 * exact);
  EXPECT_LE(std::abs(at_centre.value - exact), 1e-12 * exact);
  // Fanning from the singular point makes the integrand smooth for the collapsed rule.
  EXPECT_LT(at_site.evaluations, at_centre.evaluations);
}

TEST(AdaptiveIntegration, ConeSingularityInsideAPolygon) {
  // A hexagon with the site inside: |q - p| and a derived cost-like integrand.
  Points hex;
  for (int i = 0; i < 6; ++i) {
    const double t = i * std::numbers::pi / 3 + 0.2;
    hex.emplace_back(1.3 * std::cos(t) + 0.1, std::sin(t) - 0.2);
  }
  const Vec2 p(0.35, -0.05);
  double exact = 0;
  for (int i = 0; i < 6; ++i) exact += apex_triangle_distance(p, hex[i], hex[(i + 1) % 6]);
  for (double tol : {1e-8, 1e-12}) {
    AdaptiveOptions o;
    o.rel_tol = tol;
    for (const Vec2& fan : {p, Vec2(0.1, -0.2)}) {
      const auto r = integrate_convex_polygon(hex, fan, [&](const Vec2& q) { return (q - p).norm(); }, o);
      EXPECT_TRUE(r.converged);
      EXPECT_LE(std::abs(r.value - exact), tol * exact) << "tol " << tol << " fan " << fan.transpose();
    }
  }
  // Rectangle split at an interior point into four corner rectangles.
  const Points rect{{-1, -0.5}, {2, -0.5}, {2, 1.5}, {-1, 1.5}};
  const Vec2 c(0.3, 0.2);
  const double exact_rect = corner_rect_distance(1.3, 0.7) + corner_rect_distance(1.7, 0.7) +
                            corner_rect_distance(1.3, 1.3) + corner_rect_distance(1.7, 1.3);
  AdaptiveOptions o;
  o.rel_tol = 1e-11;
  const auto r = integrate_convex_polygon(rect, c, [&](const Vec2& q) { return (q - c).norm(); }, o);
  EXPECT_LE(std::abs(r.value - exact_rect), 1e-11 * exact_rect);
}

TEST(AdaptiveIntegration, VectorIntegrandMatchesMoments) {
  const Points poly{{0.2, 0.1}, {1.4, -0.3}, {2.0, 0.9}, {1.1, 1.8}, {0.1, 1.0}};
  const auto mo = polygon_moments(poly);
  const auto r = integrate_convex_polygon(poly, Vec2(1, 0.8), [](const Vec2& q) {
    Eigen::Matrix<double, 6, 1> v;
    v << 1, q.x(), q.y(), q.x() * q.x(), q.x() * q.y(), q.y() * q.y();
    return v;
  });
  EXPECT_EQ(r.triangles, 5);  // polynomial: no refinement needed
  Eigen::Matrix<double, 6, 1> expected;
  expected << mo.area, mo.first.x(), mo.first.y(), mo.xx, mo.xy, mo.yy;
  EXPECT_LE((r.value - expected).cwiseAbs().maxCoeff(), 1e-14);
  // Dynamic-size vectors work too.
  const auto rd = integrate_convex_polygon(poly, Vec2(1, 0.8), [](const Vec2& q) {
    Eigen::VectorXd v(2);
    v << 1, q.y();
    return v;
  });
  EXPECT_NEAR(rd.value[0], mo.area, 1e-14);
  EXPECT_NEAR(rd.value[1], mo.first.y(), 1e-14);
}

TEST(AdaptiveIntegration, FanPointOutsideFallsBackAndOnEdgeWorks) {
  const auto mo = polygon_moments(unit_square);
  for (const Vec2& fan : {Vec2(5, 5), Vec2(0.5, 0.0), Vec2(1, 1)}) {
    const auto r = integrate_convex_polygon(unit_square, fan, [](const Vec2& q) { return q.x() * q.y(); });
    EXPECT_NEAR(r.value, mo.xy, 1e-15) << fan.transpose();
  }
  EXPECT_EQ(fan_triangulation(unit_square, Vec2(0.5, 0.0)).size(), 3u);
  EXPECT_EQ(fan_triangulation(unit_square, Vec2(1, 1)).size(), 2u);
}

TEST(AdaptiveIntegration, BudgetExhaustedReportsNotConverged) {
  AdaptiveOptions o;
  o.rel_tol = 1e-14;
  o.max_triangles = 40;
  // A jump across a diagonal-free curve cannot be resolved in 40 triangles.
  const auto r = integrate_convex_polygon(unit_square, Vec2(0.5, 0.5), [](const Vec2& q) {
    return q.squaredNorm() < 0.5 ? 1.0 : 0.0;
  }, o);
  EXPECT_FALSE(r.converged);
  EXPECT_LE(r.triangles, 40);
  EXPECT_NEAR(r.value, std::numbers::pi / 8, 1e-2);  // quarter disc of radius sqrt(0.5)
}

TEST(AdaptiveIntegration, BadOptionsThrow) {
  AdaptiveOptions o;
  o.low_degree = 9;
  o.high_degree = 9;
  EXPECT_THROW(integrate_convex_polygon(unit_square, Vec2(0.5, 0.5), [](const Vec2&) { return 1.0; }, o),
               InvalidInput);
  o = {};
  o.rel_tol = -1;
  EXPECT_THROW(integrate_convex_polygon(unit_square, Vec2(0.5, 0.5), [](const Vec2&) { return 1.0; }, o),
               InvalidInput);
}

}  // namespace
}  // namespace hovcov
