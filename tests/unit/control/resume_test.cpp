// SPDX-License-Identifier: GPL-3.0-or-later
// simulate's RunState: a run continued from the state of any step is the uninterrupted run bit
// for bit (every integrator, centralised and decentralised), and the stall rule.
#include <gtest/gtest.h>

#include <vector>

#include "control_test_helpers.hpp"
#include "hovcov/control/simulation.hpp"
#include "hovcov/error.hpp"

namespace hovcov::test {
namespace {

struct Trace {
  std::vector<long> steps;
  std::vector<double> t, H;
  std::vector<Points> positions;
  std::vector<control::RunState> states;
};

control::SimulationResult traced(const control::Problem& problem, const Points& initial,
                                 const control::IntegratorOptions& in, const control::SimulationOptions& o,
                                 Trace& trace) {
  return control::simulate(problem, initial, in, o, [&](const control::StepState& s) {
    trace.steps.push_back(s.step);
    trace.t.push_back(s.t);
    trace.H.push_back(s.H);
    trace.positions.push_back(s.positions);
    trace.states.push_back(*s.state);
    return true;
  });
}

// Resumes from a few steps of the full run and checks every later step and the result.
void expect_resumes_bitwise(const control::Problem& problem, const control::IntegratorOptions& in,
                            control::SimulationOptions o) {
  const Points initial = paper_agents(7, 16);
  Trace full;
  const control::SimulationResult whole = traced(problem, initial, in, o, full);
  ASSERT_GE(full.steps.size(), 6u);
  for (std::size_t from : {std::size_t{1}, full.steps.size() / 2, full.steps.size() - 1}) {
    SCOPED_TRACE("resumed at step " + std::to_string(from));
    const control::RunState state = full.states[from];
    EXPECT_EQ(state.step, full.steps[from]);
    EXPECT_EQ(state.positions, full.positions[from]);
    o.resume = &state;
    Trace rest;
    const control::SimulationResult part = traced(problem, initial, in, o, rest);
    ASSERT_EQ(rest.steps.size(), full.steps.size() - from);
    for (std::size_t s = 0; s < rest.steps.size(); ++s) {
      EXPECT_EQ(rest.steps[s], full.steps[from + s]);
      EXPECT_EQ(rest.t[s], full.t[from + s]);
      EXPECT_EQ(rest.H[s], full.H[from + s]);
      EXPECT_EQ(rest.positions[s], full.positions[from + s]);
    }
    EXPECT_EQ(part.final_positions, whole.final_positions);
    EXPECT_EQ(part.steps, whole.steps);
    EXPECT_EQ(part.t_final, whole.t_final);
    EXPECT_EQ(part.H_initial, whole.H_initial);
    EXPECT_EQ(part.H_final, whole.H_final);
    EXPECT_EQ(part.min_separation, whole.min_separation);
    EXPECT_EQ(part.rejected_steps, whole.rejected_steps);
    EXPECT_EQ(part.stop_reason, whole.stop_reason);
  }
}

control::IntegratorOptions short_run(control::Method m) {
  control::IntegratorOptions in;
  in.method = m;
  in.dt = 0.05;
  in.t_end = 0.6;
  in.tolerance = m == control::Method::dopri5 ? 1e-10 : 1e-12;
  return in;
}

TEST(Resume, EveryIntegratorContinuesBitForBit) {
  control::Problem problem = paper_problem();
  problem.controller.separation = control::Separation{0.1, 0.5};
  for (control::Method m : {control::Method::euler, control::Method::rk4, control::Method::dopri5}) {
    SCOPED_TRACE(static_cast<int>(m));
    expect_resumes_bitwise(problem, short_run(m), {});
  }
}

TEST(Resume, DopriCarriesItsProposedStep) {
  // The first trial step is far too long: dopri5 rejects and shrinks it, so the state's dt is not
  // integrator.dt, and a resume that restarted from dt would take other steps.
  control::IntegratorOptions in = short_run(control::Method::dopri5);
  in.dt = 0.5;
  in.t_end = 2.0;
  expect_resumes_bitwise(paper_problem(), in, {});
}

TEST(Resume, DecentralisedCarriesTheNeighbourSets) {
  control::SimulationOptions o;
  o.mode = control::Mode::decentralised;
  o.neighbours = control::NeighbourRule::paper;
  expect_resumes_bitwise(paper_problem(), short_run(control::Method::rk4), o);
}

TEST(Resume, StallWindowCarriesOver) {
  control::IntegratorOptions in = short_run(control::Method::rk4);
  in.t_end = 20.0;
  in.stall_window = 4;
  in.stall_rel_change = 2e-3;
  expect_resumes_bitwise(paper_problem(), in, {});
}

TEST(Resume, AgentModelsCarryTheirHeadingsAndVelocities) {
  control::Problem unicycles = paper_problem();
  unicycles.dynamics.model = control::AgentModel::unicycle;
  unicycles.dynamics.max_speed = 0.3;
  unicycles.dynamics.initial_headings = {1.0};
  expect_resumes_bitwise(unicycles, short_run(control::Method::rk4), {});
  control::Problem inertia = paper_problem();
  inertia.dynamics.model = control::AgentModel::double_integrator;
  inertia.dynamics.damping = 2.0;
  expect_resumes_bitwise(inertia, short_run(control::Method::dopri5), {});
}

TEST(Resume, RejectsAStateOfAnotherRun) {
  const control::Problem problem = paper_problem();
  const Points initial = paper_agents(7, 16);
  control::RunState state;
  state.step = 3;
  state.dt = 0.05;
  state.positions = paper_agents(7, 15);  // another n
  control::SimulationOptions o;
  o.resume = &state;
  EXPECT_THROW(control::simulate(problem, initial, short_run(control::Method::rk4), o), InvalidInput);
  state.positions = initial;
  state.neighbour_sets.assign(16, {0});  // sets in centralised mode
  EXPECT_THROW(control::simulate(problem, initial, short_run(control::Method::rk4), o), InvalidInput);
  state.neighbour_sets.clear();
  state.dt = 0.0;
  EXPECT_THROW(control::simulate(problem, initial, short_run(control::Method::rk4), o), InvalidInput);
}

TEST(StallRule, StopsWhenHChangesLessThanTheBoundOverTheWindow) {
  // Independent check against the trace of the same run without the rule: the first step s >= w
  // with |H(s - w) - H(s)| <= bound |H(s - w)| is where the rule must stop.
  const control::Problem problem = paper_problem();
  const Points initial = paper_agents(7, 16);
  control::IntegratorOptions in = short_run(control::Method::rk4);
  in.t_end = 20.0;
  Trace free_run;
  traced(problem, initial, in, {}, free_run);
  const long w = 10;
  const double bound = 4e-3;
  long expected = -1;
  for (std::size_t s = static_cast<std::size_t>(w); s < free_run.H.size() && expected < 0; ++s) {
    const double before = free_run.H[s - static_cast<std::size_t>(w)];
    if (std::abs(before - free_run.H[s]) <= bound * std::abs(before)) expected = free_run.steps[s];
  }
  ASSERT_GT(expected, w) << "the trace never stalls: choose a looser bound";
  in.stall_window = w;
  in.stall_rel_change = bound;
  Trace stopped;
  const control::SimulationResult r = traced(problem, initial, in, {}, stopped);
  EXPECT_EQ(r.steps, expected);
  EXPECT_TRUE(r.converged);
  EXPECT_EQ(r.stop_reason, control::StopReason::stall);
  EXPECT_EQ(control::to_string(r.stop_reason), "stall");
  in.stall_rel_change = -1.0;
  EXPECT_THROW(control::simulate(problem, initial, in), InvalidInput);
}

}  // namespace
}  // namespace hovcov::test
