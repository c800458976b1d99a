// SPDX-License-Identifier: GPL-3.0-or-later
// Tests of hovcov/io/scenario_loader.hpp: every key form, the defaults, and broken input with the
// exact line:column and key of the message.
#include "hovcov/io/scenario_loader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "located_error.hpp"

namespace hovcov::io {
namespace {

const std::filesystem::path kFile = "scenarios/test.yaml";

Scenario parse(const std::string& yaml) { return parse_scenario(yaml, kFile); }

// Parses `yaml`, expects a ScenarioError at line:column whose message contains `fragment`.
void expect_error(const std::string& yaml, int line, int column, const std::string& fragment) {
  const auto e = test::expect_located_error([&] { (void)parse(yaml); }, yaml, line, column, fragment);
  if (!e) return;
  EXPECT_EQ(e->file(), kFile.string());
  const std::string prefix = kFile.string() + ":" + std::to_string(line) + ":" + std::to_string(column) + ": ";
  EXPECT_EQ(std::string(e->what()).rfind(prefix, 0), 0u) << e->what();
}

const std::string kMinimal =
    "region:\n"
    "  polygon: [[0, 0], [1, 0], [1, 1], [0, 1]]\n"
    "order: 1\n"
    "agents:\n"
    "  positions: [[0.25, 0.25], [0.75, 0.5], [0.5, 0.75]]\n";

// ---- valid input ------------------------------------------------------------------------------

TEST(ScenarioLoader, MinimalScenarioGetsDocumentedDefaults) {
  const Scenario s = parse(kMinimal);
  EXPECT_EQ(s.source, kFile);
  ASSERT_EQ(s.region.size(), 4u);
  EXPECT_EQ(s.order, 1);
  EXPECT_EQ(s.agents.source, AgentSource::positions);
  ASSERT_EQ(s.num_agents(), 3);
  EXPECT_EQ(s.agents.positions[1], Vec2(0.75, 0.5));

  EXPECT_EQ(s.density.type, DensityType::uniform);
  EXPECT_TRUE(s.density.components.empty());
  EXPECT_TRUE(s.density.file.empty());
  EXPECT_EQ(s.density.bounds_min, Vec2(0, 0));  // the region's bounding box
  EXPECT_EQ(s.density.bounds_max, Vec2(1, 1));

  EXPECT_EQ(s.cost.type, CostType::sum_sq);
  EXPECT_EQ(s.cost.p, 4.0);
  EXPECT_EQ(s.cost.K, 1.0e-3);
  EXPECT_EQ(s.cost.pfa, 1.0e-4);

  EXPECT_EQ(s.controller.type, ControllerType::gradient);
  EXPECT_EQ(s.controller.gain, 1.0);
  EXPECT_FALSE(s.controller.max_speed.has_value());
  EXPECT_FALSE(s.controller.separation.has_value());

  EXPECT_EQ(s.integrator.method, IntegratorMethod::rk4);
  EXPECT_EQ(s.integrator.dt, 0.05);
  EXPECT_EQ(s.integrator.t_end, 50.0);
  EXPECT_EQ(s.integrator.tolerance, 1.0e-8);

  EXPECT_EQ(s.output.dir, std::filesystem::path("out/test"));
  EXPECT_EQ(s.output.every, 1);
  EXPECT_TRUE(s.output.png);
  EXPECT_FALSE(s.output.frames);
}

TEST(ScenarioLoader, RegionIsStoredCounterClockwiseWhateverTheInputOrientation) {
  const Scenario s = parse(
      "region: {polygon: [[0, 0], [0, 2], [3, 2], [3, 0]]}\n"  // clockwise
      "order: 1\n"
      "agents: {positions: [[1, 1], [2, 1]]}\n");
  const AreaCentroid ac = polygon_area_centroid(s.region);
  EXPECT_DOUBLE_EQ(ac.area, 6.0);
  EXPECT_EQ(s.region_polygon().vertices().size(), 4u);
  EXPECT_EQ(s.density.bounds_max, Vec2(3, 2));
}

TEST(ScenarioLoader, FullScenarioWithEveryKey) {
  const Scenario s = parse(
      "region:\n"
      "  polygon: [[0, 0], [2, 0], [2, 1], [0, 1]]\n"
      "order: 2\n"
      "agents:\n"
      "  positions:\n"
      "    - [0.1, 0.2]\n"
      "    - [0.5, 0.5]\n"
      "    - [1.5, 0.5]\n"
      "density:\n"
      "  type: gaussian_mixture\n"
      "  components:\n"
      "    - {weight: 2.5, mean: [0.3, 0.6], cov: [[0.05, 0.01], [0.01, 0.08]]}\n"
      "    - {mean: [1, 0.5], cov: [[1, 0], [0, 1]]}\n"
      "cost:\n"
      "  type: pnorm\n"
      "  p: 3\n"
      "controller:\n"
      "  type: centroid\n"
      "  gain: 0.5\n"
      "  max_speed: 0.25\n"
      "  separation: {radius: 0.1, gain: 2}\n"
      "  mode: decentralised\n"
      "  neighbours: paper\n"
      "integrator:\n"
      "  method: dopri5\n"
      "  dt: 0.01\n"
      "  t_end: 10\n"
      "  tolerance: 1.0e-6\n"
      "  stall: {window: 25, rel_change: 1.0e-9}\n"
      "quadrature:\n"
      "  tolerance: 1.0e-8\n"
      "output:\n"
      "  dir: results/run1\n"
      "  every: 5\n"
      "  png: false\n"
      "  frames: true\n"
      "  checkpoint: {every: 50, seconds: 2.5}\n");
  EXPECT_EQ(s.order, 2);
  EXPECT_EQ(s.num_agents(), 3);
  EXPECT_EQ(s.density.type, DensityType::gaussian_mixture);
  ASSERT_EQ(s.density.components.size(), 2u);
  EXPECT_EQ(s.density.components[0].weight, 2.5);
  EXPECT_EQ(s.density.components[0].mean, Vec2(0.3, 0.6));
  EXPECT_EQ(s.density.components[0].cov(0, 1), 0.01);
  EXPECT_EQ(s.density.components[0].cov(1, 1), 0.08);
  EXPECT_EQ(s.density.components[1].weight, 1.0);  // default weight
  EXPECT_EQ(s.cost.type, CostType::pnorm);
  EXPECT_EQ(s.cost.p, 3.0);
  EXPECT_EQ(s.controller.type, ControllerType::centroid);
  EXPECT_EQ(s.controller.gain, 0.5);
  ASSERT_TRUE(s.controller.max_speed.has_value());
  EXPECT_EQ(*s.controller.max_speed, 0.25);
  ASSERT_TRUE(s.controller.separation.has_value());
  EXPECT_EQ(s.controller.separation->radius, 0.1);
  EXPECT_EQ(s.controller.separation->gain, 2.0);
  EXPECT_EQ(s.integrator.method, IntegratorMethod::dopri5);
  EXPECT_EQ(s.integrator.dt, 0.01);
  EXPECT_EQ(s.integrator.t_end, 10.0);
  EXPECT_EQ(s.integrator.tolerance, 1.0e-6);
  EXPECT_EQ(s.output.dir, std::filesystem::path("results/run1"));
  EXPECT_EQ(s.output.every, 5);
  EXPECT_FALSE(s.output.png);
  EXPECT_TRUE(s.output.frames);
  EXPECT_EQ(s.controller.mode, ControlMode::decentralised);
  EXPECT_EQ(s.controller.neighbours, NeighbourSet::paper);
  EXPECT_EQ(s.integrator.stall_window, 25);
  EXPECT_EQ(s.integrator.stall_rel_change, 1.0e-9);
  EXPECT_EQ(s.quadrature.tolerance, 1.0e-8);
  EXPECT_EQ(s.output.checkpoint_every, 50);
  EXPECT_EQ(s.output.checkpoint_seconds, 2.5);
}

TEST(ScenarioErrors, KeysTheChosenTypeDoesNotUse) {
  const std::string head = "region: {polygon: [[0, 0], [1, 0], [1, 1], [0, 1]]}\norder: 1\n"
                           "agents: {positions: [[0.1, 0.2], [0.7, 0.6]]}\n";
  expect_error(head + "density: {type: gaussian_mixture, components: [{mean: [0, 0], cov: [[1, 0], [0, 1]]}],"
                      " bounds: [[0, 0], [1, 1]]}\n", 4, 96,
               "density.bounds: only density.type raster uses bounds (density.type is gaussian_mixture)");
  expect_error(head + "cost: {type: max, p: 3}\n", 4, 22, "cost.p: only cost.type pnorm uses p (cost.type is max)");
  expect_error(head + "cost: {K: 1}\n", 4, 11,
               "cost.K: only cost.type bistatic_radar uses K (cost.type is sum_sq, the default)");
  expect_error(head + "controller: {mode: centralised, neighbours: two_hop}\n", 4, 45,
               "controller.neighbours: only controller.mode decentralised uses neighbours (controller.mode is centralised)");
}

TEST(ScenarioLoader, SeparationDefaults) {
  const Scenario s = parse(kMinimal + "controller: {separation: {}}\n");
  ASSERT_TRUE(s.controller.separation.has_value());
  EXPECT_EQ(s.controller.separation->radius, 0.05);
  EXPECT_EQ(s.controller.separation->gain, 1.0);
}

TEST(ScenarioLoader, RandomAgentsAreReproducibleAndInside) {
  const std::string yaml =
      "region: {polygon: [[0, 0], [4, 0], [0, 3]]}\n"
      "order: 3\n"
      "agents:\n"
      "  random: {count: 40, seed: 7}\n";
  const Scenario a = parse(yaml);
  const Scenario b = parse(yaml);
  EXPECT_EQ(a.agents.source, AgentSource::random);
  EXPECT_EQ(a.agents.count, 40u);
  EXPECT_EQ(a.agents.seed, 7u);
  ASSERT_EQ(a.num_agents(), 40);
  EXPECT_EQ(a.agents.positions, b.agents.positions);
  const ConvexPolygon region = a.region_polygon();
  for (const Vec2& p : a.agents.positions) EXPECT_TRUE(region.contains(p)) << p.transpose();
  const Scenario c = parse_scenario(
      "region: {polygon: [[0, 0], [4, 0], [0, 3]]}\norder: 3\nagents: {random: {count: 40, seed: 8}}\n",
      kFile);
  EXPECT_NE(a.agents.positions, c.agents.positions);
}

TEST(ScenarioLoader, EveryCostAndIntegratorAndDensityName) {
  for (const char* cost : {"sum_sq", "sum", "pnorm", "max"}) {
    EXPECT_EQ(to_string(parse(kMinimal + "cost: {type: " + cost + "}\n").cost.type), cost);
  }
  const Scenario radar = parse(
      "region: {polygon: [[0, 0], [1, 0], [1, 1], [0, 1]]}\norder: 2\n"
      "agents: {positions: [[0.2, 0.2], [0.8, 0.2], [0.5, 0.8]]}\n"
      "cost: {type: bistatic_radar, K: 2.0e-3, pfa: 1.0e-6}\n");
  EXPECT_EQ(radar.cost.type, CostType::bistatic_radar);
  EXPECT_EQ(radar.cost.K, 2.0e-3);
  EXPECT_EQ(radar.cost.pfa, 1.0e-6);
  for (const char* method : {"euler", "rk4", "dopri5"}) {
    EXPECT_EQ(to_string(parse(kMinimal + "integrator: {method: " + method + "}\n").integrator.method),
              method);
  }
  EXPECT_EQ(parse(kMinimal + "density: {type: uniform}\n").density.type, DensityType::uniform);
}

TEST(ScenarioLoader, RasterFileIsRelativeToTheScenarioFile) {
  const Scenario s = parse(kMinimal +
                           "density:\n"
                           "  type: raster\n"
                           "  file: ../densities/act_population.pgm\n"
                           "  bounds: [[0, 0], [1, 1]]\n");
  EXPECT_EQ(s.density.type, DensityType::raster);
  EXPECT_EQ(s.density.file, std::filesystem::path("densities/act_population.pgm"));
  const Scenario abs = parse(kMinimal + "density: {type: raster, file: /data/x.pgm}\n");
  EXPECT_EQ(abs.density.file, std::filesystem::path("/data/x.pgm"));
}

TEST(ScenarioLoader, NumberForms) {
  const Scenario s = parse(kMinimal + "integrator: {dt: 5e-2, t_end: +12, tolerance: 1.0E-10}\n");
  EXPECT_EQ(s.integrator.dt, 0.05);
  EXPECT_EQ(s.integrator.t_end, 12.0);
  EXPECT_EQ(s.integrator.tolerance, 1e-10);
  // Coincident agents are legal; agents on the boundary are inside.
  const Scenario t = parse(
      "region: {polygon: [[0, 0], [1, 0], [1, 1], [0, 1]]}\norder: 1\n"
      "agents: {positions: [[0, 0], [0, 0], [1, 0.5]]}\n");
  EXPECT_EQ(t.num_agents(), 3);
}

TEST(ScenarioLoader, LoadsAFileAndReportsItsName) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("hovcov_io_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / "good.yaml";
  std::ofstream(file) << kMinimal << "density: {type: raster, file: img.pgm}\n";
  const Scenario s = load_scenario(file);
  EXPECT_EQ(s.source, file);
  EXPECT_EQ(s.density.file, dir / "img.pgm");
  EXPECT_EQ(s.output.dir, std::filesystem::path("out/good"));

  const std::filesystem::path bad = dir / "bad.yaml";
  std::ofstream(bad) << "order: [\n";
  try {
    load_scenario(bad);
    ADD_FAILURE() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.file(), bad.string());
  }
  std::filesystem::remove_all(dir);
}

TEST(ScenarioLoader, UnreadableFilesAreIoErrors) {
  EXPECT_THROW(load_scenario("/nonexistent/hovcov/scenario.yaml"), IoError);
  EXPECT_THROW(load_scenario(std::filesystem::temp_directory_path()), IoError);  // a directory
  try {
    load_scenario("/nonexistent/hovcov/scenario.yaml");
  } catch (const IoError& e) {
    EXPECT_EQ(e.path(), "/nonexistent/hovcov/scenario.yaml");
    EXPECT_NE(std::string(e.what()).find("No such file"), std::string::npos) << e.what();
  }
}

// ---- broken input -----------------------------------------------------------------------------

TEST(ScenarioErrors, EmptyFile) {
  expect_error("", 1, 1, "empty scenario");
  expect_error("# only a comment\n", 1, 1, "empty scenario");
}

TEST(ScenarioErrors, NotAMapping) { expect_error("- 1\n- 2\n", 1, 1, "must be a mapping"); }

TEST(ScenarioErrors, BadYamlSyntax) {
  expect_error("region:\n  polygon: [[0, 0], [1, 0]\norder: 1\n", 3, 1, "invalid YAML");  // where the parser notices
  expect_error("order: 1\n  agents: 2\n", 2, 9, "invalid YAML");
}

TEST(ScenarioErrors, TwoDocuments) { expect_error(kMinimal + "---\norder: 2\n", 7, 1, "one YAML document"); }

TEST(ScenarioErrors, UnknownTopLevelKeyWithSuggestion) {
  expect_error(kMinimal + "integrater: {dt: 0.1}\n", 6, 1, "integrater: unknown key (did you mean 'integrator'?)");
}

TEST(ScenarioErrors, UnknownNestedKeyWithSuggestion) {
  expect_error(kMinimal + "controller:\n  type: gradient\n  max_sped: 1\n", 8, 3,
               "controller.max_sped: unknown key (did you mean 'max_speed'?)");
}

TEST(ScenarioErrors, UnknownKeyWithoutNearName) {
  expect_error(kMinimal + "zzzzzzzzzz: 1\n", 6, 1, "zzzzzzzzzz: unknown key (valid keys here: region");
}

TEST(ScenarioErrors, UnknownEnumValueWithSuggestion) {
  expect_error(kMinimal + "cost: {type: sum_sqr}\n", 6, 14, "cost.type: unknown value 'sum_sqr' (did you mean 'sum_sq'?)");
  expect_error(kMinimal + "integrator: {method: leapfrog}\n", 6, 22,
               "integrator.method: unknown value 'leapfrog' (expected one of euler, rk4, dopri5)");
}

TEST(ScenarioErrors, MissingRequiredKeys) {
  expect_error("order: 1\nagents: {positions: [[0, 0], [1, 1]]}\n", 1, 1, "region: required key is missing");
  expect_error("region: {polygon: [[0, 0], [1, 0], [1, 1]]}\nagents: {positions: [[0.5, 0.2], [0.9, 0.5]]}\n",
               1, 1, "order: required key is missing");
  expect_error("region: {polygon: [[0, 0], [1, 0], [1, 1]]}\norder: 1\n", 1, 1, "agents: required key is missing");
  expect_error("region:\n  polygn: [[0, 0]]\n", 2, 3, "region.polygn: unknown key (did you mean 'polygon'?)");
  expect_error("region: {}\norder: 1\n", 1, 9, "region.polygon: required key is missing");
  expect_error(
      "region: {polygon: [[0, 0], [1, 0], [1, 1]]}\norder: 1\nagents:\n  random: {count: 3}\n", 4, 11,
      "agents.random.seed: required key is missing");
  expect_error("region: {polygon: [[0, 0], [1, 0], [1, 1]]}\norder: 1\nagents: {}\n", 3, 9,
               "agents: required key is missing: positions or random");
}

TEST(ScenarioErrors, WrongTypes) {
  expect_error(
      "region: {polygon: [[0, 0], [1, 0], [1, 1], [0, 1]]}\norder: two\nagents: {positions: [[0.5, 0.5], [0.2, 0.2]]}\n",
      2, 8, "order: must be an integer in 1..1 (got two)");
  expect_error(kMinimal + "integrator: {dt: fast}\n", 6, 18, "integrator.dt: must be a number (got fast)");
  expect_error(kMinimal + "integrator: {dt: \"0.1\"}\n", 6, 18, "integrator.dt: must be a number (got string \"0.1\")");
  expect_error(kMinimal + "integrator: [1, 2]\n", 6, 13, "integrator: must be a mapping (got a sequence)");
  expect_error(kMinimal + "output: {png: maybe}\n", 6, 15, "output.png: must be true or false (got maybe)");
  expect_error(kMinimal + "output: {every: 2.5}\n", 6, 17, "output.every: must be an integer >= 1 (got 2.5)");
  expect_error(
      "region: {polygon: [[0, 0], [1, 0], [1, 1], [0, 1]]}\norder: 1\nagents:\n  positions: [[0.5, 0.5], [0.2, 0.2, 0.3]]\n",
      4, 27, "agents.positions[1]: must be a point [x, y] (got a sequence)");
  expect_error("region: {polygon: [[0, 0], [1, 0], [1, 1], [0, 1]]}\norder: 1\nagents: {positions: 5}\n", 3, 21,
               "agents.positions: must be a list of points");
}

TEST(ScenarioErrors, NullValueReportedAtItsKey) {
  expect_error(kMinimal + "integrator:\n  dt:\n  t_end: 3\n", 7, 3, "integrator.dt: must be a number (got null)");
}

TEST(ScenarioErrors, OrderOutOfRange) {
  const std::string head = "region: {polygon: [[0, 0], [1, 0], [1, 1], [0, 1]]}\nagents: {random: {count: 50, seed: 1}}\n";
  expect_error(head + "order: 50\n", 3, 8, "order: must be an integer in 1..49 (got 50)");
  expect_error(head + "order: 0\n", 3, 8, "order: must be an integer in 1..49 (got 0)");
  expect_error(head + "order: -3\n", 3, 8, "order: must be an integer in 1..49 (got -3)");
  expect_error(head + "order: 99999999999999999999999\n", 3, 8, "order: must be an integer in 1..49");
}

TEST(ScenarioErrors, TooFewAgents) {
  expect_error("region: {polygon: [[0, 0], [1, 0], [1, 1], [0, 1]]}\norder: 1\nagents: {positions: [[0.5, 0.5]]}\n",
               3, 21, "agents.positions: need at least 2 agents (got 1)");
  expect_error("region: {polygon: [[0, 0], [1, 0], [1, 1], [0, 1]]}\norder: 1\nagents: {random: {count: 1, seed: 0}}\n",
               3, 26, "agents.random.count: must be an integer in 2..1000000 (got 1)");
  expect_error("region: {polygon: [[0, 0], [1, 0], [1, 1], [0, 1]]}\norder: 1\nagents: {random: {count: 5, seed: -1}}\n",
               3, 35, "agents.random.seed: must be an integer in 0..");
}

TEST(ScenarioErrors, NanAndInfinity) {
  expect_error(kMinimal + "integrator: {dt: .nan}\n", 6, 18, "integrator.dt: must be a finite number (got .nan)");
  expect_error(kMinimal + "controller: {gain: .inf}\n", 6, 20, "controller.gain: must be a finite number (got .inf)");
  expect_error(kMinimal + "controller: {gain: 1e400}\n", 6, 20, "controller.gain: must be a finite number (got 1e400)");
  expect_error(
      "region: {polygon: [[0, 0], [1, 0], [1, 1], [0, 1]]}\norder: 1\nagents:\n  positions: [[0.5, nan], [0.2, 0.2]]\n",
      4, 21, "agents.positions[0][1]: must be a finite number (got nan)");
}

TEST(ScenarioErrors, OutOfRangeValues) {
  expect_error(kMinimal + "integrator: {dt: -0.1}\n", 6, 18, "integrator.dt: must be a positive number (got -0.1)");
  expect_error(kMinimal + "integrator: {t_end: 0}\n", 6, 21, "integrator.t_end: must be a positive number (got 0)");
  expect_error(kMinimal + "cost: {type: pnorm, p: 0.5}\n", 6, 24, "cost.p: must be a number >= 1 (got 0.5)");
  expect_error(kMinimal + "cost: {pfa: 1}\n", 6, 13, "cost.pfa: must be a probability in (0, 1) (got 1)");
  expect_error(kMinimal + "cost: {type: bistatic_radar}\n", 6, 14, "cost.type: bistatic_radar needs order 2 (got order 1)");
  expect_error(kMinimal + "controller: {separation: {radius: 0}}\n", 6, 35, "controller.separation.radius: must be a positive number");
}

TEST(ScenarioErrors, DuplicatedKeys) {
  expect_error(kMinimal + "order: 2\n", 6, 1, "order: duplicated key (first given at line 3, column 1)");
  expect_error(kMinimal + "integrator:\n  dt: 0.1\n  dt: 0.2\n", 8, 3,
               "integrator.dt: duplicated key (first given at line 7, column 3)");
  expect_error(kMinimal + "controller: {separation: {gain: 1, gain: 2}}\n", 6, 36, "controller.separation.gain: duplicated key");
}

// Issue 20: a simple non-convex polygon is a valid region (a Region, not a ConvexPolygon).
TEST(ScenarioLoader, NonConvexRegionIsARegion) {
  const Scenario s = parse(
      "order: 1\n"
      "region:\n"
      "  polygon: [[0, 0], [2, 0], [1, 0.5], [2, 2], [0, 2]]\n"
      "agents: {positions: [[0.5, 0.5], [0.2, 0.2]]}\n");
  EXPECT_EQ(s.region.size(), 5u);
  EXPECT_FALSE(s.region_shape().is_convex());
  EXPECT_THROW((void)s.region_polygon(), InvalidInput);
}

TEST(ScenarioErrors, SelfIntersectingRegion) {
  // At the vertex where the crossing edge starts (issue 20: errors name the vertex).
  expect_error("region:\n  polygon: [[0, 0], [1, 1], [1, 0], [0, 1]]\norder: 1\nagents: {positions: [[0.5, 0.5], [0.2, 0.2]]}\n",
               2, 29, "region.polygon: not simple");
}

TEST(ScenarioErrors, DegenerateRegion) {
  expect_error("region:\n  polygon: [[0, 0], [1, 1], [2, 2]]\norder: 1\nagents: {positions: [[0.5, 0.5], [1, 1]]}\n",
               2, 13, "region.polygon: ");  // folds back at vertex 0
  expect_error("region:\n  polygon: [[0, 0], [1, 0]]\norder: 1\nagents: {positions: [[0.5, 0], [1, 0]]}\n",
               2, 12, "region.polygon: ");
  expect_error("region:\n  polygon: [[0, 0], [1e200, 0], [0, 1]]\n", 2, 21, "region.polygon[1]: coordinates must be smaller than 1e150");
}

TEST(ScenarioErrors, AgentsOutsideTheRegion) {
  expect_error(
      "region: {polygon: [[0, 0], [1, 0], [1, 1], [0, 1]]}\n"
      "order: 1\n"
      "agents:\n"
      "  positions:\n"
      "    - [0.5, 0.5]\n"
      "    - [1.5, 0.5]\n"
      "    - [0.2, 0.2]\n"
      "    - [-0.1, 0.5]\n",
      6, 7, "agents.positions: agents 1, 3 lie outside the region");
  expect_error(
      "region: {polygon: [[0, 0], [1, 0], [1, 1], [0, 1]]}\norder: 1\nagents: {positions: [[0.5, 0.5], [0.5, 2]]}\n", 3,
      34, "agents.positions: agent 1 lies outside the region");
}

TEST(ScenarioErrors, BothAgentForms) {
  expect_error(
      "region: {polygon: [[0, 0], [1, 0], [1, 1], [0, 1]]}\norder: 1\n"
      "agents:\n  positions: [[0.5, 0.5], [0.2, 0.2]]\n  random: {count: 3, seed: 1}\n",
      5, 11, "agents: give either positions or random, not both");
}

TEST(ScenarioErrors, DensityProblems) {
  expect_error(kMinimal + "density:\n  type: gaussian_mixture\n", 7, 3, "density.components: required key is missing");
  expect_error(kMinimal + "density:\n  type: raster\n", 7, 3, "density.file: required key is missing");
  expect_error(kMinimal + "density:\n  components:\n    - {mean: [0, 0], cov: [[1, 2], [2, 1]]}\n", 8, 27,
               "density.components[0].cov: must be positive definite");
  expect_error(kMinimal + "density:\n  components:\n    - {mean: [0, 0], cov: [[1, 0.1], [0, 1]]}\n", 8, 27,
               "density.components[0].cov: must be symmetric");
  expect_error(kMinimal + "density:\n  components:\n    - {weight: 0, mean: [0, 0], cov: [[1, 0], [0, 1]]}\n", 8, 16,
               "density.components[0].weight: must be a positive number (got 0)");
  expect_error(kMinimal + "density: {bounds: [[1, 0], [0, 1]]}\n", 6, 19, "density.bounds: must be [[xmin, ymin], [xmax, ymax]]");
}

TEST(ScenarioErrors, NonStringKey) { expect_error(kMinimal + "[1, 2]: 3\n", 6, 1, "keys must be names"); }

}  // namespace
}  // namespace hovcov::io
