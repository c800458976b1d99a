// SPDX-License-Identifier: GPL-3.0-or-later
// sum and max under densities with no closed form are integrated site by site, each site's
// terms over the piece's signed fan from the site (src/coverage/evaluate.cpp, "separated").
// Checked on agents placed where the fans are delicate: at a corner of Q (a vertex of its
// cells), on Q's edge and on a bisector (on an edge of its cells), a close pair (two sites in one
// cell), a coincident pair, and a site near a cell edge; against
//   - the one-fan adaptive path forced (closed_forms = false) at rel_tol 1e-12: a different
//     integrand and different coordinates;
//   - the independent quadtree reference (coverage_test_helpers.hpp), at its own accuracy;
//   - central finite differences of H for the gradient.
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "coverage_test_helpers.hpp"
#include "evaluation_checks.hpp"
#include "support/test_budget.hpp"
#include "hovcov/coverage/evaluate.hpp"

namespace hovcov::test {
namespace {

using coverage::evaluate;
using coverage::EvaluateOptions;

// Agents on the delicate places (see the file comment) plus a few random ones. with_ties:
// also the exact ties (an agent on the bisector of two others, a coincident pair).
Points delicate_agents(bool with_ties = true) {
  Points p{{0.0, 0.0},                    // a corner of Q: a vertex of its cells
           {0.55, 0.0},                   // on Q's bottom edge
           {0.42, 0.27}, {0.43, 0.275},   // a close pair: two sites in one cell
           {0.15, 0.9}};
  if (with_ties)
    p.insert(p.end(), {{0.3, 0.6}, {0.7, 0.6},    // a pair whose bisector x = 0.5 ...
                       {0.5, 0.6},                // ... holds this agent (an edge of its cells)
                       {0.8, 0.85}, {0.8, 0.85}}); // coincident
  for (const Vec2& q : random_agents(4, 97)) p.push_back(q);
  return p;
}

TEST(SiteSeparated, AgreesWithTheOneFanPath) {
  const SumCost sum;
  const MaxCost max;
  const PNormCost pnorm1(1.0);
  for (DensityKind dk : {DensityKind::gaussian, DensityKind::function}) {
    const auto phi = make_density(dk);
    // Sanitizer builds (support/test_budget.hpp): order 2 only.
    for (int k = full_or_sanitized(1, 2); k <= full_or_sanitized(3, 2); ++k) {
      const OrderKDiagram diagram(delicate_agents(), unit_square(), k);
      EvaluateOptions o, forced;
      o.rel_tol = forced.rel_tol = 1e-12;
      forced.closed_forms = false;
      for (const CostFunction* cost : {static_cast<const CostFunction*>(&sum),
                                       static_cast<const CostFunction*>(&max),
                                       static_cast<const CostFunction*>(&pnorm1)}) {
        SCOPED_TRACE(cost->name() + " " + to_string(dk) + " k=" + std::to_string(k));
        const auto a = evaluate(diagram, *phi, *cost, o);
        const auto b = evaluate(diagram, *phi, *cost, forced);
        EXPECT_EQ(a.stats.method, coverage::Quadrature::adaptive);
        ASSERT_TRUE(a.stats.converged());
        ASSERT_TRUE(b.stats.converged());
        expect_same(a, b, 1e-10, /*cells=*/true);
      }
    }
  }
}

// Without the exact ties: the reference (which breaks ties by index at its nodes) is off by
// ~2e-6 in M_W about the agent on a bisector, where the two adaptive paths and sum_sq's
// polynomial integrand agree to 1e-16.
TEST(SiteSeparated, AgreesWithTheIndependentReference) {
  const auto phi = make_density(DensityKind::gaussian);
  const Points p = delicate_agents(false);
  // Sanitizer builds: max only (the reference's quadtree is the cost).
  const std::vector<CostKind> costs = full_or_sanitized(std::vector<CostKind>{CostKind::sum, CostKind::max},
                                                        std::vector<CostKind>{CostKind::max});
  for (const CostKind ck : costs) {
    const auto cost = make_test_cost(ck);
    const auto ev = evaluate(OrderKDiagram(p, unit_square(), 2), *phi, *cost);
    const Reference ref = reference_integration(p, 2, [&](const Vec2& q) { return phi->value(q); }, *cost);
    const ReferenceErrors rel = reference_errors(ev, ref);
    std::printf("[ reference ] cost=%s rel(H)=%.2e rel(M_W)=%.2e rel(grad)=%.2e\n", to_string(ck).c_str(),
                rel.H, rel.mass_W, rel.gradient);
    // The reference's own accuracy (reference_integration_test.cpp).
    EXPECT_LT(rel.H, 1e-7) << to_string(ck);
    EXPECT_LT(rel.mass_W, 1e-6) << to_string(ck);
    EXPECT_LT(rel.gradient, 1e-5) << to_string(ck);
  }
}

// Central differences of H; agents moved one at a time, including the close pair and the agent
// on the bisector (their own fans move with them).
TEST(SiteSeparated, GradientMatchesCentralDifferencesNearSites) {
  const auto phi = make_density(DensityKind::gaussian);
  Points p = delicate_agents();
  p.erase(p.begin() + 9);  // the coincident copy: H is not differentiable along it
  EvaluateOptions o;
  o.rel_tol = 1e-13;
  constexpr double h = 1e-6;
  for (const CostKind ck : {CostKind::sum, CostKind::max}) {
    const auto cost = make_test_cost(ck);
    const auto ev = evaluate(OrderKDiagram(p, unit_square(), 2), *phi, *cost, o);
    ASSERT_TRUE(ev.stats.converged());
    double worst = 0;
    // The corner agent, the close pair, one of the pair about the bisector and the agent on it
    // (sanitizer builds: the close pair only).
    const std::vector<std::size_t> moved = full_or_sanitized(std::vector<std::size_t>{0, 2, 3, 5, 7},
                                                             std::vector<std::size_t>{2, 3});
    for (std::size_t i : moved)
      for (int c = 0; c < 2; ++c) {
        Points plus = p, minus = p;
        plus[i][c] += h;
        minus[i][c] -= h;
        const double fd = (evaluate(OrderKDiagram(plus, unit_square(), 2), *phi, *cost, o).H -
                           evaluate(OrderKDiagram(minus, unit_square(), 2), *phi, *cost, o).H) /
                          (plus[i][c] - minus[i][c]);
        worst = std::max(worst, std::abs(ev.gradient[i][c] - fd));
      }
    const double rel = worst / max_abs(ev.gradient);
    std::printf("[ FD ] cost=%s rel_err=%.2e\n", to_string(ck).c_str(), rel);
    EXPECT_LT(rel, 1e-6) << to_string(ck);
  }
}

}  // namespace
}  // namespace hovcov::test
