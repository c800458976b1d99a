// SPDX-License-Identifier: GPL-3.0-or-later
// Agent models (agent_dynamics.hpp): a unicycle's velocity lies along its heading and inside
// its limits, and unclamped its point ahead moves exactly with the command; a double
// integrator's acceleration is inside its limit; at a fixed density each model's H settles, with
// what the model guarantees (unicycle: H non-increasing; double integrator: gain H + kinetic
// energy non-increasing while H itself is not monotone); bad parameters are reported.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "control_test_helpers.hpp"
#include "hovcov/control/agent_dynamics.hpp"
#include "hovcov/control/simulation.hpp"
#include "hovcov/error.hpp"

namespace hovcov::test {
namespace {

using control::AgentModel;

Eigen::VectorXd random_state(int n, int extra, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-4.0, 4.0);
  Eigen::VectorXd x(n * (2 + extra));
  for (Eigen::Index i = 0; i < x.size(); ++i) x[i] = u(rng);
  return x;
}
Points random_commands(int n, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  Points w(n);
  for (auto& v : w) v = Vec2(u(rng), u(rng));
  return w;
}

TEST(Unicycle, VelocityAlongTheHeadingAndInsideTheLimits) {
  control::AgentDynamics d;
  d.model = AgentModel::unicycle;
  d.max_speed = 0.7;
  d.max_turn_rate = 1.5;
  d.lookahead = 0.1;
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 7;
    const Eigen::VectorXd x = random_state(n, 1, rng);
    const Points w = random_commands(n, rng);
    const control::ModelRate r = control::model_rate(d, x, w);
    for (int i = 0; i < n; ++i) {
      const double theta = x[2 * n + i];
      const double v = r.inputs[i].x(), omega = r.inputs[i].y();
      EXPECT_LE(std::abs(v), d.max_speed);
      EXPECT_LE(std::abs(omega), d.max_turn_rate);
      // dp/dt = v (cos, sin): the sideways component is zero, the forward one is v.
      EXPECT_NEAR(-std::sin(theta) * r.velocities[i].x() + std::cos(theta) * r.velocities[i].y(), 0.0, 1e-15);
      EXPECT_NEAR(std::cos(theta) * r.velocities[i].x() + std::sin(theta) * r.velocities[i].y(), v, 1e-15);
      EXPECT_EQ(r.rate[2 * n + i], omega);
    }
  }
}

TEST(Unicycle, UnclampedThePointAheadMovesWithTheCommand) {
  // z = p + l (cos, sin): dz/dt = v h + l omega h_perp = w exactly when no limit binds.
  control::AgentDynamics d;
  d.model = AgentModel::unicycle;
  d.lookahead = 0.25;
  std::mt19937_64 rng(9);
  for (int trial = 0; trial < 100; ++trial) {
    const int n = 5;
    const Eigen::VectorXd x = random_state(n, 1, rng);
    const Points w = random_commands(n, rng);
    const control::ModelRate r = control::model_rate(d, x, w);
    for (int i = 0; i < n; ++i) {
      const double theta = x[2 * n + i], omega = r.rate[2 * n + i];
      const Vec2 dz = r.velocities[i] + d.lookahead * omega * Vec2(-std::sin(theta), std::cos(theta));
      EXPECT_NEAR(dz.x(), w[i].x(), 1e-14);
      EXPECT_NEAR(dz.y(), w[i].y(), 1e-14);
    }
  }
}

TEST(DoubleIntegrator, AccelerationIsTheDampedForceInsideItsLimit) {
  control::AgentDynamics d;
  d.model = AgentModel::double_integrator;
  d.max_accel = 0.8;
  d.damping = 1.7;
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 6;
    const Eigen::VectorXd x = random_state(n, 2, rng);
    const Points w = random_commands(n, rng);
    const control::ModelRate r = control::model_rate(d, x, w);
    for (int i = 0; i < n; ++i) {
      const Vec2 v(x[2 * n + 2 * i], x[2 * n + 2 * i + 1]);
      const Vec2 u = w[i] - d.damping * v;
      EXPECT_LE(r.inputs[i].norm(), d.max_accel * (1 + 1e-15));
      EXPECT_EQ(r.velocities[i], v);                         // dp/dt = v
      EXPECT_NEAR(r.inputs[i].x() * u.y() - r.inputs[i].y() * u.x(), 0.0, 1e-13);  // along u
      if (u.norm() <= d.max_accel) {
        EXPECT_EQ(r.inputs[i], u);
      }
    }
  }
}

// The paper's problem at order 2, 20 agents, gradient law at gain 10 (so that the agents
// settle within the run), rk4 at dt 0.05.
struct Observed {
  std::vector<double> t, H, kinetic, max_accel, sideways, speed, turn;
  control::SimulationResult result;
};
Observed run_model(const control::AgentDynamics& d, double t_end) {
  control::Problem p = paper_problem();
  p.controller.gain = 10.0;
  p.dynamics = d;
  control::IntegratorOptions in = paper_integrator();
  in.t_end = t_end;
  Observed o;
  o.result = control::simulate(p, paper_agents(11, 20), in, {}, [&](const control::StepState& s) {
    o.t.push_back(s.t);
    o.H.push_back(s.H);
    double kinetic = 0.0, accel = 0.0, side = 0.0, speed = 0.0, turn = 0.0;
    for (std::size_t i = 0; i < s.positions.size(); ++i) {
      kinetic += 0.5 * s.velocities[i].squaredNorm();
      speed = std::max(speed, s.velocities[i].norm());
      if (d.model == AgentModel::double_integrator) accel = std::max(accel, (*s.inputs)[i].norm());
      if (d.model == AgentModel::unicycle) {
        const double th = (*s.headings)[i];
        side = std::max(side, std::abs(-std::sin(th) * s.velocities[i].x() + std::cos(th) * s.velocities[i].y()));
        turn = std::max(turn, std::abs((*s.inputs)[i].y()));
      }
    }
    o.kinetic.push_back(kinetic);
    o.max_accel.push_back(accel);
    o.sideways.push_back(side);
    o.speed.push_back(speed);
    o.turn.push_back(turn);
    return true;
  });
  return o;
}

