// SPDX-License-Identifier: GPL-3.0-or-later
// Coverage in a region with holes: H, M_W and C_W against an independent integration that knows
// nothing of the diagram (the quadtree reference with phi masked to zero inside the holes, whose
// edges lie on its dyadic grid), and the gradient against central finite differences of H for
// every cost and density with agents close to the obstacles. With the Euclidean distance only
// the cell edges inside Q move, so the paper's formula (no boundary terms) still holds.
#include <cstdio>
#include <tuple>

#include <gtest/gtest.h>

#include "coverage_test_helpers.hpp"
#include "support/test_budget.hpp"
#include "hovcov/coverage/evaluate.hpp"
#include "hovcov/geometry/region.hpp"

namespace hovcov::test {
namespace {

using coverage::evaluate;
using coverage::EvaluateOptions;

Points rect(double x0, double y0, double x1, double y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }

// Two obstacles with dyadic edges (the reference's leaves never straddle them).
struct Box {
  double x0, y0, x1, y1;
};
constexpr Box obstacles[] = {{0.25, 0.5, 0.375, 0.875}, {0.5, 0.125, 0.875, 0.25}};
const Region& holed_square() {
  static const Region q(unit_square_outline(), {rect(obstacles[0].x0, obstacles[0].y0, obstacles[0].x1, obstacles[0].y1),
                                                rect(obstacles[1].x0, obstacles[1].y0, obstacles[1].x1, obstacles[1].y1)});
  return q;
}

// Agents close to the obstacles (within 0.01 to 0.05 of an edge or corner), one inside none.
Points agents_near_obstacles(int n) {
  const Points all = {{0.24, 0.6}, {0.39, 0.52}, {0.6, 0.27}, {0.9, 0.2}, {0.7, 0.6}, {0.2, 0.2}};
  return Points(all.begin(), all.begin() + n);
}

// phi masked to 0 inside the obstacles, by coordinate comparisons rather than Region::contains:
// independent of the region code, and cheap enough for the sanitizer builds. The reference's
// nodes never lie on an obstacle's (dyadic) edge.
std::function<double(const Vec2&)> masked(const Density& phi) {
  return [&phi](const Vec2& x) {
    for (const Box& b : obstacles)
      if (x.x() > b.x0 && x.x() < b.x1 && x.y() > b.y0 && x.y() < b.y1) return 0.0;
    return phi.value(x);
  };
}

using Case = std::tuple<CostKind, DensityKind, int>;
class HolesCoverage : public ::testing::TestWithParam<Case> {};

TEST_P(HolesCoverage, MatchesIndependentIntegrationAndFiniteDifferences) {
  const auto [cost_kind, density_kind, k] = GetParam();
  if (!cost_accepts(cost_kind, k)) GTEST_SKIP() << "cost needs another order";
  const auto density = make_density(density_kind);
  const auto cost = make_test_cost(cost_kind);
  const bool radar = cost_kind == CostKind::bistatic_radar;
  EvaluateOptions o;
  o.rel_tol = radar ? 1e-11 : 1e-13;
  const Points p = agents_near_obstacles(radar ? 4 : 5);
  const Region& q = holed_square();
  const auto ev = evaluate(OrderKDiagram(p, q, k), *density, *cost, o);
  ASSERT_TRUE(ev.stats.converged());

  // H and M_W against the masked reference (independent of the diagram).
  const Reference ref = reference_integration(p, k, masked(*density), *cost);
  EXPECT_NEAR(ev.H, ref.H, 1e-6 * std::abs(ref.H));
  for (std::size_t i = 0; i < p.size(); ++i) EXPECT_NEAR(ev.mass_W[i], ref.mass_W[i], 1e-6) << "agent " << i;

  // Gradient against central differences of H (the sanitizer builds difference two agents: the
  // same code paths at a fraction of the evaluations).
  constexpr double h = 1e-6;
  const std::size_t checked = full_or_sanitized<std::size_t>(p.size(), 2);
  Points fd(checked, Vec2::Zero());
  for (std::size_t i = 0; i < checked; ++i)
    for (int c = 0; c < 2; ++c) {
      Points plus = p, minus = p;
      plus[i][c] += h;
      minus[i][c] -= h;
      const double hp = evaluate(OrderKDiagram(plus, q, k), *density, *cost, o).H;
      const double hm = evaluate(OrderKDiagram(minus, q, k), *density, *cost, o).H;
      fd[i][c] = (hp - hm) / (plus[i][c] - minus[i][c]);
    }
  const Points analytic(ev.gradient.begin(), ev.gradient.begin() + static_cast<std::ptrdiff_t>(checked));
  const double rel = max_abs_diff(analytic, fd) / max_abs(analytic);
  std::printf("[ FD holes ] cost=%-14s density=%-8s k=%d rel_err=%.3e\n", to_string(cost_kind).c_str(),
              to_string(density_kind).c_str(), k, rel);
  EXPECT_LT(rel, 1e-6);
}

INSTANTIATE_TEST_SUITE_P(
    AllCostsDensities, HolesCoverage,
    // Order 2 (every cost accepts it) and the two integration paths that differ for cut cells:
    // smooth phi (uniform: closed forms or element rules) and pixel pieces (raster); a few
    // seconds in all.
    ::testing::Combine(::testing::ValuesIn(all_cost_kinds()),
                       ::testing::Values(DensityKind::uniform, DensityKind::raster), ::testing::Values(2)),
    [](const ::testing::TestParamInfo<Case>& param_info) {
      return to_string(std::get<0>(param_info.param)) + "_" + to_string(std::get<1>(param_info.param)) + "_k" +
             std::to_string(std::get<2>(param_info.param));
    });

TEST(HolesCoverage, SumSqUniformIsTheClosedFormAndMatchesAdaptive) {
  const Points p = agents_near_obstacles(6);
  const OrderKDiagram d(p, holed_square(), 3);
  const UniformDensity phi;
  const SumSqCost f;
  const auto closed = evaluate(d, phi, f);
  EvaluateOptions adaptive;
  adaptive.closed_forms = false;
  adaptive.rel_tol = 1e-13;
  const auto quad = evaluate(d, phi, f, adaptive);
  EXPECT_EQ(closed.stats.method, coverage::Quadrature::polygon_moments);
  EXPECT_NEAR(closed.H, quad.H, 1e-12 * closed.H);
  double mass = 0;
  for (double m : closed.mass_W) mass += m;
  EXPECT_NEAR(mass, 3 * holed_square().area(), 1e-13);  // Σ M_W = k |Q| for phi = 1
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_NEAR((closed.centroid_W[i] - quad.centroid_W[i]).norm(), 0.0, 1e-12);
    // sum_sq: dH/dp_i = M_W (p_i - C_W)
    EXPECT_NEAR((closed.gradient[i] - closed.mass_W[i] * (p[i] - closed.centroid_W[i])).norm(), 0.0, 1e-13);
  }
}

}  // namespace
}  // namespace hovcov::test
