// SPDX-License-Identifier: GPL-3.0-or-later
// Invariants of coverage::evaluate: masses tile Q, sum_i M_W = k * mass(Q), exact closed forms on
// shapes with known moments, error estimates and accuracy control, bad options.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "coverage_test_helpers.hpp"
#include "hovcov/coverage/evaluate.hpp"
#include "hovcov/error.hpp"

namespace hovcov::test {
namespace {

// Integral of phi over the unit square, independently (tensor Gauss on a fine grid for smooth phi).
double total_mass(DensityKind dk) {
  switch (dk) {
    case DensityKind::uniform: return 1.0;
    case DensityKind::raster: {
      double s = 0;
      for (double v : test_raster_grid().values) s += v / 64;
      return s;
    }
    default: {
      const auto phi = make_density(dk);
      const double x5[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831, 0.9061798459386640};
      const double w5[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889, 0.4786286704993665, 0.2369268850561891};
      const int N = 64;
      double s = 0;
      for (int a = 0; a < N; ++a)
        for (int b = 0; b < N; ++b)
          for (int i = 0; i < 5; ++i)
            for (int j = 0; j < 5; ++j)
              s += w5[i] * w5[j] / (4.0 * N * N) *
                   phi->value(Vec2((a + 0.5 * (1 + x5[i])) / N, (b + 0.5 * (1 + x5[j])) / N));
      return s;
    }
  }
}

TEST(Evaluate, MassesTileTheRegion) {
  for (DensityKind dk : all_density_kinds()) {
    const auto phi = make_density(dk);
    const double mass_q = total_mass(dk);
    for (CostKind ck : {CostKind::sum_sq, CostKind::pnorm})
      for (int k = 1; k <= 3; ++k) {
        const auto cost = make_test_cost(ck);
        const OrderKDiagram diagram(random_agents(15, 91), unit_square(), k);
        const auto ev = coverage::evaluate(diagram, *phi, *cost);
        ASSERT_EQ(ev.gradient.size(), 15u);
        ASSERT_EQ(ev.cell_mass.size(), diagram.cells().size());
        double cells = 0, w = 0, h = 0;
        for (std::size_t c = 0; c < ev.cell_mass.size(); ++c) {
          cells += ev.cell_mass[c];
          h += ev.cell_H[c];
        }
        for (double m : ev.mass_W) w += m;
        EXPECT_NEAR(cells, mass_q, 1e-11 * mass_q) << to_string(dk);
        EXPECT_NEAR(w, k * cells, 1e-12 * w);
        EXPECT_NEAR(h, ev.H, 1e-14 * std::abs(ev.H));
        EXPECT_TRUE(ev.stats.converged());
      }
  }
}

// One agent per corner of the square and k = 1: four quarter squares whose moments are known.
TEST(Evaluate, ClosedFormOnQuarters) {
  const Points p{{0.25, 0.25}, {0.75, 0.25}, {0.75, 0.75}, {0.25, 0.75}};
  const OrderKDiagram diagram(p, unit_square(), 1);
  const auto ev = coverage::evaluate(diagram, UniformDensity(), SumSqCost());
  // Each quarter: integral of |q - centre|^2 = 2 * (1/2)^4 / 12; H = 1/2 * 4 * that.
  EXPECT_NEAR(ev.H, 0.5 * 4 * 2 * std::pow(0.5, 4) / 12, 1e-16);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_NEAR(ev.mass_W[i], 0.25, 1e-16);
    EXPECT_LT((ev.centroid_W[i] - p[i]).norm(), 1e-15);
    EXPECT_LT(ev.gradient[i].norm(), 1e-16);
  }
  // sum, k = 1, same layout: integral of |q - p| over a square of side 1/2 about its centre is
  // 4 * corner_rect(1/4, 1/4) = (1/4)^3 * 4 * (2 sqrt 2 + 2 ln(1 + sqrt 2)) / 6.
  const auto ev_sum = coverage::evaluate(diagram, UniformDensity(), SumCost());
  const double s2 = std::sqrt(2.0);
  const double quarter = std::pow(0.25, 3) * 4 * (2 * s2 + 2 * std::log(1 + s2)) / 6;
  EXPECT_NEAR(ev_sum.H, 4 * quarter, 1e-12 * ev_sum.H);
  EXPECT_LT(max_abs(ev_sum.gradient), 1e-12);
}

TEST(Evaluate, AccuracyFollowsRelTol) {
  const auto phi = make_density(DensityKind::gaussian);
  const auto cost = make_test_cost(CostKind::max);
  const OrderKDiagram diagram(random_agents(10, 93), unit_square(), 2);
  coverage::EvaluateOptions fine;
  fine.rel_tol = 1e-14;
  const auto ref = coverage::evaluate(diagram, *phi, *cost, fine);
  long previous = 0;
  for (double tol : {1e-4, 1e-6, 1e-8, 1e-10, 1e-12}) {
    coverage::EvaluateOptions o;
    o.rel_tol = tol;
    const auto ev = coverage::evaluate(diagram, *phi, *cost, o);
    const double err = std::abs(ev.H - ref.H);
    std::printf("[ accuracy ] rel_tol=%.0e  |H - H_ref|/H=%.2e  estimate/H=%.2e  evaluations=%ld\n", tol,
                err / ref.H, ev.error.H / ref.H, ev.stats.evaluations);
    EXPECT_LE(err, std::max(ev.error.H, 1e-15 * ref.H));  // the estimate bounds the true error
    EXPECT_LE(ev.error.H, 2 * tol * ref.H);
    EXPECT_GE(ev.stats.evaluations, previous);
    previous = ev.stats.evaluations;
  }
}

TEST(Evaluate, UnconvergedIsReportedNotThrown) {
  const OrderKDiagram diagram(random_agents(6, 95), unit_square(), 2);
  coverage::EvaluateOptions o;
  o.rel_tol = 0;
  o.max_elements_per_cell = 30;
  const auto ev = coverage::evaluate(diagram, *make_density(DensityKind::gaussian), SumCost(), o);
  EXPECT_FALSE(ev.stats.converged());
  EXPECT_TRUE(std::isfinite(ev.H));
}

TEST(Evaluate, RejectsBadOptions) {
  const OrderKDiagram diagram(random_agents(5, 97), unit_square(), 2);
  const UniformDensity u;
  const SumCost cost;
  auto with = [](auto set) {
    coverage::EvaluateOptions o;
    set(o);
    return o;
  };
  EXPECT_THROW(coverage::evaluate(diagram, u, cost, with([](auto& o) { o.rel_tol = -1; })), InvalidInput);
  EXPECT_THROW(coverage::evaluate(diagram, u, cost, with([](auto& o) { o.rel_tol = std::nan(""); })), InvalidInput);
  EXPECT_THROW(coverage::evaluate(diagram, u, cost, with([](auto& o) { o.threads = -2; })), InvalidInput);
  EXPECT_THROW(coverage::evaluate(diagram, u, cost, with([](auto& o) { o.max_elements_per_cell = 0; })), InvalidInput);
  EXPECT_THROW(coverage::evaluate(diagram, u, cost, with([](auto& o) { o.low_degree = 11; o.high_degree = 11; })), InvalidInput);
  EXPECT_THROW(coverage::evaluate(diagram, u, cost, with([](auto& o) { o.high_degree = 99; })), InvalidInput);
  EXPECT_THROW(coverage::evaluate(diagram, u, cost, with([](auto& o) { o.low_degree = 0; })), InvalidInput);
}

}  // namespace
}  // namespace hovcov::test