TEST(Unicycle, HIsNonIncreasingAndSettles) {
  control::AgentDynamics d;
  d.model = AgentModel::unicycle;
  d.max_speed = 0.1;
  d.max_turn_rate = 2.0;
  d.initial_headings = {0.3};
  const Observed o = run_model(d, 20.0);
  ASSERT_GT(o.H.size(), 100u);
  for (std::size_t s = 1; s < o.H.size(); ++s) EXPECT_LE(o.H[s], o.H[s - 1] * (1 + 1e-12)) << "step " << s;
  for (std::size_t s = 0; s < o.H.size(); ++s) {
    EXPECT_LE(o.sideways[s], 1e-15);
    EXPECT_LE(o.speed[s], 0.1 * (1 + 1e-15));
    EXPECT_LE(o.turn[s], 2.0);
  }
  // Settled: over the last 5 time units H falls by under 1% of its whole fall, and the agents
  // crawl (coverage has slow modes: the single integrator's own fall over t in [15, 20] is 0.2%).
  const std::size_t m = o.H.size() - 1, back = m - 100;
  EXPECT_LT(o.H[back] - o.H[m], 0.01 * (o.H[0] - o.H[m]));
  EXPECT_LT(o.speed[m], 0.1 * o.speed[0]);
  EXPECT_LT(o.H[m], 0.6 * o.H[0]);
}

TEST(DoubleIntegrator, EnergyIsNonIncreasingAndHSettlesThoughNotMonotone) {
  control::AgentDynamics d;
  d.model = AgentModel::double_integrator;
  d.damping = 0.3;  // underdamped: H overshoots
  const Observed o = run_model(d, 30.0);
  bool H_rose = false;
  for (std::size_t s = 1; s < o.H.size(); ++s) {
    // E = gain H + 1/2 sum |v|^2 (gain 10), up to rk4's error at dt = 0.05.
    const double E = 10.0 * o.H[s] + o.kinetic[s], E_before = 10.0 * o.H[s - 1] + o.kinetic[s - 1];
    EXPECT_LE(E, E_before * (1 + 1e-9)) << "step " << s;
    H_rose = H_rose || o.H[s] > o.H[s - 1];
  }
  EXPECT_TRUE(H_rose) << "underdamped: H should overshoot somewhere";
  const std::size_t m = o.H.size() - 1, back = m - 100;
  EXPECT_LT(std::abs(o.H[back] - o.H[m]), 0.01 * (o.H[0] - o.H[m]));
  EXPECT_LT(o.H[m], 0.6 * o.H[0]);
}

TEST(DoubleIntegrator, AccelerationLimitHoldsOverARun) {
  control::AgentDynamics d;
  d.model = AgentModel::double_integrator;
  d.max_accel = 0.05;
  d.damping = 2.0;
  const Observed o = run_model(d, 5.0);
  for (double a : o.max_accel) EXPECT_LE(a, 0.05 * (1 + 1e-15));
  EXPECT_GT(*std::max_element(o.max_accel.begin(), o.max_accel.end()), 0.05 * (1 - 1e-12));  // it binds
  EXPECT_LT(o.H.back(), o.H.front());
}

TEST(AgentDynamics, SingleIntegratorIsTheDefaultAndChangesNothing) {
  const control::Problem p = paper_problem();
  EXPECT_EQ(p.dynamics.model, AgentModel::single_integrator);
  EXPECT_EQ(control::extra_per_agent(AgentModel::single_integrator), 0);
  EXPECT_EQ(control::to_string(AgentModel::double_integrator), "double_integrator");
}

TEST(AgentDynamics, BadParametersAreReported) {
  const auto rejects = [](control::AgentDynamics d, const std::string& word) {
    try {
      control::validate(d, 4);
      ADD_FAILURE() << "accepted, expected an error naming " << word;
    } catch (const InvalidInput& e) {
      EXPECT_NE(std::string(e.what()).find(word), std::string::npos) << e.what();
    }
  };
  control::AgentDynamics u;
  u.model = AgentModel::unicycle;
  auto d = u;
  d.max_speed = 0.0;
  rejects(d, "max_speed");
  d = u;
  d.max_turn_rate = std::nan("");
  rejects(d, "max_turn_rate");
  d = u;
  d.lookahead = -1;
  rejects(d, "lookahead");
  d = u;
  d.initial_headings = {1, 2};
  rejects(d, "headings");
  control::AgentDynamics di;
  di.model = AgentModel::double_integrator;
  d = di;
  d.max_accel = -2;
  rejects(d, "max_accel");
  d = di;
  d.damping = -0.1;
  rejects(d, "damping");
  d = di;
  d.initial_velocities = Points(3, Vec2::Zero());
  rejects(d, "velocities");
  control::Problem p = paper_problem();
  p.dynamics = u;
  p.dynamics.lookahead = 0;
  EXPECT_THROW(control::simulate(p, paper_agents(3, 10), paper_integrator()), InvalidInput);
}

}  // namespace
}  // namespace hovcov::test
