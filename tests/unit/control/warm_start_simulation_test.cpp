// simulate warm-starts every diagram from the previous right-hand side's (OrderKOptions::
// warm_start): over the whole paper run, the diagram of every step is bitwise the one a fresh
// build gives, and the warm start is really taken at most steps.
#include <gtest/gtest.h>


#include "../../../src/voronoi/k_set_construction.hpp"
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
  options.threads = 1;  // the observer runs on the thread of the builds: their stats are its own
  long steps = 0, warm_steps = 0;
  const auto res = control::simulate(
      problem, paper_agents(), integrator, options, [&](const control::StepState& s) {
        // The step's diagram was the last build on this thread (all of its levels warm or not).
        const int warm_levels = detail::last_build_stats().warm_levels;
        EXPECT_TRUE(s.diagram->has_structure());
        const OrderKDiagram fresh(s.positions, problem.region, problem.order, {1});
        EXPECT_TRUE(bit_identical(fresh, *s.diagram)) << "step " << s.step;
        ++steps;
        if (warm_levels == problem.order) ++warm_steps;
        return true;
      });
  EXPECT_EQ(steps, res.steps + 1);
  // The first step has nothing to start from; most later ones start warm at every level.
  EXPECT_GT(warm_steps, steps / 2);
  std::printf("[warm start] %ld of %ld steps' diagrams warm at every level\n", warm_steps, steps);
}

}  // namespace
}  // namespace hovcov::test
