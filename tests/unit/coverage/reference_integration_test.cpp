// SPDX-License-Identifier: GPL-3.0-or-later
// H, M_W and the gradient against an independent integration (coverage_test_helpers.hpp,
// `reference_integration`): a dyadic quadtree of 4 x 4 Gauss-Legendre squares over Q where each
// node's k nearest agents are found directly. It shares nothing with OrderKDiagram or the
// production quadrature; its accuracy is limited by the squares a kink crosses, about
// (kink length) h_min^2 ~ 1e-8 relative at h_min = 2^-14, which is what the test asserts (with a
// margin) and reports.
#include <cstdio>
#include <tuple>

#include <gtest/gtest.h>

#include "coverage_test_helpers.hpp"
#include "evaluation_checks.hpp"
#include "hovcov/coverage/evaluate.hpp"

namespace hovcov::test {
namespace {

using Case = std::tuple<CostKind, DensityKind, int>;
class AgainstReference : public ::testing::TestWithParam<Case> {};

TEST_P(AgainstReference, HMassAndGradient) {
  const auto [cost_kind, density_kind, k] = GetParam();
  if (!cost_accepts(cost_kind, k)) GTEST_SKIP() << "cost needs another order";
  if (!runs_in_this_build(cost_kind, density_kind, k))
    GTEST_SKIP() << "sanitizer build: one order per cost x density (support/test_budget.hpp)";
  const auto phi = make_density(density_kind);
  const auto cost = make_test_cost(cost_kind);
  const Points p = random_agents(6, 41);
  const auto ev = coverage::evaluate(OrderKDiagram(p, unit_square(), k), *phi, *cost);
  const Reference ref = reference_integration(
      p, k, [&](const Vec2& q) { return phi->value(q); }, *cost);
  const ReferenceErrors rel = reference_errors(ev, ref);
  std::printf("[ reference ] cost=%-14s density=%-8s k=%d  H=%.12f  rel(H)=%.2e  rel(M_W)=%.2e  "
              "rel(grad)=%.2e  (reference squares %ld)\n",
              to_string(cost_kind).c_str(), to_string(density_kind).c_str(), k, ev.H, rel.H,
              rel.mass_W, rel.gradient, ref.leaves);
  EXPECT_LT(rel.H, 1e-7);
  EXPECT_LT(rel.mass_W, 1e-6);    // the indicator of W_i jumps at the cell edges
  EXPECT_LT(rel.gradient, 1e-5);  // and so does the gradient integrand
}

INSTANTIATE_TEST_SUITE_P(
    AllCostsDensitiesOrders, AgainstReference,
    ::testing::Combine(::testing::ValuesIn(all_cost_kinds()), ::testing::ValuesIn(all_density_kinds()),
                       ::testing::Values(1, 2, 3)),
    [](const ::testing::TestParamInfo<Case>& param_info) {
      return to_string(std::get<0>(param_info.param)) + "_" + to_string(std::get<1>(param_info.param)) +
             "_k" + std::to_string(std::get<2>(param_info.param));
    });

// Order 1, sum_sq, uniform, many agents: the energy per agent approaches the hexagon value
// 2 * 5/(36 sqrt 3) (|Q|/n)^2 from above after Lloyd iterations (docs/mathematics.md, "Useful checks").
TEST(AgainstReference, LloydEnergyApproachesHexagonValue) {
  const int n = 200;
  Points p = random_agents(n, 43);
  UniformDensity u;
  SumSqCost cost;
  double H = 0;
  for (int it = 0; it < 150; ++it) {
    const auto ev = coverage::evaluate(OrderKDiagram(p, unit_square(), 1), u, cost);
    H = ev.H;
    p = ev.centroid_W;
  }
  const double hexagon = 2 * 5 / (36 * std::sqrt(3.0)) * (1.0 / n) * (1.0 / n) * n / 2;  // H = 1/2 sum
  std::printf("[ Lloyd ] n=%d  H=%.6e  hexagon bound=%.6e  ratio=%.4f\n", n, H, hexagon, H / hexagon);
  EXPECT_GT(H / hexagon, 1.0);
  EXPECT_LT(H / hexagon, 1.06);
}

}  // namespace
}  // namespace hovcov::test
