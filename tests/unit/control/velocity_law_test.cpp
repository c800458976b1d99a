// SPDX-License-Identifier: GPL-3.0-or-later
// control::VelocityLaw: a law of one's own runs through simulate's own path (the built-in laws
// written by hand give their trajectories bit for bit), sees t and the state it is called at,
// and broken laws are reported, not integrated.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "control_test_helpers.hpp"
#include "hovcov/control/simulation.hpp"
#include "hovcov/control/velocity_law.hpp"
#include "hovcov/error.hpp"

namespace hovcov::test {
namespace {

// The built-in laws computed independently of control::velocities (the same formulas).
class HandWritten final : public control::VelocityLaw {
 public:
  explicit HandWritten(control::Law law, double gain) : law_(law), gain_(gain) {}
  Points velocities(const control::LawInput& in) const override {
    Points v(in.positions.size());
    for (std::size_t i = 0; i < v.size(); ++i) {
      v[i] = law_ == control::Law::gradient ? Vec2(-gain_ * in.evaluation.gradient[i])
                                            : Vec2(gain_ * (in.evaluation.centroid_W[i] - in.positions[i]));
    }
    return v;
  }

 private:
  control::Law law_;
  double gain_;
};

// Records what the law is called with.
class Spy final : public control::VelocityLaw {
 public:
  mutable std::vector<double> t;
  mutable std::vector<std::size_t> headings, agent_velocities;
  mutable bool diagram_matches = true;
  Points velocities(const control::LawInput& in) const override {
    t.push_back(in.t);
    headings.push_back(in.headings.size());
    agent_velocities.push_back(in.agent_velocities.size());
    diagram_matches = diagram_matches && in.diagram.num_sites() == static_cast<int>(in.positions.size()) &&
                      in.evaluation.gradient.size() == in.positions.size();
    return Points(in.positions.size(), Vec2(1e-3, 0.0));  // a slow drift: never "converged"
  }
};

class WrongCount final : public control::VelocityLaw {
 public:
  Points velocities(const control::LawInput& in) const override { return Points(in.positions.size() - 1); }
};
class NotFinite final : public control::VelocityLaw {
 public:
  Points velocities(const control::LawInput& in) const override {
    Points v(in.positions.size(), Vec2::Zero());
    v[1].x() = std::numeric_limits<double>::quiet_NaN();
    return v;
  }
};

void expect_same_run(const control::Problem& a, const control::Problem& b, control::Method m) {
  control::IntegratorOptions in = paper_integrator();
  in.method = m;
  in.t_end = 1.0;
  Recording ra, rb;
  const auto x = control::simulate(a, paper_agents(3, 20), in, {}, ra.observer());
  const auto y = control::simulate(b, paper_agents(3, 20), in, {}, rb.observer());
  EXPECT_EQ(ra.positions, rb.positions);
  EXPECT_EQ(ra.H, rb.H);
  EXPECT_EQ(x.final_positions, y.final_positions);
  EXPECT_EQ(x.steps, y.steps);
  EXPECT_EQ(x.rhs_evaluations, y.rhs_evaluations);
}

TEST(VelocityLaw, HandWrittenBuiltinLawsGiveTheBuiltinTrajectoryBitForBit) {
  for (const auto law : {control::Law::gradient, control::Law::centroid}) {
    for (const auto m : {control::Method::euler, control::Method::rk4, control::Method::dopri5}) {
      SCOPED_TRACE(std::to_string(static_cast<int>(law)) + " " + std::to_string(static_cast<int>(m)));
      control::Problem builtin = paper_problem();
      builtin.controller.law = law;
      builtin.controller.gain = 1.3;
      const HandWritten mine(law, 1.3);
      control::Problem custom = paper_problem();
      custom.law = &mine;
      expect_same_run(builtin, custom, m);
    }
  }
}

TEST(VelocityLaw, BuiltinLawObjectIsTheControllerOptions) {
  control::Problem builtin = paper_problem();
  builtin.controller.law = control::Law::centroid;
  builtin.controller.max_speed = 0.05;
  builtin.controller.separation = control::Separation{0.1, 0.5};
  const control::BuiltinLaw law(builtin.controller);
  control::Problem custom = paper_problem();
  custom.law = &law;
  expect_same_run(builtin, custom, control::Method::rk4);
  control::ControllerOptions bad;
  bad.gain = -1.0;
  EXPECT_THROW(control::BuiltinLaw{bad}, InvalidInput);
}

TEST(VelocityLaw, SeesTheTimeOfEveryStageAndTheModelState) {
  const Spy spy;
  control::Problem p = paper_problem();
  p.law = &spy;
  control::IntegratorOptions in = paper_integrator();
  in.t_end = 0.2;
  p.dynamics.model = control::AgentModel::double_integrator;
  control::simulate(p, paper_agents(3, 10), in);
  // rk4: stages at t, t + h/2, t + h/2, t + h for each of the 4 steps, the initial state's first.
  const std::vector<double> expected{0.0, 0.025, 0.025, 0.05, 0.05, 0.075, 0.075, 0.1, 0.1,
                                     0.125, 0.125, 0.15, 0.15, 0.175, 0.175, 0.2};
  ASSERT_GE(spy.t.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_NEAR(spy.t[i], expected[i], 1e-15) << i;
  for (std::size_t v : spy.agent_velocities) EXPECT_EQ(v, 10u);
  for (std::size_t h : spy.headings) EXPECT_EQ(h, 0u);
  EXPECT_TRUE(spy.diagram_matches);
}

TEST(VelocityLaw, BrokenLawsAndModesAreReported) {
  control::Problem p = paper_problem();
  const WrongCount wrong;
  p.law = &wrong;
  EXPECT_THROW(control::simulate(p, paper_agents(3, 10), paper_integrator()), InvalidInput);
  const NotFinite nan;
  p.law = &nan;
  try {
    control::simulate(p, paper_agents(3, 10), paper_integrator());
    ADD_FAILURE() << "no exception";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("command 1 is not finite"), std::string::npos) << e.what();
  }
  control::SimulationOptions o;
  o.mode = control::Mode::decentralised;
  p.law = &wrong;
  EXPECT_THROW(control::simulate(p, paper_agents(3, 10), paper_integrator(), o), InvalidInput);
}

}  // namespace
}  // namespace hovcov::test
