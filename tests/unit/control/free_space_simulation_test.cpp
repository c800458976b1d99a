// SPDX-License-Identifier: GPL-3.0-or-later
// Simulation in a region with an obstacle: a wall thinner than one step's travel is never
// crossed (agents stop on it and slide; unicycles stop on it), whatever the integrator's dt;
// every position stays in Q.
#include <gtest/gtest.h>

#include "control_test_helpers.hpp"
#include "hovcov/density/gaussian_mixture.hpp"
#include "hovcov/geometry/region.hpp"

namespace hovcov::test {
namespace {

// A wall 1e-3 thick at x = 0.5 from y = 0.02 to 0.98; a density bump on its right.
control::Problem wall_problem(const GaussianMixture& phi, control::Law law) {
  const Region q(Points{{0, 0}, {1, 0}, {1, 1}, {0, 1}}, {{{0.5, 0.02}, {0.501, 0.02}, {0.501, 0.98}, {0.5, 0.98}}});
  control::Problem p{q.hull(), 1, &phi, &sum_sq_cost(), {}};
  p.free_space = q;
  p.controller.law = law;
  p.controller.gain = 4.0;
  return p;
}

GaussianMixture bump_on_the_right() {
  GaussianComponent c;
  c.weight = 1.0;
  c.mean = Vec2(0.9, 0.5);
  c.cov << 0.002, 0.0, 0.0, 0.002;
  return GaussianMixture({c});
}

TEST(FreeSpaceSimulation, AWallThinnerThanAStepIsNeverCrossed) {
  const GaussianMixture phi = bump_on_the_right();
  for (control::Law law : {control::Law::gradient, control::Law::centroid})
    for (double dt : {0.05, 0.5}) {
      const control::Problem problem = wall_problem(phi, law);
      const Points initial = {{0.3, 0.45}, {0.3, 0.55}, {0.45, 0.5}, {0.2, 0.3}};
      control::IntegratorOptions in;
      in.method = control::Method::euler;
      in.dt = dt;
      in.t_end = 10 * dt;
      std::vector<Points> path;
      control::simulate(problem, initial, in, {}, [&](const control::StepState& s) {
        path.push_back(s.positions);
        return true;
      });
      ASSERT_GE(path.size(), 2u);
      bool moved_far = false;
      for (std::size_t s = 0; s + 1 < path.size(); ++s)
        for (std::size_t i = 0; i < initial.size(); ++i) {
          const Vec2 a = path[s][i], b = path[s + 1][i];
          EXPECT_TRUE(problem.free_space->contains(b) ||
                      (nearest_point_in(*problem.free_space, b) - b).norm() < 1e-12)
              << "agent " << i << " at " << b.transpose();
          moved_far |= (b - a).norm() > 0.001;
          // From the left of the wall to its right only around its ends.
          if (a.x() <= 0.5 && b.x() >= 0.501) {
            EXPECT_TRUE(std::max(a.y(), b.y()) >= 0.98 || std::min(a.y(), b.y()) <= 0.02);
          }
        }
      EXPECT_TRUE(moved_far) << "steps longer than the wall is thick";
      // Pressed against the wall: some agent ends on its face.
      bool on_wall = false;
      for (const Vec2& p : path.back()) on_wall |= std::abs(p.x() - 0.5) < 1e-9;
      EXPECT_TRUE(on_wall) << "dt = " << dt;
    }
}

// Unicycles cannot move sideways: a step that meets the wall stops on it (no slide), so an agent
// on the wall's face at both ends of a step has not moved; none crosses it, all stay in Q.
TEST(FreeSpaceSimulation, UnicyclesStopAtTheWallInsteadOfSliding) {
  const GaussianMixture phi = bump_on_the_right();
  control::Problem problem = wall_problem(phi, control::Law::centroid);
  problem.dynamics.model = control::AgentModel::unicycle;
  problem.dynamics.max_speed = 0.5;
  problem.dynamics.max_turn_rate = 2.0;
  problem.dynamics.lookahead = 0.05;
  problem.dynamics.initial_headings = {0.3};  // facing the wall, a little upwards
  const Points initial = {{0.3, 0.45}, {0.3, 0.55}, {0.45, 0.5}, {0.2, 0.3}};
  control::IntegratorOptions in;
  in.method = control::Method::rk4;
  in.dt = 0.1;
  in.t_end = 3.0;
  std::vector<Points> path;
  control::simulate(problem, initial, in, {}, [&](const control::StepState& s) {
    path.push_back(s.positions);
    return true;
  });
  int held_on_wall = 0;
  for (std::size_t s = 0; s + 1 < path.size(); ++s)
    for (std::size_t i = 0; i < initial.size(); ++i) {
      const Vec2 a = path[s][i], b = path[s + 1][i];
      EXPECT_TRUE(problem.free_space->contains(b) || (nearest_point_in(*problem.free_space, b) - b).norm() < 1e-12)
          << "agent " << i << " at " << b.transpose();
      if (a.x() <= 0.5 && b.x() >= 0.501) {
        EXPECT_TRUE(std::max(a.y(), b.y()) >= 0.98 || std::min(a.y(), b.y()) <= 0.02);
      }
      if (std::abs(a.x() - 0.5) < 1e-9 && std::abs(b.x() - 0.5) < 1e-9) {
        EXPECT_EQ(a, b) << "agent " << i << " slid along the wall at step " << s;
        ++held_on_wall;
      }
    }
  EXPECT_GT(held_on_wall, 0) << "no agent pressed against the wall";
}

}  // namespace
}  // namespace hovcov::test
