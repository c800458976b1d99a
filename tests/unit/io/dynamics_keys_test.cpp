// SPDX-License-Identifier: GPL-3.0-or-later
// The scenario keys of issue 23: agents.dynamics, density.components[i].velocity / waypoints,
// controller.type tracking. Valid forms give the documented values (and scenario.yaml writes
// them back); every broken form is a ScenarioError at the key's line that names the key.
#include <gtest/gtest.h>

#include <string>

#include "hovcov/io/scenario_loader.hpp"
#include "hovcov/io/scenario_objects.hpp"
#include "hovcov/io/scenario_yaml.hpp"
#include "hovcov/io/simulation_setup.hpp"
#include "located_error.hpp"

namespace hovcov::io {
namespace {

const std::filesystem::path kFile = "scenarios/dynamics.yaml";

const std::string kHead =
    "region:\n"
    "  polygon: [[0, 0], [1, 0], [1, 1], [0, 1]]\n"
    "order: 1\n"
    "agents:\n"
    "  positions: [[0.25, 0.25], [0.75, 0.5], [0.5, 0.75]]\n";

Scenario parse(const std::string& yaml) { return parse_scenario(yaml, kFile); }

// A ScenarioError on `line` whose message contains `fragment`.
void expect_error(const std::string& yaml, int line, const std::string& fragment) {
  test::expect_located_error([&] { (void)make_density_over_time(parse(yaml)); }, yaml, line, 0, fragment);
}

TEST(DynamicsKeys, DefaultIsTheSingleIntegrator) {
  const Scenario s = parse(kHead);
  EXPECT_EQ(s.agents.dynamics.type, DynamicsType::single_integrator);
  EXPECT_EQ(scenario_yaml(s).find("  dynamics:"), std::string::npos);  // scenario.yaml as before
  EXPECT_EQ(make_problem(s, *make_density(s), *make_cost(s)).dynamics.model, control::AgentModel::single_integrator);
}

TEST(DynamicsKeys, UnicycleAndDoubleIntegratorValuesAndRoundTrip) {
  const Scenario u = parse(kHead + "  dynamics: {type: unicycle, max_speed: 0.2, max_turn_rate: 1.5, lookahead: 0.1, "
                                   "headings: [0, 1, -2]}\n");
  EXPECT_EQ(u.agents.dynamics.type, DynamicsType::unicycle);
  EXPECT_EQ(*u.agents.dynamics.max_speed, 0.2);
  EXPECT_EQ(*u.agents.dynamics.max_turn_rate, 1.5);
  EXPECT_EQ(u.agents.dynamics.lookahead, 0.1);
  EXPECT_EQ(u.agents.dynamics.headings, (std::vector<double>{0, 1, -2}));
  const control::AgentDynamics ud = agent_dynamics(u.agents.dynamics);
  EXPECT_EQ(ud.model, control::AgentModel::unicycle);
  EXPECT_EQ(ud.max_speed, 0.2);
  const Scenario back = parse(scenario_yaml(u));
  EXPECT_EQ(back.agents.dynamics.headings, u.agents.dynamics.headings);
  EXPECT_EQ(*back.agents.dynamics.max_turn_rate, 1.5);

  const Scenario d = parse(kHead + "  dynamics: {type: double_integrator, max_accel: 0.3, damping: 0.5, "
                                   "velocities: [[0, 0], [0.1, 0], [0, -0.1]]}\n");
  EXPECT_EQ(*d.agents.dynamics.max_accel, 0.3);
  EXPECT_EQ(d.agents.dynamics.damping, 0.5);
  EXPECT_EQ(d.agents.dynamics.velocities[2], Vec2(0, -0.1));
  const control::AgentDynamics dd = agent_dynamics(d.agents.dynamics);
  EXPECT_EQ(dd.max_turn_rate, std::numeric_limits<double>::infinity());  // none
  const Scenario back2 = parse(scenario_yaml(d));
  EXPECT_EQ(back2.agents.dynamics.velocities, d.agents.dynamics.velocities);
  EXPECT_EQ(*back2.agents.dynamics.max_accel, 0.3);
  // One heading for all.
  EXPECT_EQ(parse(kHead + "  dynamics: {type: unicycle, headings: 0.5}\n").agents.dynamics.headings,
            (std::vector<double>{0.5}));
}

TEST(DynamicsKeys, BrokenInputNamesTheKey) {
  expect_error(kHead + "  dynamics: {type: unicycel}\n", 6, "agents.dynamics.type: unknown value 'unicycel' (did you mean 'unicycle'?)");
  expect_error(kHead + "  dynamics: {type: unicycle, max_speed: 0}\n", 6, "agents.dynamics.max_speed: must be a positive number");
  expect_error(kHead + "  dynamics: {type: unicycle, max_turn_rate: -1}\n", 6, "agents.dynamics.max_turn_rate");
  expect_error(kHead + "  dynamics: {type: unicycle, lookahead: .nan}\n", 6, "agents.dynamics.lookahead");
  expect_error(kHead + "  dynamics: {type: unicycle, headings: [1, 2]}\n", 6, "agents.dynamics.headings: expected one heading per agent (3)");
  expect_error(kHead + "  dynamics: {type: unicycle, headings: north}\n", 6, "agents.dynamics.headings: must be a number");
  expect_error(kHead + "  dynamics: {type: double_integrator, max_accel: x}\n", 6, "agents.dynamics.max_accel: must be a number");
  expect_error(kHead + "  dynamics: {type: double_integrator, damping: -1}\n", 6, "agents.dynamics.damping: must be a number >= 0");
  expect_error(kHead + "  dynamics: {type: double_integrator, velocities: [[0, 0]]}\n", 6, "agents.dynamics.velocities: expected one velocity per agent (3)");
  expect_error(kHead + "  dynamics: {type: double_integrator, velocities: [[0, 0], [1], [0, 0]]}\n", 6, "agents.dynamics.velocities[1]");
  expect_error(kHead + "  dynamics: {type: unicycle, damping: 1}\n", 6,
               "agents.dynamics.damping: only agents.dynamics.type double_integrator uses damping (agents.dynamics.type is unicycle)");
  expect_error(kHead + "  dynamics: {max_speed: 1}\n", 6, "only agents.dynamics.type unicycle uses max_speed (agents.dynamics.type is single_integrator, the default)");
  expect_error(kHead + "  dynamics: {type: unicycle, max_sped: 1}\n", 6, "agents.dynamics.max_sped: unknown key (did you mean 'max_speed'?)");
  expect_error(kHead + "  dynamics: unicycle\n", 6, "agents.dynamics");
}

const std::string kMoving = kHead +
    "density:\n"
    "  type: gaussian_mixture\n"
    "  components:\n";

TEST(MovingDensityKeys, VelocityAndWaypoints) {
  const Scenario s = parse(kMoving +
                           "    - {mean: [0.2, 0.5], cov: [[0.01, 0], [0, 0.01]], velocity: [0.05, 0]}\n"
                           "    - {weight: 2, cov: [[0.02, 0], [0, 0.02]], waypoints: [{t: 0, mean: [0.8, 0.8]}, "
                           "{t: 4, mean: [0.2, 0.2], weight: 0.5}]}\n"
                           "controller: {type: tracking, gain: 2}\n");
  EXPECT_EQ(s.density.components[0].velocity, Vec2(0.05, 0));
  ASSERT_EQ(s.density.components[1].waypoints.size(), 2u);
  EXPECT_EQ(s.density.components[1].mean, Vec2(0.8, 0.8));  // the first waypoint's
  EXPECT_EQ(s.density.components[1].waypoints[0].weight, 2.0);  // the component's weight
  EXPECT_EQ(s.density.components[1].waypoints[1].weight, 0.5);
  EXPECT_EQ(s.controller.type, ControllerType::tracking);
  EXPECT_EQ(simulation_setup(s).controller.law, control::Law::tracking);
  EXPECT_EQ(simulation_setup(parse(scenario_yaml(s))).controller.tracking_terms, 0);
  const Scenario three = parse(kHead + "controller: {type: tracking, tracking_terms: 3}\n");
  EXPECT_EQ(simulation_setup(three).controller.tracking_terms, 3);
  EXPECT_EQ(parse(scenario_yaml(three)).controller.tracking_terms, 3);
  const auto moving = make_density_over_time(s);
  ASSERT_NE(moving, nullptr);
  const auto phi2 = moving->at(2.0);
  const auto& m = static_cast<const MovingGaussianMixture&>(*moving);
  EXPECT_EQ(m.components_at(2.0)[0].mean, Vec2(0.2 + 2.0 * 0.05, 0.5));
  EXPECT_EQ(m.components_at(2.0)[1].mean, Vec2(0.5, 0.5));
  EXPECT_EQ(m.components_at(2.0)[1].weight, 1.25);
  // partition / evaluate use phi at t = 0.
  EXPECT_EQ(make_density(s)->value(Vec2(0.3, 0.4)), moving->at(0.0)->value(Vec2(0.3, 0.4)));
  const Scenario back = parse(scenario_yaml(s));
  EXPECT_EQ(back.density.components[0].velocity, s.density.components[0].velocity);
  EXPECT_EQ(back.density.components[1].waypoints[1].mean, Vec2(0.2, 0.2));
  // A mixture that does not move has no density over time.
  EXPECT_EQ(make_density_over_time(parse(kMoving + "    - {mean: [0.2, 0.5], cov: [[0.01, 0], [0, 0.01]]}\n")), nullptr);
}

TEST(MovingDensityKeys, BrokenInputNamesTheKey) {
  const std::string cov = "cov: [[0.01, 0], [0, 0.01]]";
  expect_error(kMoving + "    - {mean: [0.2, 0.5], " + cov + ", velocity: [1]}\n", 9, "density.components[0].velocity: must be a point");
  expect_error(kMoving + "    - {mean: [0.2, 0.5], " + cov + ", velocity: [.inf, 0]}\n", 9, "density.components[0].velocity[0]: must be a finite number");
  expect_error(kMoving + "    - {mean: [0.2, 0.5], " + cov + ", velocity: [1, 0], waypoints: []}\n", 9,
               "density.components[0].waypoints: give either velocity or waypoints, not both");
  expect_error(kMoving + "    - {" + cov + ", waypoints: [{t: 0, mean: [0, 0]}]}\n", 9,
               "density.components[0].waypoints: needs at least 2 waypoints");
  expect_error(kMoving + "    - {" + cov + ", waypoints: [{t: 1, mean: [0, 0]}, {t: 1, mean: [1, 1]}]}\n", 9,
               "density.components[0].waypoints[1].t: must be a time after the previous waypoint's");
  expect_error(kMoving + "    - {" + cov + ", waypoints: [{t: 0, mean: [0, 0]}, {t: 1, mean: [1, 1], weight: -1}]}\n", 9,
               "density.components[0].waypoints[1].weight: must be a number >= 0");
  expect_error(kMoving + "    - {" + cov + ", waypoints: [{t: 0, mean: [0, 0]}, {t: 1, mean: [1, 1], when: 3}]}\n", 9,
               "density.components[0].waypoints[1].when: unknown key");
  expect_error(kMoving + "    - {" + cov + ", waypoints: [{t: 0}, {t: 1, mean: [1, 1]}]}\n", 9,
               "density.components[0].waypoints[0].mean: required key is missing");
  expect_error(kMoving + "    - {" + cov + ", waypoints: [{t: 0, mean: [0, 0], weight: 0}, {t: 1, mean: [1, 1], weight: 0}]}\n", 9,
               "density.components: ");
  expect_error(kMoving + "    - {" + cov + "}\n", 9, "density.components[0].mean: required key is missing");
  expect_error(kHead + "controller: {type: trackin}\n", 6, "controller.type: unknown value 'trackin' (did you mean 'tracking'?)");
  expect_error(kHead + "controller: {type: tracking, tracking_terms: 9}\n", 6, "controller.tracking_terms: must be an integer in 0..8");
  expect_error(kHead + "controller: {type: tracking, tracking_terms: 1.5}\n", 6, "controller.tracking_terms: must be an integer in 0..8");
  expect_error(kHead + "controller: {type: centroid, tracking_terms: 2}\n", 6,
               "controller.tracking_terms: only controller.type tracking uses tracking_terms (controller.type is centroid)");
  expect_error(kHead + "controller: {type: tracking, mode: decentralised}\n", 6, "controller.type: tracking runs in centralised mode only");
}

}  // namespace
}  // namespace hovcov::io
