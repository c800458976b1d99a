// SPDX-License-Identifier: GPL-3.0-or-later
// BM_ScenarioRun/<name>: every shipped scenario (data/scenarios/*.yaml, loaded as `hovcov-sim run`
// loads it: density, cost, controller, agent model, quadrature tolerance, events) simulated for a fixed number of steps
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

#include "hovcov/control/events.hpp"
#include "hovcov/control/simulation.hpp"
#include "hovcov/cost/sum_sq.hpp"
#include "hovcov/density/uniform_density.hpp"
#include "hovcov/io/random_agents.hpp"
#include "hovcov/io/scenario_loader.hpp"
#include "hovcov/io/scenario_objects.hpp"
#include "hovcov/io/simulation_setup.hpp"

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

// The run as `hovcov-sim run` sets it up (io::simulation_setup, io::make_problem: controller,
// agent model, free space, mode, quadrature tolerance, events), one thread, kSteps steps.
void scenario_run(benchmark::State& state, const std::filesystem::path& file) {
  const hovcov::io::Scenario scenario = hovcov::io::load_scenario(file);
  const auto density = hovcov::io::make_density(scenario);
  const auto cost = hovcov::io::make_cost(scenario);
  const hovcov::control::Problem problem = hovcov::io::make_problem(scenario, *density, *cost);
  hovcov::io::SimulationSetup setup = hovcov::io::simulation_setup(scenario);
  const std::vector<hovcov::control::AgentEvent> events = hovcov::io::agent_events(scenario);
  const double run_steps = std::ceil(setup.integrator.t_end / setup.integrator.dt - 1e-9);
  setup.integrator.max_steps = kSteps;
  setup.simulation.threads = 1;
  long steps = 0;
  for (auto _ : state) {
    const auto r = events.empty() ? hovcov::control::simulate(problem, scenario.agents.positions, setup.integrator,
                                                              setup.simulation)
                                  : hovcov::control::simulate_with_events(problem, scenario.agents.positions,
                                                                          setup.integrator, setup.simulation, events)
                                        .result;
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
