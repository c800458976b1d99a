// SPDX-License-Identifier: GPL-3.0-or-later
// Example 04: a simulation with an observer of your own.
//
// Shows: control::simulate with a Problem (Q, k, phi, f, controller), IntegratorOptions and an
// Observer, called once per step with t, the positions, H, the gradient norm and (centralised
// mode) the diagram and evaluation at that state. This observer keeps the history of H, prints
// every 100th step, and stops the run (by returning false) once a step lowers H by less than
// 2e-4 of its value: a stopping rule of the user's, coarser than the library's speed tolerance.
// Checks: under the gradient law H never rises (the closed loop is a gradient flow), the run
// reports the observer's stop, and its final H is that of a fresh diagram of the final
// positions. Exit status 1 if a check fails.
#include <cmath>
#include <cstdio>
#include <vector>

#include <hovcov/hovcov.hpp>

int main() {
  using namespace hovcov;
  const UniformDensity phi;
  const SumSqCost f;
  control::Problem problem{ConvexPolygon({Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)}),
                           /*order=*/2, &phi, &f, control::ControllerOptions{}};
  problem.controller.law = control::Law::gradient;
  problem.controller.gain = 1.0;

  // Ten agents bunched in one corner.
  Points start;
  for (int i = 0; i < 10; ++i) start.emplace_back(0.05 + 0.03 * (i % 4), 0.05 + 0.04 * (i / 4));

  control::IntegratorOptions integrator;
  integrator.method = control::Method::rk4;
  integrator.dt = 0.05;
  integrator.t_end = 100.0;

  std::vector<double> history;
  const control::Observer observer = [&](const control::StepState& s) {
    history.push_back(s.H);
    if (s.step % 100 == 0)
      std::printf("step %4ld  t = %6.2f  H = %.10f  |dH/dP| = %.3e  min separation %.4f\n", s.step,
                  s.t, s.H, s.gradient_norm, s.min_separation);
    const std::size_t m = history.size();
    return !(m >= 2 && history[m - 2] - history[m - 1] < 2e-4 * history[m - 1]);
  };

  const control::SimulationResult r = control::simulate(problem, start, integrator, {}, observer);
  std::printf("\n%ld steps to t = %.2f: %s; H %.10f -> %.10f\n", r.steps, r.t_final,
              r.converged ? "converged" : r.interrupted ? "stopped by the observer" : "reached t_end",
              r.H_initial, r.H_final);

  bool monotone = true;
  for (std::size_t i = 1; i < history.size(); ++i)
    monotone = monotone && history[i] <= history[i - 1] + 1e-12 * history[0];
  const double H_fresh =
      coverage::evaluate(OrderKDiagram(r.final_positions, problem.region, problem.order), phi, f).H;
  const bool same_final = std::abs(H_fresh - r.H_final) <= 1e-12 * H_fresh;
  std::printf("H non-increasing over %zu states: %s; final H recomputed: %.10f\n", history.size(),
              monotone ? "yes" : "no", H_fresh);
  const bool ok = monotone && same_final && r.interrupted && r.H_final < 0.5 * r.H_initial;
  std::printf("%s\n", ok ? "checks passed" : "CHECK FAILED");
  return ok ? 0 : 1;
}
