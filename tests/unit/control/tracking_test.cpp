// SPDX-License-Identifier: GPL-3.0-or-later
// Densities that move: dphi/dt of a moving Gaussian mixture and dC_W/dt against central
// differences in time (independent oracles: phi's values and fresh evaluations at t +- h), and
// the moving-target run: the tracking law keeps H within a stated band of the frozen-time
// optimum while the plain centroid law lags.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "control_test_helpers.hpp"
#include "support/test_budget.hpp"
#include "hovcov/control/simulation.hpp"
#include "hovcov/control/tracking.hpp"
#include "hovcov/density/density_over_time.hpp"
#include "hovcov/error.hpp"

namespace hovcov::test {
namespace {

Eigen::Matrix2d cov(double a, double b, double c) {
  Eigen::Matrix2d m;
  m << a, b, b, c;
  return m;
}

// Two components: one at constant velocity, one along waypoints with a changing weight.
MovingGaussianMixture two_movers() {
  MovingGaussianComponent a;
  a.start = GaussianComponent{0.7, Vec2(0.3, 0.4), cov(0.03, 0.005, 0.02)};
  a.velocity = Vec2(0.08, -0.03);
  MovingGaussianComponent b;
  b.start.cov = cov(0.02, -0.004, 0.04);
  b.waypoints = {{0.0, Vec2(0.8, 0.8), 0.2}, {1.0, Vec2(0.6, 0.7), 0.5}, {3.0, Vec2(0.5, 0.2), 0.1}};
  return MovingGaussianMixture({a, b});
}

TEST(MovingGaussianMixture, RateIsTheTimeDerivativeOfPhi) {
  const MovingGaussianMixture phi = two_movers();
  for (double t : {0.3, 1.4, 2.5}) {
    for (const Vec2& q : {Vec2(0.2, 0.3), Vec2(0.55, 0.6), Vec2(0.9, 0.1)}) {
      const double h = 1e-5;
      const double fd = (phi.at(t + h)->value(q) - phi.at(t - h)->value(q)) / (2 * h);
      EXPECT_NEAR(phi.rate(q, t), fd, 1e-7 * (1 + std::abs(fd))) << "t " << t;
    }
  }
  // Held at the ends: before the first and after the last waypoint the second component rests.
  const auto late = phi.components_at(10.0);
  EXPECT_EQ(late[1].mean, Vec2(0.5, 0.2));
  EXPECT_EQ(late[1].weight, 0.1);
  EXPECT_EQ(late[0].mean, Vec2(0.3, 0.4) + 10.0 * Vec2(0.08, -0.03));
}

TEST(MovingGaussianMixture, BadMotionIsReported) {
  MovingGaussianComponent c;
  c.waypoints = {{0.0, Vec2(0.5, 0.5), 1.0}};
  EXPECT_THROW(MovingGaussianMixture({c}), InvalidInput);
  c.waypoints = {{1.0, Vec2(0.5, 0.5), 1.0}, {1.0, Vec2(0.6, 0.5), 1.0}};
  EXPECT_THROW(MovingGaussianMixture({c}), InvalidInput);
  c.waypoints = {{0.0, Vec2(0.5, 0.5), 0.0}, {1.0, Vec2(0.6, 0.5), 0.0}};
  EXPECT_THROW(MovingGaussianMixture({c}), InvalidInput);  // phi = 0 at the waypoints
  c.waypoints.clear();
  c.velocity = Vec2(std::nan(""), 0.0);
  EXPECT_THROW(MovingGaussianMixture({c}), InvalidInput);
}

TEST(CentroidRates, EqualCentralDifferencesOfTheCentroidsInTime) {
  const MovingGaussianMixture phi = two_movers();
  const SumSqCost f;
  const Points p = paper_agents(4, 15);
  for (int k : {1, 2, 3}) {
    const OrderKDiagram d(p, control_unit_square(), k);
    const double t = 1.7, h = 1e-4;
    const coverage::Evaluation e = coverage::evaluate(d, *phi.at(t), f);
    const Points rates = control::centroid_rates(d, e, phi, t, 1e-12);
    const coverage::Evaluation plus = coverage::evaluate(d, *phi.at(t + h), f);
    const coverage::Evaluation minus = coverage::evaluate(d, *phi.at(t - h), f);
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Vec2 fd = (plus.centroid_W[i] - minus.centroid_W[i]) / (2 * h);
      EXPECT_NEAR(rates[i].x(), fd.x(), 1e-6 * (1 + fd.norm())) << "k " << k << " agent " << i;
      EXPECT_NEAR(rates[i].y(), fd.y(), 1e-6 * (1 + fd.norm())) << "k " << k << " agent " << i;
    }
  }
}

// The target: one Gaussian (sigma 0.12) crossing the unit square at speed 0.06; 12 agents at
// order 2, centroid-type laws at gain 2, rk4 at dt 0.2 to t = 4.
struct Target {
  MovingGaussianMixture phi = [] {
    MovingGaussianComponent c;
    c.start = GaussianComponent{1.0, Vec2(0.3, 0.45), cov(0.0144, 0.0, 0.0144)};
    c.velocity = Vec2(0.06, 0.01);
    return MovingGaussianMixture({c});
  }();
  SumSqCost f;
  control::Problem problem(control::Law law, int terms = 0) const {
    control::Problem p{control_unit_square(), 2, nullptr, &f, {}};
    p.controller.law = law;
    p.controller.tracking_terms = terms;
    p.controller.gain = 2.0;
    p.density_over_time = &phi;
    return p;
  }
};

// The frozen-time optimum at t: phi(., t) held fixed, the centroid law from `from` until it
// settles (euler, K dt = 0.5: Lloyd-like steps).
double frozen_optimum(const Target& target, double t, const Points& from) {
  const auto phi_t = target.phi.at(t);
  control::Problem p{control_unit_square(), 2, phi_t.get(), &target.f, {}};
  p.controller.law = control::Law::centroid;
  p.controller.gain = 2.0;
  control::IntegratorOptions in;
  in.method = control::Method::euler;
  in.dt = 0.25;
  in.t_end = 40.0;
  in.tolerance = 1e-6;
  return control::simulate(p, from, in).H_final;
}

TEST(MovingTarget, TrackingLawStaysNearTheFrozenOptimumWhileThePlainLawLags) {
  const Target target;
  // Start at the optimum of phi(., 0).
  const auto phi0 = target.phi.at(0.0);
  control::Problem settle{control_unit_square(), 2, phi0.get(), &target.f, {}};
  settle.controller.law = control::Law::centroid;
  settle.controller.gain = 2.0;
  control::IntegratorOptions in0;
  in0.method = control::Method::euler;
  in0.dt = 0.25;
  in0.t_end = 40.0;
  in0.tolerance = 1e-6;
  const Points start = control::simulate(settle, paper_agents(5, 12), in0).final_positions;

  control::IntegratorOptions in;
  in.method = control::Method::rk4;
  in.dt = 0.2;
  // Sanitizer builds: to t = 2 only, where the plain law's lag is the smallest multiple of the
  // tracking law's gap (30x against 45x at t = 4), so the closer call of the two.
  in.t_end = full_or_sanitized(4.0, 2.0);
  const std::vector<double> checks = kSanitizedBuild ? std::vector<double>{2.0} : std::vector<double>{2.0, 4.0};
  // 0: the plain centroid law; 1: tracking, zeroth order; 2: tracking, 3 Neumann terms.
  std::vector<double> gap[3];
  for (int law = 0; law < 3; ++law) {
    const control::Problem p = target.problem(law == 0 ? control::Law::centroid : control::Law::tracking,
                                              law == 2 ? 3 : 0);
    control::simulate(p, start, in, {}, [&](const control::StepState& s) {
      for (double c : checks) {
        if (std::abs(s.t - c) < 1e-9) {
          const double best = frozen_optimum(target, s.t, s.positions);
          gap[law].push_back((s.H - best) / best);
        }
      }
      return true;
    });
  }
  ASSERT_EQ(gap[0].size(), checks.size());
  ASSERT_EQ(gap[1].size(), checks.size());
  ASSERT_EQ(gap[2].size(), checks.size());
  for (std::size_t c = 0; c < checks.size(); ++c) {
    std::printf("t = %.0f: (H - H*)/H*  plain %.3e  tracking m=0 %.3e  tracking m=3 %.3e\n", checks[c],
                gap[0][c], gap[1][c], gap[2][c]);
    // The band (docs/mathematics.md, "Densities that move"): the tracking law with 3 terms
    // within 1% of the frozen optimum, the plain law more than 10 times farther; the zeroth
    // order in between.
    EXPECT_LT(gap[2][c], 1e-2);
    EXPECT_GT(gap[0][c], 10.0 * gap[2][c]);
    EXPECT_LT(gap[1][c], gap[0][c]);
    EXPECT_GT(gap[1][c], gap[2][c]);
  }
}

}  // namespace
}  // namespace hovcov::test
