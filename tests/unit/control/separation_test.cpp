// SPDX-License-Identifier: GPL-3.0-or-later
// The anti-collocation term in the paper's scenario, and what happens without it.
#include <gtest/gtest.h>

#include <cstdio>
#include <vector>

#include "control_test_helpers.hpp"
#include "hovcov/control/simulation.hpp"
#include "support/test_budget.hpp"

namespace hovcov::test {
namespace {

// data/scenarios/separation_order2.yaml: the paper's run plus separation {radius 0.05, gain 1}.
TEST(Separation, PaperRunKeepsAgentsApart) {
  auto problem = paper_problem();
  const control::Separation sep{0.05, 1.0};
  problem.controller.separation = sep;
  Recording rec;
  const auto res = control::simulate(problem, paper_agents(), paper_integrator(), {}, rec.observer());
  const double d0 = rec.sep.front();
  double after = 1e9;  // smallest separation once t >= 5
  for (std::size_t s = 0; s < rec.t.size(); ++s)
    if (rec.t[s] >= 5.0) after = std::min(after, rec.sep[s]);
  std::printf("[separation] d_min(0) %.4f, min over run %.4f, min over t >= 5 %.4f, final %.4f "
              "(radius %.3f); H %.8g -> %.8g\n",
              d0, res.min_separation, after, rec.sep.back(), sep.radius, res.H_initial, res.H_final);
  // Never closer than at the start, nor than 0.9 r once the start's close pairs have separated.
  EXPECT_GE(res.min_separation, std::min(d0, 0.9 * sep.radius));
  EXPECT_GE(after, 0.9 * sep.radius);
}

// Without the term: 20 seeds of the paper's scenario; a pair is "collocated" at the end when
// closer than 1e-3 (the typical spacing is ~0.14).
TEST(Separation, WithoutTheTermAcross20Seeds) {
  const auto problem = paper_problem();
  const auto q = control_unit_square();
  // 20 independent runs of serial code (50 agents): one per core at a time, reported in order.
  // Sanitizer builds: 2 of them, the same code.
  const int seeds = full_or_sanitized(20, 2);
  std::vector<control::SimulationResult> runs(static_cast<std::size_t>(seeds));
  run_jobs_in_parallel(seeds, [&](int job) {
    control::SimulationOptions one;
    one.threads = 1;
    runs[static_cast<std::size_t>(job)] =
        control::simulate(problem, paper_agents(static_cast<std::uint64_t>(job) + 1), paper_integrator(), one);
  });
  int runs_with_pairs = 0, total_pairs = 0;
  double smallest = 1e9;
  for (std::uint64_t seed = 1; seed <= static_cast<std::uint64_t>(seeds); ++seed) {
    const auto& run = runs[seed - 1];
    const Points& p = run.final_positions;
    int pairs = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
      for (std::size_t j = i + 1; j < p.size(); ++j) pairs += (p[i] - p[j]).norm() < 1e-3;
    const double dmin = control::min_separation(p);
    smallest = std::min(smallest, dmin);
    runs_with_pairs += pairs > 0;
    total_pairs += pairs;
    std::printf("[no separation] seed %2llu final min separation %.4f collocated pairs %d, H %.6g -> %.6g\n",
                static_cast<unsigned long long>(seed), dmin, pairs, run.H_initial, run.H_final);
    // What the report rests on: every run descended and stayed in Q, whatever its pairs did.
    EXPECT_LT(run.H_final, run.H_initial) << "seed " << seed;
    ASSERT_EQ(p.size(), 50u);
    for (const auto& a : p) EXPECT_TRUE(q.contains(a)) << "seed " << seed << " " << a.transpose();
    EXPECT_GE(run.min_separation, 0.0);
    EXPECT_LE(run.min_separation, dmin) << "the run's smallest separation includes its last step";
  }
  std::printf("[no separation] %d of %d runs end with collocated pairs (%d pairs); smallest final "
              "separation %.4f\n", runs_with_pairs, seeds, total_pairs, smallest);
}

}  // namespace
}  // namespace hovcov::test
