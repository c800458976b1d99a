// SPDX-License-Identifier: GPL-3.0-or-later
// EvaluateOptions::start_degree, the ladder of rules an adaptive element climbs before it is
// split: every start gives H within its estimate of a far finer evaluation (and the estimate
// within 2 rel_tol), starting at the low/high pair is allowed, and degrees out of range throw.
#include <gtest/gtest.h>

#include "coverage_test_helpers.hpp"
#include "hovcov/coverage/evaluate.hpp"
#include "hovcov/error.hpp"
#include "hovcov/quadrature/quadrature_config.hpp"

namespace hovcov::test {
namespace {

TEST(RuleLadder, EveryStartMeetsTheTolerance) {
  const auto phi = make_density(DensityKind::gaussian);
  const OrderKDiagram diagram(random_agents(10, 97), unit_square(), 2);
  for (CostKind ck : {CostKind::max, CostKind::pnorm, CostKind::bistatic_radar}) {
    const auto cost = make_test_cost(ck);
    coverage::EvaluateOptions fine;
    fine.rel_tol = 1e-13;
    const auto ref = coverage::evaluate(diagram, *phi, *cost, fine);
    for (int start : {1, 3, 9, 15, 21}) {
      SCOPED_TRACE(to_string(ck) + " start_degree " + std::to_string(start));
      coverage::EvaluateOptions o;
      o.rel_tol = 1e-9;
      o.start_degree = start;
      const auto ev = coverage::evaluate(diagram, *phi, *cost, o);
      ASSERT_TRUE(ev.stats.converged());
      EXPECT_LE(std::abs(ev.H - ref.H), std::max(ev.error.H, 1e-15 * std::abs(ref.H)));
      EXPECT_LE(ev.error.H, 2 * o.rel_tol * std::abs(ref.H));
      EXPECT_LT(max_abs_diff(ev.gradient, ref.gradient), 1e-6 * max_abs(ref.gradient));
    }
  }
}

TEST(RuleLadder, RejectsDegreesOutOfRange) {
  const OrderKDiagram diagram(random_agents(5, 98), unit_square(), 2);
  const auto phi = make_density(DensityKind::gaussian);
  const auto cost = make_test_cost(CostKind::max);
  for (int bad : {0, -3, config::max_triangle_rule_degree + 1}) {
    coverage::EvaluateOptions o;
    o.start_degree = bad;
    EXPECT_THROW(coverage::evaluate(diagram, *phi, *cost, o), InvalidInput) << bad;
  }
}

}  // namespace
}  // namespace hovcov::test
