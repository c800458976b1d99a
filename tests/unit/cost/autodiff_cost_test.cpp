// SPDX-License-Identifier: GPL-3.0-or-later
#include "hovcov/cost/autodiff_cost.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "hovcov/cost/pnorm.hpp"

namespace hovcov {
namespace {

// An `auto`-returning callable would return a dangling AutoDiff expression: the concept refuses it.
constexpr auto dangling = [](const auto& d) { return 0.5 * d.squaredNorm(); };
static_assert(!ScalarGenericCost<decltype(dangling)>);
constexpr auto good = []<class S>(const Eigen::Matrix<S, Eigen::Dynamic, 1>& d) -> S { return d.sum(); };
static_assert(ScalarGenericCost<decltype(good)>);

TEST(AutoDiffCost, SumSqEqualsHandDerivative) {
  AutoDiffCost f("half_sq", []<class S>(const Eigen::Matrix<S, Eigen::Dynamic, 1>& d) -> S { return 0.5 * d.squaredNorm(); });
  std::vector<double> d{0.3, 1.7, 2.2}, g(3);
  EXPECT_DOUBLE_EQ(f.value_and_gradient(d, g), 0.5 * (0.09 + 2.89 + 4.84));
  for (int t = 0; t < 3; ++t) EXPECT_DOUBLE_EQ(g[t], d[t]);
  EXPECT_EQ(f.name(), "half_sq");
}

TEST(AutoDiffCost, NonlinearCostEqualsHandDerivative) {
  // f = log(1 + sum d_t^3) + sqrt(d_0 d_1): df/dd_0 = 3 d_0^2 / (1 + S) + d_1 / (2 sqrt(d_0 d_1)).
  AutoDiffCost f("custom", []<class S>(const Eigen::Matrix<S, Eigen::Dynamic, 1>& d) -> S {
    using std::log;
    using std::sqrt;
    return log(1.0 + d.array().cube().sum()) + sqrt(d[0] * d[1]);
  }, 2);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(0.05, 2.0);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<double> d{U(rng), U(rng)}, g(2);
    const double S = 1 + d[0] * d[0] * d[0] + d[1] * d[1] * d[1];
    const double v = f.value_and_gradient(d, g);
    EXPECT_NEAR(v, std::log(S) + std::sqrt(d[0] * d[1]), 1e-14);
    EXPECT_NEAR(v, f.value(d), 1e-15);
    EXPECT_NEAR(g[0], 3 * d[0] * d[0] / S + d[1] / (2 * std::sqrt(d[0] * d[1])), 1e-13);
    EXPECT_NEAR(g[1], 3 * d[1] * d[1] / S + d[0] / (2 * std::sqrt(d[0] * d[1])), 1e-13);
  }
  EXPECT_THROW(f.check_order(3), InvalidInput);
  EXPECT_NO_THROW(f.check_order(2));
}

TEST(AutoDiffCost, MatchesBuiltInPNorm) {
  AutoDiffCost f("cube_norm", []<class S>(const Eigen::Matrix<S, Eigen::Dynamic, 1>& d) -> S {
    using std::pow;
    return pow(d.array().cube().sum(), 1.0 / 3.0);
  });
  const PNormCost p3(3.0);
  std::vector<double> d{0.4, 1.1, 0.8, 2.0}, ga(4), gp(4);
  EXPECT_NEAR(f.value_and_gradient(d, ga), p3.value_and_gradient(d, gp), 1e-14);
  for (int t = 0; t < 4; ++t) EXPECT_NEAR(ga[t], gp[t], 1e-14);
}

TEST(AutoDiffCost, ConstantCostHasZeroPartials) {
  AutoDiffCost f("constant", []<class S>(const Eigen::Matrix<S, Eigen::Dynamic, 1>& d) -> S {
    (void)d;
    return S(2.0);
  });
  std::vector<double> d{0.4, 1.1}, g{9, 9};
  EXPECT_EQ(f.value_and_gradient(d, g), 2.0);
  EXPECT_EQ(g[0], 0.0);
  EXPECT_EQ(g[1], 0.0);
}

}  // namespace
}  // namespace hovcov
