// SPDX-License-Identifier: GPL-3.0-or-later
#include "hovcov/density/gaussian_mixture.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "hovcov/density/function_density.hpp"
#include "hovcov/density/uniform_density.hpp"
#include "hovcov/error.hpp"
#include "hovcov/quadrature/adaptive_integration.hpp"

namespace hovcov {
namespace {

GaussianComponent component(double w, Vec2 m, double sxx, double sxy, double syy) {
  GaussianComponent c;
  c.weight = w;
  c.mean = m;
  c.cov << sxx, sxy, sxy, syy;
  return c;
}

TEST(GaussianMixture, ValueMatchesHandFormula) {
  // Diagonal covariance: N = exp(-(dx^2/sx^2 + dy^2/sy^2)/2) / (2 pi sx sy).
  const GaussianMixture g({component(0.7, {0.3, 0.6}, 0.04, 0.0, 0.09)});
  const Vec2 q(0.5, 0.4);
  const double dx = 0.2, dy = -0.2;
  const double expected = 0.7 * std::exp(-0.5 * (dx * dx / 0.04 + dy * dy / 0.09)) /
                          (2 * std::numbers::pi * 0.2 * 0.3);
  EXPECT_NEAR(g.value(q), expected, 1e-14);
  // Correlated: at the mean, 1/(2 pi sqrt(det)); det = 0.05*0.08 - 0.01^2 = 0.0039.
  const GaussianMixture h({component(1.0, {0.3, 0.6}, 0.05, 0.01, 0.08)});
  EXPECT_NEAR(h.value({0.3, 0.6}), 1 / (2 * std::numbers::pi * std::sqrt(0.0039)), 1e-12);
  // Along the first axis only: exponent -x^2 Syy / (2 det) with Syy = 0.08.
  EXPECT_NEAR(h.value({0.5, 0.6}),
              std::exp(-0.04 * 0.08 / (2 * 0.0039)) / (2 * std::numbers::pi * std::sqrt(0.0039)), 1e-12);
}

TEST(GaussianMixture, IntegratesToTotalWeightOverALargeSquare) {
  const GaussianMixture g({component(0.6, {0.3, -0.2}, 0.5, 0.2, 0.3),
                           component(0.4, {-1.0, 1.0}, 0.1, -0.05, 0.2),
                           component(0.0, {2.0, 2.0}, 1.0, 0.0, 1.0)});
  EXPECT_DOUBLE_EQ(g.total_weight(), 1.0);
  const Points square{{-10, -10}, {10, -10}, {10, 10}, {-10, 10}};
  AdaptiveOptions o;
  o.rel_tol = 1e-11;
  const auto r = integrate_convex_polygon(square, Vec2(0, 0), [&](const Vec2& q) { return g.value(q); }, o);
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.value, 1.0, 1e-10);  // tails beyond 10 are below 1e-40
}

TEST(GaussianMixture, BadComponentsNameTheComponent) {
  auto expect_error = [](std::vector<GaussianComponent> cs, const std::string& needle) {
    try {
      GaussianMixture g(std::move(cs));
      ADD_FAILURE() << "no exception for " << needle;
    } catch (const InvalidInput& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  const auto ok = component(1.0, {0, 0}, 1, 0, 1);
  expect_error({ok, component(-0.1, {0, 0}, 1, 0, 1)}, "component 1: weight");
  expect_error({ok, component(1.0, {0, 0}, 1, 0, 1), component(1, {0, 0}, 1, 2, 1)},
               "component 2: covariance");  // det < 0
  expect_error({component(1, {0, 0}, -1, 0, -1)}, "not positive definite");
  expect_error({component(1, {0, 0}, 1, 1, 1)}, "not positive definite");  // singular
  GaussianComponent asym = ok;
  asym.cov(0, 1) = 0.3;
  asym.cov(1, 0) = 0.2;
  expect_error({asym}, "component 0: covariance");
  expect_error({asym}, "not symmetric");
  expect_error({component(1, {std::nan(""), 0}, 1, 0, 1)}, "component 0: mean");
  expect_error({component(std::nan(""), {0, 0}, 1, 0, 1)}, "component 0: weight");
  expect_error({component(1, {0, 0}, std::nan(""), 0, 1)}, "component 0: covariance");
  expect_error({}, "at least one component");
  expect_error({component(0, {0, 0}, 1, 0, 1)}, "all weights are zero");
}

TEST(Density, UniformAndFunction) {
  const UniformDensity u;
  EXPECT_EQ(u.value({3, -7}), 1.0);
  EXPECT_TRUE(u.is_uniform());
  EXPECT_EQ(u.raster_grid(), nullptr);
  const auto f = make_function_density([](const Vec2& q) { return q.x() * q.x() + 1.0; });
  const Density& d = f;
  EXPECT_EQ(d.value({2, 5}), 5.0);
  EXPECT_EQ(d({0, 5}), 1.0);
  EXPECT_FALSE(d.is_uniform());
  static_assert(PointFunction<decltype([](const Vec2&) { return 1.0f; })>);
  static_assert(!PointFunction<decltype([](double) { return 1.0; })>);
}

}  // namespace
}  // namespace hovcov
