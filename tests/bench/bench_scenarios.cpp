// SPDX-License-Identifier: GPL-3.0-or-later
// BM_ScenarioRun/<name>: every shipped scenario (data/scenarios/*.yaml, loaded as `hovcov-sim run`
// loads it: its density, cost, controller and integrator) simulated for a fixed number of steps
// (max_steps = kSteps; one thread, no output files; CPU time, the machine being shared), beside
// BM_PaperScenario/1 (the paper's whole run). Counters: `steps` taken, `per_step` seconds, `run_steps` the scenario's own whole run
// (t_end / dt), `x_paper_run` = per_step * run_steps / the whole paper run's time measured in the
// same process (median of 3 runs, beside the loop): the ratio the targets speak of.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <string>
#include <vector>

#include "hovcov/control/simulation.hpp"
#include "hovcov/cost/sum_sq.hpp"
#include "hovcov/density/uniform_density.hpp"
#include "hovcov/io/random_agents.hpp"
#include "hovcov/io/scenario_loader.hpp"
#include "hovcov/io/scenario_objects.hpp"

namespace {

constexpr long kSteps = 4;

double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// The paper's whole run (50 agents, order 2, sum_sq, rk4 dt 0.05 to t = 50), CPU seconds of this
// thread, median of 3, on one thread: the configuration of BM_PaperScenario/1.
double paper_run_seconds() {
  static const double seconds = [] {
    const hovcov::ConvexPolygon square(hovcov::Points{{0, 0}, {1, 0}, {1, 1}, {0, 1}});
    const hovcov::UniformDensity phi;
    const hovcov::SumSqCost cost;
    const hovcov::control::Problem problem{square, 2, &phi, &cost, {}};
    const auto agents = hovcov::io::random_points_in(square, 50, 20150701);
    hovcov::control::SimulationOptions o;
    o.threads = 1;
    std::vector<double> t;
    for (int rep = 0; rep < 3; ++rep) {
      const double t0 = thread_cpu_seconds();
      benchmark::DoNotOptimize(hovcov::control::simulate(problem, agents, {}, o).H_final);
      t.push_back(thread_cpu_seconds() - t0);
    }
    std::sort(t.begin(), t.end());
    return t[1];
  }();
  return seconds;
}

hovcov::control::IntegratorOptions integrator_of(const hovcov::io::IntegratorSpec& s) {
  hovcov::control::IntegratorOptions in;
  switch (s.method) {
    case hovcov::io::IntegratorMethod::euler: in.method = hovcov::control::Method::euler; break;
    case hovcov::io::IntegratorMethod::rk4: in.method = hovcov::control::Method::rk4; break;
    case hovcov::io::IntegratorMethod::dopri5: in.method = hovcov::control::Method::dopri5; break;
  }
  in.dt = s.dt;
  in.t_end = s.t_end;
  in.tolerance = s.tolerance;
  return in;
}

hovcov::control::ControllerOptions controller_of(const hovcov::io::ControllerSpec& s) {
  hovcov::control::ControllerOptions c;
  c.law = s.type == hovcov::io::ControllerType::gradient ? hovcov::control::Law::gradient
                                                         : hovcov::control::Law::centroid;
  c.gain = s.gain;
  c.max_speed = s.max_speed;
  if (s.separation) c.separation = hovcov::control::Separation{s.separation->radius, s.separation->gain};
  return c;
}

void scenario_run(benchmark::State& state, const std::filesystem::path& file) {
  const hovcov::io::Scenario scenario = hovcov::io::load_scenario(file);
  const auto density = hovcov::io::make_density(scenario);
  const auto cost = hovcov::io::make_cost(scenario);
  const hovcov::Region q = scenario.region_shape();
  hovcov::control::Problem problem{q.hull(), scenario.order, density.get(), cost.get(),
                                   controller_of(scenario.controller), {}};
  if (!q.is_convex()) problem.free_space = q;
  hovcov::control::IntegratorOptions in = integrator_of(scenario.integrator);
  const double run_steps = std::ceil(in.t_end / in.dt - 1e-9);
  in.max_steps = kSteps;
  hovcov::control::SimulationOptions o;
  o.threads = 1;
  long steps = 0;
  for (auto _ : state) {
    const auto r = hovcov::control::simulate(problem, scenario.agents.positions, in, o);
    steps = r.steps;
    benchmark::DoNotOptimize(r.H_final);
  }
  state.counters["steps"] = static_cast<double>(steps);
  state.counters["run_steps"] = run_steps;
  state.counters["per_step"] = benchmark::Counter(static_cast<double>(steps),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  // seconds per iteration / steps * run_steps / paper run seconds
  state.counters["x_paper_run"] = benchmark::Counter(
      static_cast<double>(steps) * paper_run_seconds() / run_steps,
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// One benchmark per shipped scenario, in name order.
const bool registered = [] {
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(HOVCOV_SCENARIO_DIR))
    if (e.path().extension() == ".yaml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const auto& f : files)
    benchmark::RegisterBenchmark(("BM_ScenarioRun/" + f.stem().string()).c_str(),
                                 [f](benchmark::State& s) { scenario_run(s, f); })
        ->Unit(benchmark::kMillisecond);
  return true;
}();

}  // namespace
