// SPDX-License-Identifier: GPL-3.0-or-later
// sum_sq: dH/dp_i = M_W (p_i - C_W) (docs/mathematics.md, "Cost, gradient, centroids"), to 1e-12, on every path: the closed
// forms, the adaptive path forced for sum_sq, and a sum_sq written as a user AutoDiffCost (not
// flagged sum_sq, so its gradient is the quadrature of (df/dd_i)(p_i - q)/|p_i - q| phi).
#include <cstdio>

#include <gtest/gtest.h>

#include "coverage_test_helpers.hpp"
#include "hovcov/cost/autodiff_cost.hpp"
#include "hovcov/coverage/evaluate.hpp"

namespace hovcov::test {
namespace {

using coverage::evaluate;
using coverage::EvaluateOptions;

// max over agents of |g_i - M_W (p_i - C_W)| / max_i (|g_i| + M_W,i * diam Q)
double identity_residual(const coverage::Evaluation& ev, const Points& p) {
  double worst = 0, scale = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec2 expected = ev.mass_W[i] * (p[i] - ev.centroid_W[i]);
    worst = std::max(worst, (ev.gradient[i] - expected).cwiseAbs().maxCoeff());
    scale = std::max(scale, ev.gradient[i].cwiseAbs().maxCoeff() + ev.mass_W[i] * std::sqrt(2.0));
  }
  return worst / scale;
}

auto half_sum_sq = []<class S>(const Eigen::Matrix<S, Eigen::Dynamic, 1>& d) -> S {
  return S(0.5 * d.squaredNorm());
};

TEST(SumSqIdentity, GradientIsMassTimesOffsetToCentroid) {
  SumSqCost sum_sq;
  AutoDiffCost user_sum_sq("user_sum_sq", half_sum_sq);
  ASSERT_FALSE(user_sum_sq.is_sum_sq());
  for (DensityKind dk : all_density_kinds()) {
    const auto phi = make_density(dk);
    for (int k = 1; k <= 3; ++k)
      for (std::uint64_t seed : {21u, 22u, 23u}) {
        const Points p = random_agents(9, seed);
        const OrderKDiagram diagram(p, unit_square(), k);
        EvaluateOptions closed, forced;
        forced.closed_forms = false;
        forced.rel_tol = 1e-13;
        const double r_closed = identity_residual(evaluate(diagram, *phi, sum_sq, closed), p);
        const double r_forced = identity_residual(evaluate(diagram, *phi, sum_sq, forced), p);
        const double r_user = identity_residual(evaluate(diagram, *phi, user_sum_sq, forced), p);
        std::printf("[ sum_sq identity ] density=%-8s k=%d seed=%llu  closed-form %.2e  adaptive %.2e  "
                    "user cost %.2e\n",
                    to_string(dk).c_str(), k, static_cast<unsigned long long>(seed), r_closed, r_forced, r_user);
        EXPECT_LT(r_closed, 1e-12);
        EXPECT_LT(r_forced, 1e-12);
        EXPECT_LT(r_user, 1e-12);
      }
  }
}

// The closed forms (polygon moments, raster clipping) against the adaptive path.
TEST(SumSqIdentity, ClosedFormsAgreeWithAdaptiveQuadrature) {
  SumSqCost sum_sq;
  for (DensityKind dk : {DensityKind::uniform, DensityKind::raster}) {
    const auto phi = make_density(dk);
    for (int k = 1; k <= 3; ++k) {
      const Points p = random_agents(12, 31u + static_cast<unsigned>(k));
      const OrderKDiagram diagram(p, unit_square(), k);
      EvaluateOptions forced;
      forced.closed_forms = false;
      forced.rel_tol = 1e-13;
      const auto a = evaluate(diagram, *phi, sum_sq);
      const auto b = evaluate(diagram, *phi, sum_sq, forced);
      EXPECT_EQ(a.stats.method, dk == DensityKind::uniform ? coverage::Quadrature::polygon_moments
                                                           : coverage::Quadrature::raster_moments);
      EXPECT_EQ(b.stats.method, coverage::Quadrature::adaptive);
      EXPECT_NEAR(a.H, b.H, 1e-13 * a.H);
      EXPECT_LT(max_abs_diff(a.gradient, b.gradient), 1e-13 * max_abs(a.gradient));
      EXPECT_LT(max_abs_diff(a.centroid_W, b.centroid_W), 1e-13);
      for (std::size_t i = 0; i < p.size(); ++i) EXPECT_NEAR(a.mass_W[i], b.mass_W[i], 1e-13);
      EXPECT_EQ(a.error.H, 0.0);
    }
  }
}

}  // namespace
}  // namespace hovcov::test
