// SPDX-License-Identifier: GPL-3.0-or-later
// Decentralised agents: local diagrams from neighbour sets give the centralised result.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "control_test_helpers.hpp"
#include "hovcov/control/decentralised.hpp"
#include "hovcov/control/simulation.hpp"
#include "support/test_budget.hpp"

namespace hovcov::test {
namespace {

TEST(Decentralised, LocalStepEqualsCentralisedAtTheSameState) {
  const auto problem = paper_problem();
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const Points p = paper_agents(seed, 60);
    const auto central = control::evaluate_dynamics(problem, p);
    for (int i = 0; i < 60; ++i) {
      const auto local = control::local_agent_step(problem, p, i, central.diagram.neighbors(i));
      // The exact cells are the same; their rounded corners may differ in the last bit (the
      // lazy-exact rounding depends on the construction history), hence 1e-15 and not ==.
      EXPECT_LE((local.velocity - central.velocities[i]).norm(), 1e-15) << seed << " " << i;
      EXPECT_EQ(local.neighbours, central.diagram.neighbors(i));
    }
  }
}

// The configuration where the paper's N_i (of the previous step) is not enough. Order 1, agents
// a = 0 (0.35, 0.5), b = 1 (0.65, 0.5), i = 2 (0.5, 0.2), j = 3 (0.5, 0.85): the Delaunay edge is
// ab (j lies outside the circle through a, b, i), so N_2 = {0, 1}: V_i and V_j meet nowhere.
// Agent j then moves to (0.5, 0.45), inside that circle (centre (0.5, 0.3875), radius 0.1875): the edge flips to ij and V_i now borders
// V_j. Agent i's local diagram from N_i = {0, 1} misses j and gets the wrong cell; the two-hop set
// N_i ∪ N_0 ∪ N_1 contains j (a neighbour of a and b) and gives the centralised velocity.
TEST(Decentralised, PaperNeighbourSetFailsAcrossAnEdgeFlipTwoHopDoesNot) {
  control::Problem problem{control_unit_square(), 1, &uniform_phi(), &sum_sq_cost(), {}};
  problem.controller.law = control::Law::centroid;
  const Points before{{0.35, 0.5}, {0.65, 0.5}, {0.5, 0.2}, {0.5, 0.85}};
  const OrderKDiagram d0(before, problem.region, 1);
  ASSERT_EQ(d0.neighbors(2), (std::vector<int>{0, 1}));
  std::vector<std::vector<int>> N(4);
  for (int a = 0; a < 4; ++a) N[a] = d0.neighbors(a);
  Points after = before;
  after[3] = Vec2(0.5, 0.45);
  const auto central = control::evaluate_dynamics(problem, after);
  ASSERT_EQ(central.diagram.neighbors(2), (std::vector<int>{0, 1, 3}));
  const auto paper = control::neighbour_sets(N, control::NeighbourRule::paper);
  const auto two_hop = control::neighbour_sets(N, control::NeighbourRule::two_hop);
  const auto wrong = control::local_agent_step(problem, after, 2, paper[2]);
  const auto right = control::local_agent_step(problem, after, 2, two_hop[2]);
  EXPECT_GT((wrong.velocity - central.velocities[2]).norm(), 1e-3);  // measured 6.3e-3
  EXPECT_LE((right.velocity - central.velocities[2]).norm(), 1e-15);
  EXPECT_EQ(two_hop[2], (std::vector<int>{0, 1, 3}));
}

double max_diff(const std::vector<Points>& a, const std::vector<Points>& b) {
  double m = 0.0;
  for (std::size_t s = 0; s < a.size(); ++s)
    for (std::size_t i = 0; i < a[s].size(); ++i) m = std::max(m, (a[s][i] - b[s][i]).norm());
  return m;
}

void neighbour_stats(const Recording& rec, const char* label) {
  double sum = 0.0;
  std::size_t count = 0, largest = 0;
  for (const auto& sets : rec.sets)
    for (const auto& s : sets) {
      sum += static_cast<double>(s.size());
      largest = std::max(largest, s.size());
      ++count;
    }
  std::printf("[%s] |S_i| mean %.2f max %zu over %zu agent-steps\n", label, sum / count, largest, count);
}

TEST(Decentralised, WholePaperRunMatchesCentralised) {
  const auto problem = paper_problem();
  auto in = paper_integrator();
  // Sanitizer builds: the first 100 steps (the paper's N_i departs at step 28), not the 1000.
  in.t_end = full_or_sanitized(in.t_end, 5.0);
  Recording central, dec_paper, dec_two;
  control::SimulationOptions o;
  o.mode = control::Mode::decentralised;
  o.neighbours = control::NeighbourRule::two_hop;
  // The centralised run is serial code at 50 agents: run it beside the two-hop run (whose agents
  // already run in parallel), each recording its own steps.
  double w_two = 0.0;
  run_jobs_in_parallel(2, [&](int job) {
    if (job == 0) {
      control::SimulationOptions one;
      one.threads = 1;
      control::simulate(problem, paper_agents(), in, one, central.observer());
    } else {
      const auto t0 = std::chrono::steady_clock::now();
      control::simulate(problem, paper_agents(), in, o, dec_two.observer());
      w_two = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
  });
  // The paper's N_i (of the previous step): run until it has departed from the centralised
  // trajectory by more than 1e-6, which is all the test claims of it (measured 6.5e-2 by t = 50).
  double d_paper = 0.0;
  long departed_at = -1;
  auto record_paper = dec_paper.observer();
  o.neighbours = control::NeighbourRule::paper;
  const auto t0 = std::chrono::steady_clock::now();
  control::simulate(problem, paper_agents(), in, o, [&](const control::StepState& s) {
    record_paper(s);
    const auto& c = central.positions.at(static_cast<std::size_t>(s.step));
    for (std::size_t i = 0; i < c.size(); ++i) d_paper = std::max(d_paper, (s.positions[i] - c[i]).norm());
    if (d_paper > 1e-6) {
      departed_at = s.step;
      return false;
    }
    return true;
  });
  const double w_paper = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_EQ(central.positions.size(), dec_two.positions.size());
  const double d_two = max_diff(central.positions, dec_two.positions);
  double dH = 0.0;
  for (std::size_t s = 0; s < central.H.size(); ++s) dH = std::max(dH, std::abs(central.H[s] - dec_two.H[s]));
  std::printf("[decentralised] max |p_central - p_dec|: two-hop %.3e over %zu steps (%.1f s); paper N_i "
              "%.3e at step %ld (t = %.2f, %.1f s); max |H diff| %.2e\n",
              d_two, central.positions.size() - 1, w_two, d_paper, departed_at,
              departed_at >= 0 ? dec_paper.t.back() : -1.0, w_paper, dH);
  neighbour_stats(dec_paper, "paper N_i");
  neighbour_stats(dec_two, "two-hop");
  EXPECT_LE(d_two, 1e-12);
  // The paper's N_i of the previous step is not enough here: a topology change inside a step
  // brings in an agent two hops away, as in the edge-flip test above.
  EXPECT_GT(d_paper, 1e-6);
  EXPECT_LE(dH, 1e-14);
}

}  // namespace
}  // namespace hovcov::test
