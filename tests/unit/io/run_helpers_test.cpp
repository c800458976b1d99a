// SPDX-License-Identifier: GPL-3.0-or-later
// The io helpers a run uses: the scenario's simulation options, overrides, the scenario written
// back (scenario_yaml), summary.json and the checkpoint document.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "hovcov/error.hpp"
#include "hovcov/io/run_checkpoint.hpp"
#include "hovcov/io/scenario_loader.hpp"
#include "hovcov/io/scenario_objects.hpp"
#include "hovcov/io/scenario_yaml.hpp"
#include "hovcov/io/simulation_setup.hpp"
#include "hovcov/io/summary_json.hpp"

namespace hovcov::io {
namespace {

const std::filesystem::path kFile = "scenarios/test.yaml";
const std::string kHead =
    "region: {polygon: [[0, 0], [2, 0], [2, 1], [0, 1]]}\norder: 2\nagents: {random: {count: 9, seed: 4}}\n";

Scenario parse(const std::string& yaml, const std::vector<Override>& o = {}) {
  return parse_scenario(yaml, kFile, o);
}

TEST(SimulationSetup, EveryKeyReachesTheLibraryOptions) {
  const Scenario s = parse(kHead +
                           "controller: {type: centroid, gain: 2.5, max_speed: 0.3, separation: {radius: 0.2, gain: 0.7},"
                           " mode: decentralised, neighbours: paper}\n"
                           "integrator: {method: dopri5, dt: 0.01, t_end: 7, tolerance: 1.0e-9,"
                           " stall: {window: 30, rel_change: 1.0e-6}}\n"
                           "quadrature: {tolerance: 1.0e-7}\n");
  const SimulationSetup setup = simulation_setup(s);
  EXPECT_EQ(setup.controller.law, control::Law::centroid);
  EXPECT_EQ(setup.controller.gain, 2.5);
  EXPECT_EQ(setup.controller.max_speed, 0.3);
  ASSERT_TRUE(setup.controller.separation);
  EXPECT_EQ(setup.controller.separation->radius, 0.2);
  EXPECT_EQ(setup.controller.separation->gain, 0.7);
  EXPECT_EQ(setup.integrator.method, control::Method::dopri5);
  EXPECT_EQ(setup.integrator.dt, 0.01);
  EXPECT_EQ(setup.integrator.t_end, 7.0);
  EXPECT_EQ(setup.integrator.tolerance, 1e-9);
  EXPECT_EQ(setup.integrator.stall_window, 30);
  EXPECT_EQ(setup.integrator.stall_rel_change, 1e-6);
  EXPECT_EQ(setup.simulation.mode, control::Mode::decentralised);
  EXPECT_EQ(setup.simulation.neighbours, control::NeighbourRule::paper);
  EXPECT_EQ(setup.simulation.evaluate.rel_tol, 1e-7);
  EXPECT_EQ(setup.simulation.threads, 0);
  EXPECT_EQ(setup.simulation.resume, nullptr);
  const auto phi = make_density(s);
  const auto f = make_cost(s);
  const control::Problem p = make_problem(s, *phi, *f);
  EXPECT_EQ(p.order, 2);
  EXPECT_EQ(p.region.area(), 2.0);
  EXPECT_EQ(p.density, phi.get());
  EXPECT_EQ(p.cost, f.get());
  EXPECT_EQ(p.controller.law, control::Law::centroid);
}

TEST(SimulationSetup, DefaultsAreTheLibraryDefaults) {
  const SimulationSetup setup = simulation_setup(parse(kHead));
  const control::IntegratorOptions lib;
  EXPECT_EQ(setup.integrator.method, lib.method);
  EXPECT_EQ(setup.integrator.dt, lib.dt);
  EXPECT_EQ(setup.integrator.t_end, lib.t_end);
  EXPECT_EQ(setup.integrator.tolerance, lib.tolerance);
  EXPECT_EQ(setup.integrator.stall_window, 0);
  EXPECT_EQ(setup.simulation.mode, control::Mode::centralised);
  EXPECT_EQ(setup.simulation.evaluate.rel_tol, coverage::EvaluateOptions{}.rel_tol);
  EXPECT_EQ(setup.controller.law, control::Law::gradient);
  EXPECT_FALSE(setup.controller.max_speed);
  EXPECT_FALSE(setup.controller.separation);
}

TEST(Overrides, EqualTheFileThatSaysTheSame) {
  const std::vector<Override> o = {{"order", "3", "--set order=3"},
                                   {"controller.separation", "{radius: 0.1}", "--set controller.separation=..."},
                                   {"agents.random.seed", "8", "--seed 8"},
                                   {"integrator.t_end", "4", "--set integrator.t_end=4"}};
  const Scenario a = parse(kHead, o);
  const Scenario b = parse("region: {polygon: [[0, 0], [2, 0], [2, 1], [0, 1]]}\norder: 3\n"
                           "agents: {random: {count: 9, seed: 8}}\ncontroller: {separation: {radius: 0.1}}\n"
                           "integrator: {t_end: 4}\n");
  EXPECT_EQ(a.order, b.order);
  EXPECT_EQ(a.agents.positions, b.agents.positions);
  ASSERT_TRUE(a.controller.separation);
  EXPECT_EQ(a.controller.separation->radius, 0.1);
  EXPECT_EQ(a.integrator.t_end, 4.0);
  EXPECT_EQ(a.overrides.size(), 4u);
  // A later override of the same key wins; one inside an override's mapping edits it.
  EXPECT_EQ(parse(kHead, {{"order", "1", "a"}, {"order", "3", "b"}}).order, 3);
  const Scenario c = parse(kHead, {{"controller", "{gain: 2}", "a"}, {"controller.gain", "5", "b"}});
  EXPECT_EQ(c.controller.gain, 5.0);
}

TEST(Overrides, ANumericPartIndexesASequence) {
  const std::string mixture =
      "density: {type: gaussian_mixture, components: [{weight: 1, mean: [0.5, 0.5], cov: [[0.1, 0], [0, 0.1]]},"
      " {weight: 2, mean: [1.5, 0.5], cov: [[0.1, 0], [0, 0.1]]}]}\n";
  const Scenario a = parse(kHead + mixture, {{"density.components.1.weight", "7", "X"},
                                             {"density.components.0.mean.1", "0.25", "Y"},
                                             {"region.polygon.2", "[2, 2]", "Z"}});
  const Scenario b = parse(
      "region: {polygon: [[0, 0], [2, 0], [2, 2], [0, 1]]}\norder: 2\nagents: {random: {count: 9, seed: 4}}\n"
      "density: {type: gaussian_mixture, components: [{weight: 1, mean: [0.5, 0.25], cov: [[0.1, 0], [0, 0.1]]},"
      " {weight: 7, mean: [1.5, 0.5], cov: [[0.1, 0], [0, 0.1]]}]}\n");
  EXPECT_EQ(a.region, b.region);
  ASSERT_EQ(a.density.components.size(), 2u);
  EXPECT_EQ(a.density.components[1].weight, 7.0);
  EXPECT_EQ(a.density.components[0].mean, b.density.components[0].mean);
  EXPECT_EQ(a.agents.positions, b.agents.positions);
}

void expect_override_error(const std::vector<Override>& o, const std::string& origin, const std::string& message) {
  try {
    parse(kHead, o);
    ADD_FAILURE() << "no error for " << origin;
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.file(), origin);
    EXPECT_EQ(e.line(), 0);
    EXPECT_EQ(e.message().rfind(message, 0), 0u) << e.what();
    EXPECT_EQ(std::string(e.what()), origin + ": " + e.message());
  }
}

TEST(Overrides, MistakesAreLocatedAtTheirOrigin) {
  expect_override_error({{"order", "9", "--set order=9"}}, "--set order=9", "order: must be an integer in 1..8 (got 9)");
  expect_override_error({{"cost", "{type: max, p: 3}", "X"}}, "X", "cost.p: only cost.type pnorm uses p (cost.type is max)");
  expect_override_error({{"controller.gian", "1", "X"}}, "X", "controller.gian: unknown key (did you mean 'gain'?)");
  expect_override_error({{"a..b", "1", "X"}}, "X", "the key must be a dotted path");
  expect_override_error({{"order", "[1", "X"}}, "X", "order: invalid YAML value");
  expect_override_error({{"order.k", "1", "X"}}, "X", "order.k: order is not a mapping");
  expect_override_error({{"region.polygon.4", "[1, 1]", "X"}}, "X",
                        "region.polygon.4: region.polygon is a sequence of 4, so '4' is not an index of it");
  expect_override_error({{"region.polygon.x", "1", "X"}}, "X",
                        "region.polygon.x: region.polygon is a sequence of 4, so 'x' is not an index of it");
  expect_override_error({{"region.polygon.0.1.2", "1", "X"}}, "X",
                        "region.polygon.0.1.2: region.polygon.0.1 is not a mapping, so it has no key 2");
  // A mistake in the file is still located in the file, overrides or not.
  try {
    parse(kHead + "controller: {gain: 0}\n", {{"order", "1", "X"}});
    ADD_FAILURE();
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.file(), kFile.string());
    EXPECT_EQ(e.line(), 4);
  }
}

