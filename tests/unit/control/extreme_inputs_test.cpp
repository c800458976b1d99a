// SPDX-License-Identifier: GPL-3.0-or-later
// Extreme inputs for the controllers and the simulation loop (issue 7): zero-mass cells,
// collocated agents, tiny and huge scales. Each test says in one line what a user sees.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "hovcov/control/controller.hpp"
#include "hovcov/control/simulation.hpp"
#include "hovcov/cost/sum_sq.hpp"
#include "hovcov/coverage/evaluate.hpp"
#include "hovcov/density/function_density.hpp"
#include "hovcov/density/uniform_density.hpp"
#include "support/configurations.hpp"

namespace hovcov::test {
namespace {

const Points unit_square{{0, 0}, {1, 0}, {1, 1}, {0, 1}};

bool all_finite(const Points& v) {
  for (const Vec2& p : v)
    if (!p.allFinite()) return false;
  return true;
}

// A density that is zero outside a disc of radius 0.1 around (0.1, 0.1).
double corner_bump(const Vec2& q) {
  const double r2 = (q - Vec2(0.1, 0.1)).squaredNorm() / 0.01;
  return r2 < 1 ? (1 - r2) * (1 - r2) : 0.0;
}

// User sees: agents whose cells have zero mass get a finite velocity: 0 under the gradient law
// (dH/dp_i = 0), towards the geometric centroid of W_i under the centroid law; the run stays
// finite and inside Q.
TEST(ExtremeInputs, ZeroMassCellsGiveFiniteControls) {
  const auto phi = make_function_density(corner_bump);
  const SumSqCost f;
  const Points p = random_sites_in(unit_square, 15, 41);
  for (control::Law law : {control::Law::gradient, control::Law::centroid}) {
    control::Problem problem{ConvexPolygon(unit_square), 2, &phi, &f, {law, 1.0, {}, {}}};
    const control::Dynamics dyn = control::evaluate_dynamics(problem, p);
    ASSERT_TRUE(all_finite(dyn.velocities));
    int zero_mass = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (dyn.evaluation.mass_W[i] != 0.0) continue;
      ++zero_mass;
      const Vec2 expected = law == control::Law::gradient
                                ? Vec2(Vec2::Zero())
                                : Vec2(dyn.evaluation.centroid_W[i] - p[i]);
      EXPECT_NEAR((dyn.velocities[i] - expected).norm(), 0.0, 1e-15);
    }
    EXPECT_GT(zero_mass, 3);
    // Two Euler steps: enough to see the state stay finite, cheap under the sanitizers.
    control::IntegratorOptions integrator;
    integrator.method = control::Method::euler;
    integrator.dt = 0.1;
    integrator.t_end = 0.2;
    control::SimulationOptions options;
    options.evaluate.rel_tol = 1e-4;
    const control::SimulationResult r = control::simulate(problem, p, integrator, options);
    ASSERT_TRUE(all_finite(r.final_positions));
    EXPECT_TRUE(std::isfinite(r.H_final));
    for (const Vec2& q : r.final_positions) EXPECT_TRUE(problem.region.contains(q));
  }
}

// User sees: all agents collocated start moving apart under the separation term (lower index
// along -x, higher along +x, as documented) and the run stays finite; without the term the
// gradient law is finite too (every agent shares the one cell's W).
TEST(ExtremeInputs, CollocatedAgentsSeparate) {
  const UniformDensity phi;
  const SumSqCost f;
  const Points p(4, Vec2(0.5, 0.5));
  control::ControllerOptions with{control::Law::gradient, 1.0, {}, control::Separation{0.1, 1.0}};
  control::Problem problem{ConvexPolygon(unit_square), 2, &phi, &f, with};
  const control::Dynamics dyn = control::evaluate_dynamics(problem, p);
  ASSERT_TRUE(all_finite(dyn.velocities));
  EXPECT_LT(dyn.velocities[0].x(), 0.0);
  EXPECT_GT(dyn.velocities[3].x(), 0.0);
  control::IntegratorOptions integrator;
  integrator.dt = 0.05;
  integrator.t_end = 0.5;
  const control::SimulationResult r = control::simulate(problem, p, integrator, {});
  ASSERT_TRUE(all_finite(r.final_positions));
  EXPECT_GT(control::min_separation(r.final_positions), 0.0);

  problem.controller.separation.reset();
  const control::Dynamics plain = control::evaluate_dynamics(problem, p);
  EXPECT_TRUE(all_finite(plain.velocities));
}

// User sees: a run at 1e-6 or 1e6 scale with the centroid law (whose velocity scales with the
// coordinates) is the unit run scaled, step for step.
TEST(ExtremeInputs, CentroidRunIsScaleInvariant) {
  const UniformDensity phi;
  const SumSqCost f;
  const Points p = random_sites_in(unit_square, 10, 43);
  control::IntegratorOptions integrator;
  integrator.dt = 0.1;
  integrator.t_end = 1.0;
  const control::ControllerOptions c{control::Law::centroid, 1.0, {}, {}};
  const control::SimulationResult unit =
      control::simulate({ConvexPolygon(unit_square), 2, &phi, &f, c}, p, integrator, {});
  for (double s : {1e-6, 1e6}) {
    SCOPED_TRACE(s);
    Points q, ps;
    for (const Vec2& v : unit_square) q.push_back(s * v);
    for (const Vec2& v : p) ps.push_back(s * v);
    const control::SimulationResult r =
        control::simulate({ConvexPolygon(q), 2, &phi, &f, c}, ps, integrator, {});
    ASSERT_EQ(r.steps, unit.steps);
    for (std::size_t i = 0; i < p.size(); ++i)
      EXPECT_NEAR((r.final_positions[i] / s - unit.final_positions[i]).norm(), 0.0, 1e-9);
  }
}

}  // namespace
}  // namespace hovcov::test
