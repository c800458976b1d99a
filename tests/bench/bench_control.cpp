// SPDX-License-Identifier: GPL-3.0-or-later
// BM_PaperScenario: the whole paper run (50 agents, order 2, sum_sq, phi = 1, rk4, dt 0.05, t to 50).
// BM_Step/n/threads: one closed-loop step (an explicit Euler step: one diagram build, one
// evaluation, the controller, the projection) at n uniform agents, order 2, sum_sq, phi = 1.
// BM_StepDiagram/n: the diagram build alone, the reference the step is compared with.
// BM_StepThreadsPaired/n: 1 and 2 threads alternately, with the median speed-up.
#include <benchmark/benchmark.h>

#include <vector>

#include "hovcov/control/simulation.hpp"
#include "hovcov/cost/sum_sq.hpp"
#include "hovcov/density/uniform_density.hpp"
#include "hovcov/io/random_agents.hpp"
#include "paired_timing.hpp"

namespace {

const hovcov::ConvexPolygon& square() {
  static const hovcov::ConvexPolygon q(hovcov::Points{{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  return q;
}
const hovcov::UniformDensity phi;
const hovcov::SumSqCost sum_sq;

hovcov::control::Problem problem() {
  return hovcov::control::Problem{square(), 2, &phi, &sum_sq, {}};
}

void BM_PaperScenario(benchmark::State& state) {
  const auto agents = hovcov::io::random_points_in(square(), 50, 20150701);
  hovcov::control::IntegratorOptions in;  // rk4, dt 0.05, t_end 50
  hovcov::control::SimulationOptions o;
  o.threads = static_cast<int>(state.range(0));
  long steps = 0;
  for (auto _ : state) {
    const auto r = hovcov::control::simulate(problem(), agents, in, o);
    steps = r.steps;
    benchmark::DoNotOptimize(r.H_final);
  }
  state.counters["steps"] = static_cast<double>(steps);
}
BENCHMARK(BM_PaperScenario)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Step(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const auto agents = hovcov::io::random_points_in(square(), n, 20261214);
  hovcov::control::IntegratorOptions in;
  in.method = hovcov::control::Method::euler;
  in.t_end = in.dt;  // exactly one step (plus the evaluation at its end for the observer)
  hovcov::control::SimulationOptions o;
  o.threads = static_cast<int>(state.range(1));
  const auto p = problem();
  for (auto _ : state) {
    // One step = the right-hand side at the start (diagram + evaluation + controller) and the
    // update; measured as evaluate_dynamics + the Euler update to stay one build per step.
    // evaluate_dynamics runs the build too with eo.threads threads (a task_arena of that size).
    hovcov::coverage::EvaluateOptions eo;
    eo.threads = o.threads;
    const auto d = hovcov::control::evaluate_dynamics(p, agents, eo);
    hovcov::Points next(agents.size());
    for (std::size_t i = 0; i < agents.size(); ++i) {
      next[i] = hovcov::control::project_onto(square(), agents[i] + in.dt * d.velocities[i]);
    }
    benchmark::DoNotOptimize(next.data());
  }
}
BENCHMARK(BM_Step)->Args({1000, 1})->Args({1000, 2})->Args({10000, 1})->Args({10000, 2})
    ->Unit(benchmark::kMillisecond)->UseRealTime();

// BM_StepThreadsPaired/n: the step of BM_Step on 1 and on 2 threads, one after the other in
// each iteration (which goes first alternates), so that both see the same machine (a shared machine's speed drifts within
// seconds). Counters: each one's median time and the median of the per-pair ratios.
void BM_StepThreadsPaired(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const auto agents = hovcov::io::random_points_in(square(), n, 20261214);
  const auto p = problem();
  auto step_ms = [&](int threads) {
    hovcov::coverage::EvaluateOptions eo;
    eo.threads = threads;
    return hovcov::bench::wall_ms([&] {
      const auto d = hovcov::control::evaluate_dynamics(p, agents, eo);
      hovcov::Points next(agents.size());
      for (std::size_t i = 0; i < agents.size(); ++i)
        next[i] = hovcov::control::project_onto(square(), agents[i] + 0.05 * d.velocities[i]);
      benchmark::DoNotOptimize(next.data());
    });
  };
  std::vector<double> one, two, ratio;
  for (auto _ : state) {
    const bool one_first = one.size() % 2 == 0;  // alternating which goes first
    const double first = step_ms(one_first ? 1 : 2), second = step_ms(one_first ? 2 : 1);
    const double a = one_first ? first : second, b = one_first ? second : first;
    one.push_back(a), two.push_back(b), ratio.push_back(a / b);
  }
  using hovcov::bench::median;
  state.counters["one_ms"] = median(one);
  state.counters["two_ms"] = median(two);
  state.counters["speedup"] = median(ratio);
}
BENCHMARK(BM_StepThreadsPaired)->Arg(10000)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_StepDiagram(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const auto agents = hovcov::io::random_points_in(square(), n, 20261214);
  for (auto _ : state) {
    hovcov::OrderKDiagram d(agents, square(), 2);
    benchmark::DoNotOptimize(d.cells().size());
  }
}
BENCHMARK(BM_StepDiagram)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

// BM_ModelStep/model: time per step of the paper scenario (50 agents, order 2, rk4, dt 0.05,
// gradient law) for 100 steps (t to 5), per agent model: 0 single integrator (the peer), 1
// unicycle (max_speed 0.5, max_turn_rate 4), 2 double integrator (damping 1). Counter
// "step_ms": wall time per step. Issue 23 asks each model within 1.2x of the single integrator.
void BM_ModelStep(benchmark::State& state) {
  const auto agents = hovcov::io::random_points_in(square(), 50, 20150701);
  hovcov::control::IntegratorOptions in;
  in.t_end = 5.0;
  in.tolerance = 1e-300;  // all 100 steps in every model
  hovcov::control::SimulationOptions o;
  o.threads = 1;
  auto p = problem();
  p.dynamics.model = static_cast<hovcov::control::AgentModel>(state.range(0));
  p.dynamics.max_speed = 0.5;
  p.dynamics.max_turn_rate = 4.0;
  long steps = 0;
  for (auto _ : state) {
    const auto r = hovcov::control::simulate(p, agents, in, o);
    steps = r.steps;
    benchmark::DoNotOptimize(r.H_final);
  }
  state.counters["step_ms"] = benchmark::Counter(static_cast<double>(steps) * 1e-3,
                                                 benchmark::Counter::kIsIterationInvariantRate |
                                                     benchmark::Counter::kInvert);
}
BENCHMARK(BM_ModelStep)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
