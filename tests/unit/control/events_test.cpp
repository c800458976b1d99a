// SPDX-License-Identifier: GPL-3.0-or-later
// simulate_with_events: agents that leave or arrive at given times. The stretch after an event
// is the run of the new team from the event's state (an independent simulate as the oracle), the
// observer is told who is present, H at the event is that of a fresh diagram of the survivors,
// broken events are reported; and why one covers with k > 1: after a third of the agents fail,
// the survivors of an order-2 team lose less of their coverage (relative rise of the
// nearest-survivor cost) than those of an order-1 team.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "control_test_helpers.hpp"
#include "hovcov/control/events.hpp"
#include "hovcov/error.hpp"

namespace hovcov::test {
namespace {

using control::AgentEvent;

struct Seen {
  std::vector<double> t, H;
  std::vector<Points> positions;
  std::vector<std::vector<int>> present;
};

control::EventRunResult run(const control::Problem& p, const Points& start, const control::IntegratorOptions& in,
                            std::vector<AgentEvent> events, Seen& seen) {
  return control::simulate_with_events(p, start, in, {}, std::move(events),
                                       [&](const control::StepState& s, const std::vector<int>& present) {
                                         seen.t.push_back(s.t);
                                         seen.H.push_back(s.H);
                                         seen.positions.push_back(s.positions);
                                         seen.present.push_back(present);
                                         return true;
                                       });
}

TEST(Events, LeaveAndArriveGiveTheNewTeamsRunAndSayWhoIsPresent) {
  const control::Problem p = paper_problem();
  control::IntegratorOptions in = paper_integrator();
  in.t_end = 1.5;
  const Points start = paper_agents(8, 10);
  Seen seen;
  const auto r = run(p, start, in,
                     {{1.0, AgentEvent::Kind::arrive, 0, Vec2(0.5, 0.5)}, {0.5, AgentEvent::Kind::leave, 3, {}}}, seen);
  EXPECT_EQ(r.events_applied, 2);
  ASSERT_EQ(seen.t.size(), 31u);  // steps 0..30, each seen once
  for (std::size_t s = 1; s < seen.t.size(); ++s) EXPECT_GT(seen.t[s], seen.t[s - 1]);
  std::size_t leave = 0, arrive = 0;
  for (std::size_t s = 0; s < seen.t.size(); ++s) {
    const auto& ids = seen.present[s];
    ASSERT_EQ(ids.size(), seen.positions[s].size());
    if (seen.t[s] < 0.5 - 1e-12) {
      EXPECT_EQ(ids.size(), 10u);
    } else if (seen.t[s] < 1.0 - 1e-12) {
      EXPECT_EQ(ids.size(), 9u);
      EXPECT_EQ(std::count(ids.begin(), ids.end(), 3), 0);
      if (leave == 0) leave = s;
    } else {
      ASSERT_EQ(ids.size(), 10u);
      EXPECT_EQ(ids.back(), 10);  // the next unused id
      if (arrive == 0) arrive = s;
    }
  }
  ASSERT_EQ(leave, 10u);
  ASSERT_EQ(arrive, 20u);
  EXPECT_EQ(seen.positions[arrive].back(), Vec2(0.5, 0.5));  // appears where it was told
  // At the leave: the survivors are where the team was, H is a fresh diagram's.
  EXPECT_EQ(seen.positions[leave].size(), 9u);
  const double fresh = coverage::evaluate(OrderKDiagram(seen.positions[leave], p.region, p.order),
                                          *p.density, *p.cost).H;
  EXPECT_EQ(seen.H[leave], fresh);
  // After the leave, until the arrival, the run is the 9 agents' own run from that state.
  control::IntegratorOptions nine = in;
  nine.t_end = 0.5;
  Recording alone;
  control::simulate(p, seen.positions[leave], nine, {}, alone.observer());
  ASSERT_EQ(alone.positions.size(), 11u);
  for (std::size_t s = 0; s < 10; ++s) EXPECT_EQ(alone.positions[s], seen.positions[leave + s]) << s;
  EXPECT_EQ(r.present.size(), 10u);
  EXPECT_EQ(r.result.final_positions.size(), 10u);
}

TEST(Events, ARunAtRestWaitsForTheNextEvent) {
  control::Problem p = paper_problem();
  p.controller.gain = 20.0;
  control::IntegratorOptions in = paper_integrator();
  in.method = control::Method::euler;
  in.dt = 0.02;
  in.t_end = 30.0;
  in.tolerance = 1e-4;
  Seen seen;
  const auto r = run(p, paper_agents(2, 6), in, {{25.0, AgentEvent::Kind::leave, 0, {}}}, seen);
  EXPECT_EQ(r.events_applied, 1);
  ASSERT_GE(seen.t.size(), 2u);
  EXPECT_EQ(r.present, (std::vector<int>{1, 2, 3, 4, 5}));
  // The step after the rest is at t = 25 exactly (the dt grid), with 5 agents.
  const auto at = std::find_if(seen.t.begin(), seen.t.end(), [](double t) { return t >= 25.0; });
  ASSERT_NE(at, seen.t.end());
  EXPECT_NEAR(*at, 25.0, 1e-9);
  EXPECT_EQ(seen.present[static_cast<std::size_t>(at - seen.t.begin())].size(), 5u);
}

// A run resumed from any state its observer saw (before, at and after the events) is the
// uninterrupted run bit for bit: the same later steps, positions, H and ids.
TEST(Events, ResumeFromAnySeenStateRepeatsTheRun) {
  const control::Problem p = paper_problem();
  control::IntegratorOptions in = paper_integrator();
  in.t_end = 1.0;
  const Points start = paper_agents(8, 8);
  const std::vector<AgentEvent> events{{0.3, AgentEvent::Kind::leave, 2, {}},
                                       {0.6, AgentEvent::Kind::arrive, 0, Vec2(0.4, 0.6)},
                                       {0.6, AgentEvent::Kind::leave, 5, {}}};
  std::vector<control::RunState> states;
  Seen whole;
  control::simulate_with_events(p, start, in, {}, events, [&](const control::StepState& s, const std::vector<int>& ids) {
    states.push_back(*s.state);
    whole.t.push_back(s.t);
    whole.H.push_back(s.H);
    whole.positions.push_back(s.positions);
    whole.present.push_back(ids);
    return true;
  });
  ASSERT_EQ(states.size(), 21u);
  for (const std::size_t at : {std::size_t{3}, std::size_t{6}, std::size_t{7}, std::size_t{12}, std::size_t{19}}) {
    control::SimulationOptions o;
    o.resume = &states[at];
    std::size_t s = at;
    control::simulate_with_events(p, start, in, o, events, [&](const control::StepState& st, const std::vector<int>& ids) {
      EXPECT_EQ(st.t, whole.t[s]);
      EXPECT_EQ(st.H, whole.H[s]);
      EXPECT_EQ(st.positions, whole.positions[s]);
      EXPECT_EQ(ids, whole.present[s]);
      ++s;
      return true;
    });
    EXPECT_EQ(s, whole.t.size()) << "resumed at step " << at;
  }
  control::RunState wrong = states[12];
  wrong.positions.pop_back();
  control::SimulationOptions o;
  o.resume = &wrong;
  EXPECT_THROW(control::simulate_with_events(p, start, in, o, events), InvalidInput);
}

TEST(Events, BrokenEventsAreReported) {
  const control::Problem p = paper_problem();
  control::IntegratorOptions in = paper_integrator();
  in.t_end = 0.5;
  const Points start = paper_agents(8, 4);
  EXPECT_THROW(control::simulate_with_events(p, start, in, {}, {{0.1, AgentEvent::Kind::leave, 7, {}}}), InvalidInput);
  EXPECT_THROW(control::simulate_with_events(p, start, in, {}, {{0.1, AgentEvent::Kind::leave, 1, {}},
                                                                {0.2, AgentEvent::Kind::leave, 1, {}}}),
               InvalidInput);  // already gone
  EXPECT_THROW(control::simulate_with_events(p, start, in, {}, {{0.1, AgentEvent::Kind::arrive, 0, Vec2(2, 2)}}),
               InvalidInput);
  EXPECT_THROW(control::simulate_with_events(p, start, in, {}, {{std::nan(""), AgentEvent::Kind::leave, 0, {}}}),
               InvalidInput);
  // Order 2 needs 3 agents: two leaving of four is too many.
  EXPECT_THROW(control::simulate_with_events(p, start, in, {}, {{0.1, AgentEvent::Kind::leave, 0, {}},
                                                                {0.1, AgentEvent::Kind::leave, 1, {}}}),
               InvalidInput);
}

// Order-1 cost (mean squared distance to the nearest agent) of positions.
double nearest_cost(const Points& p) {
  return coverage::evaluate(OrderKDiagram(p, control_unit_square(), 1), uniform_phi(), sum_sq_cost()).H;
}

TEST(Events, OrderTwoKeepsTheSurvivorsCoverageWhenAThirdFail) {
  // 18 agents settle at order k; at t = 15 every third agent (6) fails. Compared: the cost of the
  // survivors' coverage measured the same way for both (the order-1 cost: every point to its
  // nearest survivor) just after the failure, relative to the team's before it.
  double rise[3] = {0, 0, 0};
  for (int k : {1, 2}) {
    control::Problem p = paper_problem(k);
    p.controller.gain = 5.0;
    control::IntegratorOptions in = paper_integrator();
    in.dt = 0.1;
    in.t_end = 15.0;
    std::vector<AgentEvent> fail;
    for (int id = 0; id < 18; id += 3) fail.push_back({15.0, AgentEvent::Kind::leave, id, {}});
    Seen seen;
    run(p, paper_agents(6, 18), in, fail, seen);
    ASSERT_GE(seen.t.size(), 3u);
    const Points& before = seen.positions[seen.positions.size() - 2];
    const Points& after = seen.positions.back();
    ASSERT_EQ(after.size(), 12u);
    rise[k] = nearest_cost(after) / nearest_cost(before);
    std::printf("order %d: H_%d before %.6f after %.6f; nearest-agent cost %.6f -> %.6f (x%.3f)\n", k, k,
                seen.H[seen.H.size() - 2], seen.H.back(), nearest_cost(before), nearest_cost(after), rise[k]);
  }
  EXPECT_LT(rise[2], rise[1]);
}

}  // namespace
}  // namespace hovcov::test