// Fields of a Scenario that scenario_yaml must keep.
void expect_same(const Scenario& a, const Scenario& b) {
  EXPECT_EQ(a.region, b.region);
  EXPECT_EQ(a.order, b.order);
  EXPECT_EQ(a.agents.source, b.agents.source);
  EXPECT_EQ(a.agents.positions, b.agents.positions);
  EXPECT_EQ(a.density.type, b.density.type);
  ASSERT_EQ(a.density.components.size(), b.density.components.size());
  for (std::size_t c = 0; c < a.density.components.size(); ++c) {
    EXPECT_EQ(a.density.components[c].weight, b.density.components[c].weight);
    EXPECT_EQ(a.density.components[c].mean, b.density.components[c].mean);
    EXPECT_EQ(a.density.components[c].cov, b.density.components[c].cov);
  }
  EXPECT_EQ(a.density.bounds_min, b.density.bounds_min);
  EXPECT_EQ(a.density.bounds_max, b.density.bounds_max);
  EXPECT_EQ(a.cost.type, b.cost.type);
  EXPECT_EQ(a.cost.p, b.cost.p);
  EXPECT_EQ(a.cost.K, b.cost.K);
  EXPECT_EQ(a.cost.pfa, b.cost.pfa);
  EXPECT_EQ(a.controller.type, b.controller.type);
  EXPECT_EQ(a.controller.gain, b.controller.gain);
  EXPECT_EQ(a.controller.max_speed, b.controller.max_speed);
  EXPECT_EQ(a.controller.separation.has_value(), b.controller.separation.has_value());
  EXPECT_EQ(a.controller.mode, b.controller.mode);
  EXPECT_EQ(a.controller.neighbours, b.controller.neighbours);
  EXPECT_EQ(a.integrator.method, b.integrator.method);
  EXPECT_EQ(a.integrator.dt, b.integrator.dt);
  EXPECT_EQ(a.integrator.t_end, b.integrator.t_end);
  EXPECT_EQ(a.integrator.tolerance, b.integrator.tolerance);
  EXPECT_EQ(a.integrator.stall_window, b.integrator.stall_window);
  EXPECT_EQ(a.integrator.stall_rel_change, b.integrator.stall_rel_change);
  EXPECT_EQ(a.quadrature.tolerance, b.quadrature.tolerance);
  EXPECT_EQ(a.output.dir, b.output.dir);
  EXPECT_EQ(a.output.every, b.output.every);
  EXPECT_EQ(a.output.png, b.output.png);
  EXPECT_EQ(a.output.frames, b.output.frames);
  EXPECT_EQ(a.output.checkpoint_every, b.output.checkpoint_every);
  EXPECT_EQ(a.output.checkpoint_seconds, b.output.checkpoint_seconds);
}

