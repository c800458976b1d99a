// SPDX-License-Identifier: GPL-3.0-or-later
// The gradient against central finite differences of H, for every cost x density x k in {1,2,3}.
// Each case reports  rel_err = max_{i,coord} |dH/dp_i - FD| / max_{i,coord} |dH/dp_i|.
#include <cstdio>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include "coverage_test_helpers.hpp"
#include "hovcov/coverage/evaluate.hpp"

namespace hovcov::test {
namespace {

using coverage::evaluate;
using coverage::EvaluateOptions;

// Step: 1e-6 of the region's size; H is accurate to ~1e-13 relative, so the FD's own error is
// about 1e-13 |H| / h + h^2 |H'''| ~ 1e-8 of the gradient's scale.
constexpr double fd_step = 1e-6;
constexpr double fd_rel_tol = 1e-6;
constexpr int num_agents = 6;

using Case = std::tuple<CostKind, DensityKind, int>;

class GradientFd : public ::testing::TestWithParam<Case> {};

TEST_P(GradientFd, MatchesCentralDifferencesOfH) {
  const auto [cost_kind, density_kind, k] = GetParam();
  if (!cost_accepts(cost_kind, k)) GTEST_SKIP() << "cost needs another order";
  if (!runs_in_this_build(cost_kind, density_kind, k))
    GTEST_SKIP() << "sanitizer build: one order per cost x density (support/test_budget.hpp)";
  const auto density = make_density(density_kind);
  const auto cost = make_test_cost(cost_kind);
  EvaluateOptions o;
  o.rel_tol = 1e-13;
  // The radar's P_D (Boost's noncentral chi-square) costs ~1 us per point: fewer agents, one
  // seed and 1e-11 keep the case near ten seconds.
  const bool radar = cost_kind == CostKind::bistatic_radar;
  if (radar) o.rel_tol = 1e-11;
  const std::vector<std::uint64_t> seeds = radar ? std::vector<std::uint64_t>{11u}
                                                 : std::vector<std::uint64_t>{11u, 12u};
  for (std::uint64_t seed : seeds) {
    const Points p = random_agents(radar ? 5 : num_agents, seed);
    const auto ev = evaluate(OrderKDiagram(p, unit_square(), k), *density, *cost, o);
    ASSERT_TRUE(ev.stats.converged());
    Points fd(p.size(), Vec2::Zero());
    for (std::size_t i = 0; i < p.size(); ++i)
      for (int c = 0; c < 2; ++c) {
        Points plus = p, minus = p;
        plus[i][c] += fd_step;
        minus[i][c] -= fd_step;
        const double hp = evaluate(OrderKDiagram(plus, unit_square(), k), *density, *cost, o).H;
        const double hm = evaluate(OrderKDiagram(minus, unit_square(), k), *density, *cost, o).H;
        fd[i][c] = (hp - hm) / (plus[i][c] - minus[i][c]);
      }
    const double scale = max_abs(ev.gradient);
    const double rel = max_abs_diff(ev.gradient, fd) / scale;
    std::printf("[ FD ] cost=%-14s density=%-8s k=%d seed=%llu  |grad|=%.3e  rel_err=%.3e  "
                "(elements %ld)\n",
                to_string(cost_kind).c_str(), to_string(density_kind).c_str(), k,
                static_cast<unsigned long long>(seed), scale, rel, ev.stats.elements);
    EXPECT_GT(scale, 0.0);
    EXPECT_LT(rel, fd_rel_tol) << to_string(cost_kind) << " " << to_string(density_kind)
                               << " k=" << k << " seed=" << seed;
  }
}

INSTANTIATE_TEST_SUITE_P(
    AllCostsDensitiesOrders, GradientFd,
    ::testing::Combine(::testing::ValuesIn(all_cost_kinds()), ::testing::ValuesIn(all_density_kinds()),
                       ::testing::Values(1, 2, 3)),
    [](const ::testing::TestParamInfo<Case>& param_info) {
      return to_string(std::get<0>(param_info.param)) + "_" + to_string(std::get<1>(param_info.param)) + "_k" +
             std::to_string(std::get<2>(param_info.param));
    });

}  // namespace
}  // namespace hovcov::test
