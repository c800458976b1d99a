// SPDX-License-Identifier: GPL-3.0-or-later
// sum and max under uniform and raster densities take the exact distance integrals
// (Quadrature::distance_moments): against the adaptive path forced on the same diagram at
// rel_tol 1e-12 (a different method: Gauss rules on the bisector-cut, fanned pieces), for
// k = 1..3, with coincident agents, and for pnorm with p = 1 (which is sum). The independent
// reference (reference_integration_test.cpp) covers the same pairs at its own resolution.
#include <gtest/gtest.h>

#include "coverage_test_helpers.hpp"
#include "evaluation_checks.hpp"
#include "hovcov/cost/max.hpp"
#include "hovcov/cost/pnorm.hpp"
#include "hovcov/cost/sum.hpp"
#include "hovcov/coverage/evaluate.hpp"

namespace hovcov::test {
namespace {

TEST(DistanceForm, AgreesWithAdaptiveQuadrature) {
  const SumCost sum;
  const MaxCost max;
  const PNormCost pnorm1(1.0);
  for (DensityKind dk : {DensityKind::uniform, DensityKind::raster}) {
    const auto phi = make_density(dk);
    for (int k = 1; k <= 3; ++k) {
      Points p = random_agents(9, 61u + static_cast<unsigned>(k));
      p.push_back(p[2]);  // a coincident pair: equal distances everywhere (max's ties)
      const OrderKDiagram diagram(p, unit_square(), k);
      coverage::EvaluateOptions forced;
      forced.closed_forms = false;
      forced.rel_tol = 1e-12;
      for (const CostFunction* cost : {static_cast<const CostFunction*>(&sum),
                                       static_cast<const CostFunction*>(&max),
                                       static_cast<const CostFunction*>(&pnorm1)}) {
        SCOPED_TRACE(cost->name() + " " + to_string(dk) + " k=" + std::to_string(k));
        const auto a = coverage::evaluate(diagram, *phi, *cost);
        const auto b = coverage::evaluate(diagram, *phi, *cost, forced);
        EXPECT_EQ(a.stats.method, coverage::Quadrature::distance_moments);
        EXPECT_EQ(a.error.H, 0.0);
        ASSERT_TRUE(b.stats.converged());
        expect_same(a, b, 1e-10);
      }
    }
  }
}

// A smooth density that is neither uniform nor a raster keeps the adaptive path.
TEST(DistanceForm, OtherDensitiesStayAdaptive) {
  const auto phi = make_density(DensityKind::gaussian);
  const OrderKDiagram diagram(random_agents(6, 71), unit_square(), 2);
  EXPECT_EQ(coverage::evaluate(diagram, *phi, SumCost()).stats.method, coverage::Quadrature::adaptive);
  EXPECT_EQ(coverage::evaluate(diagram, *phi, PNormCost(3.0)).stats.method, coverage::Quadrature::adaptive);
}

}  // namespace
}  // namespace hovcov::test