TEST(ScenarioYaml, ReadsBackToTheSameScenario) {
  const std::vector<std::string> bodies = {
      kHead,
      "region: {polygon: [[0, 1], [0, 0], [3.1, 0.1]]}\norder: 1\n"
      "agents: {positions: [[0.1, 0.2], [0.30000000000000004, 0.5], [1e-300, 0.1]]}\n"
      "density: {type: gaussian_mixture, components: [{weight: 0.1, mean: [0.3, 0.6], cov: [[0.05, 0.01], [0.01, 0.08]]},"
      " {mean: [1, 0.2], cov: [[1, 0], [0, 2]]}]}\n"
      "cost: {type: pnorm, p: 3.3}\ncontroller: {type: centroid, max_speed: 1e-3, separation: {radius: 0.01},"
      " mode: decentralised, neighbours: paper}\n"
      "integrator: {method: euler, dt: 0.001, t_end: 0.3, stall: {window: 9, rel_change: 0}}\n"
      "quadrature: {tolerance: 0.125}\noutput: {dir: \"some dir/x\", every: 3, png: false, frames: true,"
      " checkpoint: {every: 7, seconds: 0.5}}\n",
      kHead + "cost: {type: bistatic_radar, K: 2.5e-4, pfa: 0.01}\n",
      kHead + "density: {type: raster, file: /no/such/image.pgm, bounds: [[-1, -2], [3, 4]]}\n",
  };
  for (const std::string& body : bodies) {
    SCOPED_TRACE(body);
    const Scenario first = parse(body, {{"integrator.dt", "0.02", "--set integrator.dt=0.02"}});
    const std::string text = scenario_yaml(first);
    EXPECT_NE(text.find("# with --set integrator.dt=0.02\n"), std::string::npos) << text;
    const Scenario again = parse_scenario(text, "elsewhere/scenario.yaml");
    expect_same(first, again);
    if (first.density.type == DensityType::raster) {
      EXPECT_EQ(again.density.file, std::filesystem::absolute(first.density.file).lexically_normal());
    }
    // A fixed point: writing the copy gives the same text (the header's source line apart).
    std::string copy = scenario_yaml(again);
    EXPECT_EQ(copy.substr(copy.find("\nregion:")), text.substr(text.find("\nregion:")));
  }
}

