// SPDX-License-Identifier: GPL-3.0-or-later
// The scenario key `events:` (agents that leave or arrive, issue 23): valid forms give the
// documented values, the library's events (leaves before arrivals, arrivals taking ids n, n+1,
// ...) and scenario.yaml writes them back; every broken form is a ScenarioError at the value's
// line and column that names the event and the agent.
#include <gtest/gtest.h>

#include <string>

#include "hovcov/io/scenario_loader.hpp"
#include "hovcov/io/scenario_yaml.hpp"
#include "hovcov/io/simulation_setup.hpp"
#include "located_error.hpp"

namespace hovcov::io {
namespace {

const std::filesystem::path kFile = "scenarios/events.yaml";

// Four agents at order 1, t_end 10; a square obstacle [0.4, 0.6]^2 in the middle (line 3).
const std::string kHead =
    "region:\n"
    "  polygon: [[0, 0], [1, 0], [1, 1], [0, 1]]\n"
    "  holes: [[[0.4, 0.4], [0.6, 0.4], [0.6, 0.6], [0.4, 0.6]]]\n"
    "order: 1\n"
    "agents:\n"
    "  positions: [[0.2, 0.2], [0.8, 0.2], [0.8, 0.8], [0.2, 0.8]]\n"
    "integrator: {t_end: 10}\n";

Scenario parse(const std::string& yaml) { return parse_scenario(yaml, kFile); }

// A ScenarioError at line:column whose message contains `fragment`.
void expect_error(const std::string& events, int line, int column, const std::string& fragment) {
  test::expect_located_error([&] { (void)parse(kHead + events); }, events, line, column, fragment);
}

TEST(EventsKeys, NoEventsByDefaultAndScenarioYamlAsBefore) {
  const Scenario s = parse(kHead);
  EXPECT_TRUE(s.events.empty());
  EXPECT_TRUE(agent_events(s).empty());
  EXPECT_EQ(scenario_yaml(s).find("\nevents:"), std::string::npos);
}

TEST(EventsKeys, ValuesLibraryEventsAndRoundTrip) {
  const Scenario s = parse(kHead +
                           "events:\n"
                           "  - {t: 0, leave: [3]}\n"
                           "  - {t: 2.5, arrive: [[0.3, 0.7], [0.7, 0.3]]}\n"
                           "  - {t: 4, leave: [0, 5], arrive: [[0.9, 0.9]]}\n");
  ASSERT_EQ(s.events.size(), 3u);
  EXPECT_EQ(s.events[1].t, 2.5);
  EXPECT_EQ(s.events[2].leave, (std::vector<int>{0, 5}));
  EXPECT_EQ(s.events[1].arrive, (Points{Vec2(0.3, 0.7), Vec2(0.7, 0.3)}));
  const std::vector<control::AgentEvent> ev = agent_events(s);
  ASSERT_EQ(ev.size(), 6u);
  using K = control::AgentEvent::Kind;
  EXPECT_TRUE(ev[0].kind == K::leave && ev[0].agent == 3 && ev[0].t == 0.0);
  EXPECT_TRUE(ev[1].kind == K::arrive && ev[1].position == Vec2(0.3, 0.7));  // id 4
  EXPECT_TRUE(ev[2].kind == K::arrive && ev[2].position == Vec2(0.7, 0.3));  // id 5
  EXPECT_TRUE(ev[3].kind == K::leave && ev[3].agent == 0 && ev[3].t == 4.0);
  EXPECT_TRUE(ev[4].kind == K::leave && ev[4].agent == 5);                   // leaves before id 6 arrives
  EXPECT_TRUE(ev[5].kind == K::arrive && ev[5].position == Vec2(0.9, 0.9));  // id 6
  // Every id's first position, as the ids above number them.
  EXPECT_EQ(first_positions(s), (Points{Vec2(0.2, 0.2), Vec2(0.8, 0.2), Vec2(0.8, 0.8), Vec2(0.2, 0.8),
                                        Vec2(0.3, 0.7), Vec2(0.7, 0.3), Vec2(0.9, 0.9)}));
  const Scenario back = parse(scenario_yaml(s));
  ASSERT_EQ(back.events.size(), 3u);
  for (std::size_t e = 0; e < 3; ++e) {
    EXPECT_EQ(back.events[e].t, s.events[e].t);
    EXPECT_EQ(back.events[e].leave, s.events[e].leave);
    EXPECT_EQ(back.events[e].arrive, s.events[e].arrive);
  }
}

TEST(EventsKeys, BrokenEventsAreLocated) {
  // Line 8 is `events:`, the entries start on line 9 (column 5 inside "  - {").
  expect_error("events: {t: 1}\n", 8, 9, "events: must be a list of events");
  expect_error("events:\n  - {t: 1, go: [1]}\n", 9, 12, "events[0].go: unknown key");
  expect_error("events:\n  - {leave: [1]}\n", 9, 5, "events[0].t: required key is missing");
  expect_error("events:\n  - {t: 1}\n", 9, 5, "events[0]: needs leave: [ids] or arrive");
  expect_error("events:\n  - {t: -1, leave: [1]}\n", 9, 9, "events[0].t: must be a time in [0, integrator.t_end = 10]");
  expect_error("events:\n  - {t: 11, leave: [1]}\n", 9, 9, "(got 11)");
  expect_error("events:\n  - {t: .nan, leave: [1]}\n", 9, 9, "events[0].t: must be a finite number");
  expect_error("events:\n  - {t: 2, leave: [1]}\n  - {t: 2, leave: [2]}\n", 10, 9,
               "events[1].t: must be a time after events[0].t = 2");
  expect_error("events:\n  - {t: 1, leave: 1}\n", 9, 19, "events[0].leave: must be a list of agent ids");
  expect_error("events:\n  - {t: 1, leave: [-1]}\n", 9, 20, "events[0].leave[0]: must be an agent id");
  expect_error("events:\n  - {t: 1, leave: [0.5]}\n", 9, 20, "must be an agent id (an integer >= 0)");
  expect_error("events:\n  - {t: 1, leave: [4]}\n", 9, 20, "events[0].leave[0]: agent 4 does not exist at t = 1");
  expect_error("events:\n  - {t: 1, leave: [2, 2]}\n", 9, 23, "events[0].leave[1]: agent 2 has already left (events[0])");
  expect_error("events:\n  - {t: 1, leave: [2]}\n  - {t: 3, leave: [1, 2]}\n", 10, 23,
               "events[1].leave[1]: agent 2 has already left (events[0])");
  // An arrival's id exists from its event on (4 here), not before.
  expect_error("events:\n  - {t: 1, leave: [4], arrive: [[0.3, 0.3]]}\n", 9, 20, "agent 4 does not exist");
  expect_error("events:\n  - {t: 1, arrive: [[1.5, 0.3]]}\n", 9, 21, "events[0].arrive[0]: the arrival lies outside the region");
  expect_error("events:\n  - {t: 1, arrive: [[0.5, 0.5]]}\n", 9, 21, "the arrival lies inside an obstacle");
  expect_error("events:\n  - {t: 1, arrive: [0.5]}\n", 9, 21, "events[0].arrive[0]: must be a point");
  // Order 1 needs 2 agents.
  expect_error("events:\n  - {t: 1, leave: [0, 1, 2]}\n", 9, 5, "events[0]: leaves 1 agents at t = 1, order 1 needs at least 2");
}

TEST(EventsKeys, OverridesReplaceTheEvents) {
  const Scenario s = parse_scenario(kHead + "events:\n  - {t: 1, leave: [0]}\n", kFile,
                                    {Override{"events", "[{t: 2, leave: [1, 2]}]", "--set events=..."}});
  ASSERT_EQ(s.events.size(), 1u);
  EXPECT_EQ(s.events[0].leave, (std::vector<int>{1, 2}));
  try {
    (void)parse_scenario(kHead, kFile, {Override{"events", "[{t: 2, leave: [9]}]", "--set events=X"}});
    ADD_FAILURE() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("--set events=X"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hovcov::io
