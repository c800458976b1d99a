// SPDX-License-Identifier: GPL-3.0-or-later
// simulate: the paper's scenario, Lloyd, integrators, projection, determinism across threads.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <utility>

#include "control_test_helpers.hpp"
#include "hovcov/control/simulation.hpp"
#include "hovcov/coverage/evaluate.hpp"
#include "hovcov/error.hpp"

namespace hovcov::test {
namespace {

double max_norm_diff(const Points& a, const Points& b) {
  double m = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, (a[i] - b[i]).norm());
  return m;
}

// Tolerance of the per-step H non-increase: H is computed by exact polygon moments rounded to
// double, so two evaluations of (almost) the same state differ by ~1e-16 H; 1e-13 H is safe.
constexpr double h_step_rel_tol = 1e-13;

// How far the order-2 sum_sq state is from centroidal: max |p_i - C_W_i| and max |dH/dp_i|.
std::pair<double, double> centroidality(const Points& positions, const ConvexPolygon& region) {
  const OrderKDiagram d(positions, region, 2);
  const auto e = coverage::evaluate(d, uniform_phi(), sum_sq_cost());
  double dc = 0.0, dg = 0.0;
  for (std::size_t i = 0; i < positions.size(); ++i) {
    dc = std::max(dc, (positions[i] - e.centroid_W[i]).norm());
    dg = std::max(dg, e.gradient[i].norm());
  }
  return {dc, dg};
}

TEST(PaperScenario, GradientFlowDecreasesHStaysInQAndEndsCentroidal) {
  const auto problem = paper_problem();
  Recording rec;
  const auto t0 = std::chrono::steady_clock::now();
  const auto res = control::simulate(problem, paper_agents(), paper_integrator(), {}, rec.observer());
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  int increases = 0;
  double worst = 0.0;
  for (std::size_t s = 1; s < rec.H.size(); ++s) {
    const double rise = rec.H[s] - rec.H[s - 1];
    worst = std::max(worst, rise / rec.H[0]);
    if (rise > h_step_rel_tol * rec.H[0]) ++increases;
  }
  EXPECT_EQ(increases, 0) << "largest relative rise " << worst;
  for (const auto& P : rec.positions)
    for (const auto& p : P) ASSERT_TRUE(problem.region.contains(p));
  // The final state: C_W and the gradient there.
  const auto [dc, dg] = centroidality(res.final_positions, problem.region);
  std::printf("[paper] steps %ld t_final %.3f converged %d H %.10g -> %.10g max|p-C_W| %.3e "
              "max|dH/dp| %.3e min_sep %.4f rhs %ld wall %.3f s largest rel rise %.2e\n",
              res.steps, res.t_final, res.converged, res.H_initial, res.H_final, dc, dg,
              res.min_separation, res.rhs_evaluations, wall, worst);
  EXPECT_LT(res.H_final, res.H_initial);
  // kappa = 1 (the scenario file): the flow's rate is about kappa M_W ~ 2/50, so t = 50 is only
  // ~2 time constants: near, not at, the equilibrium (see the rescaled run below).
  EXPECT_LT(dc, 0.05);
  EXPECT_LT(dg, 2e-3);
}

// The same flow with kappa = 25 ~ 1/M_W (time rescaled by 25): t = 50 reaches the centroidal
// configuration. dt = 0.05 keeps kappa * (Hessian scale ~ M_W) * dt ~ 0.05, far inside rk4's range.
TEST(PaperScenario, RescaledGradientFlowReachesCentroidalConfiguration) {
  auto problem = paper_problem();
  problem.controller.gain = 25.0;
  Recording rec;
  const auto res = control::simulate(problem, paper_agents(), paper_integrator(), {}, rec.observer());
  double worst = 0.0;
  for (std::size_t s = 1; s < rec.H.size(); ++s) worst = std::max(worst, (rec.H[s] - rec.H[s - 1]) / rec.H[0]);
  EXPECT_LE(worst, h_step_rel_tol);
  const auto [dc, dg] = centroidality(res.final_positions, problem.region);
  std::printf("[paper kappa=25] steps %ld t_final %.3f converged %d H %.10g -> %.10g max|p-C_W| %.3e "
              "max|dH/dp| %.3e min_sep %.4f largest rel rise %.2e\n",
              res.steps, res.t_final, res.converged, res.H_initial, res.H_final, dc, dg,
              res.min_separation, worst);
  EXPECT_LT(dc, 2e-3);  // measured 1.16e-3 (slow modes of the flow remain)
  EXPECT_LT(dg, 1e-4);  // measured 4.2e-5
}

TEST(Lloyd, Order1EnergyPerAgentNearHexagonValue) {
  const int n = 200;
  auto problem = paper_problem(1);
  problem.controller.law = control::Law::centroid;
  problem.controller.gain = 1.0;
  control::IntegratorOptions in;
  in.method = control::Method::rk4;
  in.dt = 0.2;
  in.t_end = 400.0;
  in.tolerance = 1e-6;
  const auto res = control::simulate(problem, paper_agents(7, n), in);
  // docs/mathematics.md: 2 * 5/(36 sqrt 3) (|Q|/n)^2 is the regular hexagon's integral of |q - c|^2 (area
  // |Q|/n); with f = 1/2 d^2 the hexagon's H is half of it.
  const double a = 1.0 / n;
  const double hex_full = 2.0 * 5.0 / (36.0 * std::sqrt(3.0)) * a * a;
  // Energy per agent = integral of |q - p_i|^2 over its cell = 2 H / n.
  const double per_agent = 2.0 * res.H_final / n;
  std::printf("[lloyd] n %d steps %ld t %.1f converged %d speed %.2e 2H/n %.6e hex(docs/mathematics.md) %.6e "
              "ratio %.4f\n",
              n, res.steps, res.t_final, res.converged, res.max_speed_final, per_agent, hex_full,
              per_agent / hex_full);
  EXPECT_GE(per_agent / hex_full, 1.0);
  EXPECT_LE(per_agent / hex_full, 1.10);
}

TEST(Simulation, ThreadCountDoesNotChangeTheTrajectory) {
  const auto problem = paper_problem();
  auto in = paper_integrator();
  in.t_end = 5.0;
  Recording r1, r2;
  control::SimulationOptions o1, o2;
  o1.threads = 1;
  o2.threads = 2;
  control::simulate(problem, paper_agents(), in, o1, r1.observer());
  control::simulate(problem, paper_agents(), in, o2, r2.observer());
  ASSERT_EQ(r1.positions.size(), r2.positions.size());
  for (std::size_t s = 0; s < r1.positions.size(); ++s) {
    for (std::size_t i = 0; i < r1.positions[s].size(); ++i) {
      ASSERT_EQ(r1.positions[s][i], r2.positions[s][i]) << s << " " << i;  // bit for bit
    }
    ASSERT_EQ(r1.H[s], r2.H[s]);
  }
}

TEST(Simulation, IntegratorsAgreeAndStopAtTEnd) {
  const auto problem = paper_problem();
  control::IntegratorOptions in = paper_integrator();
  in.t_end = 4.0;
  in.dt = 0.01;
  in.method = control::Method::rk4;
  const auto rk4 = control::simulate(problem, paper_agents(), in);
  in.method = control::Method::euler;
  const auto euler = control::simulate(problem, paper_agents(), in);
  in.method = control::Method::dopri5;
  in.dt = 0.1;
  in.tolerance = 1e-10;
  const auto dopri = control::simulate(problem, paper_agents(), in);
  EXPECT_EQ(rk4.t_final, 4.0);
  EXPECT_EQ(euler.t_final, 4.0);
  EXPECT_EQ(dopri.t_final, 4.0);
  EXPECT_EQ(rk4.steps, 400);
  std::printf("[integrators] |euler-rk4| %.2e |dopri5-rk4| %.2e dopri5 steps %ld rejected %ld\n",
              max_norm_diff(euler.final_positions, rk4.final_positions),
              max_norm_diff(dopri.final_positions, rk4.final_positions), dopri.steps,
              dopri.rejected_steps);
  EXPECT_LT(max_norm_diff(euler.final_positions, rk4.final_positions), 1e-3);
  EXPECT_LT(max_norm_diff(dopri.final_positions, rk4.final_positions), 1e-6);
}

TEST(Simulation, StopsWhenConverged) {
  // Two agents, order 1, centroid law with a large gain: converges long before t_end.
  control::Problem p{control_unit_square(), 1, &uniform_phi(), &sum_sq_cost(), {}};
  p.controller.law = control::Law::centroid;
  p.controller.gain = 1.0;
  control::IntegratorOptions in;
  in.dt = 0.1;
  in.t_end = 1000.0;
  in.tolerance = 1e-9;
  const auto res = control::simulate(p, {{0.2, 0.3}, {0.6, 0.7}}, in);
  EXPECT_TRUE(res.converged);
  EXPECT_LT(res.t_final, 1000.0);
  EXPECT_LT(res.max_speed_final, 1e-9);
}

TEST(Simulation, AgentsNeverLeaveQ) {
  // A strong separation term pushes a tight cluster against the corner: without the projection
  // the agents would be pushed out of Q.
  control::Problem p = paper_problem();
  p.controller.separation = control::Separation{0.3, 5.0};
  control::IntegratorOptions in;
  in.dt = 0.05;
  in.t_end = 3.0;
  const Points start{{0.01, 0.01}, {0.02, 0.01}, {0.01, 0.02}, {0.03, 0.03}, {0.5, 0.5}};
  for (auto m : {control::Method::euler, control::Method::rk4, control::Method::dopri5}) {
    in.method = m;
    in.tolerance = 1e-6;
    Recording rec;
    control::simulate(p, start, in, {}, rec.observer());
    int on_boundary = 0;
    for (const auto& P : rec.positions)
      for (const auto& q : P) {
        ASSERT_TRUE(p.region.contains(q)) << q.transpose();
        on_boundary += (q.x() == 0.0 || q.y() == 0.0);
      }
    EXPECT_GT(on_boundary, 0);  // the projection was used
  }
}

TEST(Simulation, RejectsBadInput) {
  const auto problem = paper_problem();
  EXPECT_THROW(control::simulate(problem, {{0.5, 0.5}, {1.5, 0.5}, {0.2, 0.2}}, paper_integrator()),
               InvalidInput);
  auto in = paper_integrator();
  in.dt = 0.0;
  EXPECT_THROW(control::simulate(problem, paper_agents(), in), InvalidInput);
}

}  // namespace
}  // namespace hovcov::test