TEST(SummaryJson, NamesWhatMadeTheRunAndReadsBack) {
  const Scenario s = parse(kHead + "cost: {type: pnorm, p: 3}\ncontroller: {max_speed: 0.5}\n");
  control::SimulationResult r;
  r.H_initial = 0.25;
  r.H_final = 0.125;
  r.t_final = 3.5;
  r.steps = 70;
  r.converged = true;
  r.stop_reason = control::StopReason::stall;
  r.min_separation = 0.01;
  const std::string doc = summary_json(s, r, RunRecord{"in.yaml", {"hovcov-sim", "run", "in \"q\".yaml"}, 3, 1.5});
  const std::vector<std::string> lines = {
      "{\n  \"scenario\": \"in.yaml\",\n",
      "  \"command\": [\"hovcov-sim\",\"run\",\"in \\\"q\\\".yaml\"],\n",
      "  \"n\": 9,\n  \"k\": 2,\n  \"density\": {\"type\":\"uniform\"},\n  \"cost\": {\"type\":\"pnorm\",\"p\":3.0},\n",
      "  \"controller\": {\"type\":\"gradient\",\"gain\":1.0,\"max_speed\":0.5,\"separation\":null,\"mode\":\"centralised\"},\n",
      "  \"integrator\": {\"method\":\"rk4\",\"dt\":0.05,\"t_end\":50.0,\"tolerance\":1e-08,\"stall\":null},\n",
      "  \"quadrature\": {\"tolerance\":1e-10},\n  \"H_initial\": 0.25,\n",
      "  \"steps\": 70,\n", "  \"converged\": true,\n  \"stop_reason\": \"stall\",\n",
      "  \"wall_seconds\": 1.5,\n  \"threads\": 3\n}\n"};
  for (const std::string& l : lines) EXPECT_NE(doc.find(l), std::string::npos) << "lacks " << l << " in\n" << doc;
  const SummaryFields f = parse_summary(doc, "summary.json");
  EXPECT_EQ(f.H_initial, 0.25);
  EXPECT_EQ(f.H_final, 0.125);
  EXPECT_EQ(f.steps, 70);
  EXPECT_TRUE(f.converged);
  EXPECT_FALSE(f.interrupted);
  EXPECT_EQ(f.wall_seconds, 1.5);
  EXPECT_THROW(parse_summary("{\"H_initial\": 1}", "x"), IoError);
  EXPECT_THROW(parse_summary("not json", "x"), IoError);
  r.H_final = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(summary_json(s, r, {}), InvalidInput);
}

