// SPDX-License-Identifier: GPL-3.0-or-later
// simulate builds every diagram with one OrderKBuilder, which starts from the previous right-hand
// side's triangulations: over the whole paper run, the diagram of every step is bitwise the one a
// fresh build gives; and a builder fed the run's steps takes the warm start at most of them.
#include <gtest/gtest.h>


#include "control_test_helpers.hpp"
#include "hovcov/control/simulation.hpp"
#include "support/bit_identical_diagrams.hpp"
#include "support/test_budget.hpp"

namespace hovcov::test {
namespace {

TEST(WarmStartSimulation, EveryStepsDiagramIsTheFreshBuildsBits) {
  const auto problem = paper_problem();
  auto integrator = paper_integrator();
  integrator.t_end = full_or_sanitized(integrator.t_end, 5.0);
  control::SimulationOptions options;
  options.threads = 1;
  long steps = 0, warm_steps = 0;
  OrderKBuilder builder(OrderKOptions{1, {}});  // one build per step (simulate's builds also include rk4 stages)
  const auto res = control::simulate(
      problem, paper_agents(), integrator, options, [&](const control::StepState& s) {
        const OrderKDiagram fresh(s.positions, problem.region, problem.order, OrderKOptions{1, {}});
        EXPECT_TRUE(bit_identical(fresh, *s.diagram)) << "step " << s.step;
        const OrderKDiagram again = builder.build(s.positions, problem.region, problem.order);
        EXPECT_TRUE(bit_identical(fresh, again)) << "step " << s.step;
        ++steps;
        if (builder.last_stats().warm_levels == problem.order) ++warm_steps;
        return true;
      });
  EXPECT_EQ(steps, res.steps + 1);
  // The first step has nothing to start from; most later ones start warm at every level.
  EXPECT_GT(warm_steps, steps / 2);
  std::printf("[warm start] %ld of %ld steps' diagrams warm at every level\n", warm_steps, steps);
}

}  // namespace
}  // namespace hovcov::test