TEST(RunCheckpoint, EveryNumberReadsBackExactly) {
  RunCheckpoint c;
  c.state.step = 41;
  c.state.t = 2.05;
  c.state.dt = 0.1 / 3.0;
  c.state.positions = {Vec2(0.1, 1.0 / 3.0), Vec2(4.9e-324, -0.0), Vec2(1e308, std::nextafter(1.0, 2.0))};
  c.state.neighbour_sets = {{1, 2}, {0}, {}};
  c.state.H_initial = std::sqrt(2.0);
  c.state.min_separation = 1e-17;
  c.state.rejected_steps = 5;
  c.state.H_window = {0.5, std::nextafter(0.5, 0.0)};
  c.frames = 12;
  c.trajectory_bytes = 123456789012ULL;
  c.cost_bytes = 77;
  c.scenario = "a b.yaml";
  c.command = {"hovcov-sim", "run", "\"x\""};
  const RunCheckpoint d = parse_checkpoint(checkpoint_json(c), "checkpoint.json");
  EXPECT_EQ(d.state.step, c.state.step);
  EXPECT_EQ(d.state.t, c.state.t);
  EXPECT_EQ(d.state.dt, c.state.dt);
  EXPECT_EQ(d.state.positions, c.state.positions);
  EXPECT_EQ(d.state.neighbour_sets, c.state.neighbour_sets);
  EXPECT_EQ(d.state.H_initial, c.state.H_initial);
  EXPECT_EQ(d.state.min_separation, c.state.min_separation);
  EXPECT_EQ(d.state.rejected_steps, c.state.rejected_steps);
  EXPECT_EQ(d.state.H_window, c.state.H_window);
  EXPECT_EQ(d.frames, c.frames);
  EXPECT_EQ(d.trajectory_bytes, c.trajectory_bytes);
  EXPECT_EQ(d.cost_bytes, c.cost_bytes);
  EXPECT_EQ(d.scenario, c.scenario);
  EXPECT_EQ(d.command, c.command);
  // +inf (the smallest separation before any step) survives as null.
  c.state.min_separation = std::numeric_limits<double>::infinity();
  EXPECT_EQ(parse_checkpoint(checkpoint_json(c), "x").state.min_separation, c.state.min_separation);
  for (const char* bad : {"", "{}", "[1]", "{\"format\": \"hovcov-checkpoint-1\"}",
                          "{\"format\": \"hovcov-checkpoint-1\", \"step\": \"x\"}"}) {
    EXPECT_THROW(parse_checkpoint(bad, "x"), IoError) << bad;
  }
  c.state.t = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(checkpoint_json(c), InvalidInput);
}

TEST(DensityMass, ZeroOverTheRegionIsAnErrorAtItsKey) {
  const Scenario raster = parse(kHead + "density:\n  type: raster\n  file: x.pgm\n  bounds: [[5, 5], [6, 6]]\n");
  try {
    check_density_mass(raster, 0.0);
    ADD_FAILURE();
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.line(), 7);
    EXPECT_EQ(e.column(), 11);
    EXPECT_EQ(e.message().rfind("density.bounds: phi is zero over all of the region", 0), 0u) << e.what();
  }
  EXPECT_NO_THROW(check_density_mass(raster, 1e-3));
  const Scenario mixture = parse(kHead + "density: {type: gaussian_mixture, components: [{mean: [50, 50], cov: [[1, 0], [0, 1]]}]}\n");
  EXPECT_THROW(check_density_mass(mixture, 0.0), ScenarioError);
  EXPECT_NO_THROW(check_density_mass(mixture, 1e-300));
}

}  // namespace
}  // namespace hovcov::io
