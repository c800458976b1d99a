// SPDX-License-Identifier: GPL-3.0-or-later
// A raster that is constant over Q gives the same results as the uniform density: the exact
// pixel clipping (sum_sq) and the pixel-piece quadrature (other costs) against polygon moments and
// the uniform quadrature. Both a raster exactly on Q and one larger than Q, whose pixel edges cut
// the cells anywhere, are tried.
#include <gtest/gtest.h>

#include "coverage_test_helpers.hpp"
#include "hovcov/coverage/evaluate.hpp"

namespace hovcov::test {
namespace {

RasterGrid constant_grid(int w, int h, Vec2 lower, Vec2 upper, double c) {
  RasterGrid g;
  g.width = w;
  g.height = h;
  g.lower = lower;
  g.upper = upper;
  g.values.assign(static_cast<std::size_t>(w * h), c);
  return g;
}

TEST(ConstantRaster, EqualsUniformDensity) {
  const UniformDensity uniform;
  const RasterDensity on_q(constant_grid(16, 16, {0, 0}, {1, 1}, 1.0));
  const RasterDensity larger(constant_grid(13, 11, {-0.37, -0.21}, {1.29, 1.13}, 1.0));
  coverage::EvaluateOptions o;
  o.rel_tol = 1e-12;
  for (CostKind ck : all_cost_kinds())
    for (int k = 1; k <= 3; ++k) {
      if (!cost_accepts(ck, k)) continue;
      const auto cost = make_test_cost(ck);
      const Points p = random_agents(8, 51u + static_cast<unsigned>(k));
      const OrderKDiagram diagram(p, unit_square(), k);
      const auto u = coverage::evaluate(diagram, uniform, *cost, o);
      for (const RasterDensity* r : {&on_q, &larger}) {
        SCOPED_TRACE(to_string(ck) + " k=" + std::to_string(k) + (r == &on_q ? " raster on Q" : " larger raster"));
        const auto e = coverage::evaluate(diagram, *r, *cost, o);
        EXPECT_EQ(e.stats.method, ck == CostKind::sum_sq ? coverage::Quadrature::raster_moments
                                  : ck == CostKind::sum || ck == CostKind::max
                                      ? coverage::Quadrature::distance_moments
                                      : coverage::Quadrature::adaptive);
        EXPECT_NEAR(e.H, u.H, 1e-11 * std::abs(u.H));
        EXPECT_LT(max_abs_diff(e.gradient, u.gradient), 1e-11 * max_abs(u.gradient));
        EXPECT_LT(max_abs_diff(e.centroid_W, u.centroid_W), 1e-12);
        for (std::size_t i = 0; i < p.size(); ++i) EXPECT_NEAR(e.mass_W[i], u.mass_W[i], 1e-12);
        for (std::size_t c = 0; c < diagram.cells().size(); ++c) {
          EXPECT_NEAR(e.cell_mass[c], u.cell_mass[c], 1e-12);
          EXPECT_NEAR(e.cell_mass[c], diagram.cells()[c].area, 1e-12);
        }
      }
    }
}

// A raster that is 0 over part of Q: zero-mass cells get their geometric centroid, and the
// masses match the exact pixel areas.
TEST(ConstantRaster, ZeroMassCellsUseTheGeometricCentroid) {
  // phi = 1 on the left quarter x < 1/4, 0 elsewhere.
  RasterGrid g = constant_grid(4, 1, {0, 0}, {1, 1}, 0.0);
  g.values[0] = 1.0;
  const RasterDensity phi(g);
  const Points p{{0.1, 0.5}, {0.6, 0.5}, {0.8, 0.2}, {0.8, 0.8}};  // cell 0 contains x < 0.3
  const OrderKDiagram diagram(p, unit_square(), 1);
  for (CostKind ck : {CostKind::sum_sq, CostKind::sum}) {
    const auto cost = make_test_cost(ck);
    const auto ev = coverage::evaluate(diagram, phi, *cost);
    double total = 0;
    for (std::size_t c = 0; c < diagram.cells().size(); ++c) {
      total += ev.cell_mass[c];
      if (ev.cell_mass[c] == 0) {
        EXPECT_EQ(ev.cell_mass_centroid[c], diagram.cells()[c].centroid);
      }
    }
    EXPECT_NEAR(total, 0.25, 1e-14);
    for (int i = 1; i < 4; ++i) {
      EXPECT_EQ(ev.mass_W[static_cast<std::size_t>(i)], 0.0);
      // k = 1: W_i is one cell, so its area-weighted geometric centroid is that cell's.
      EXPECT_LT((ev.centroid_W[static_cast<std::size_t>(i)] - diagram.cells()[static_cast<std::size_t>(i)].centroid).norm(), 1e-15);
      EXPECT_EQ(ev.gradient[static_cast<std::size_t>(i)], Vec2::Zero());
    }
    EXPECT_NEAR(ev.mass_W[0], 0.25, 1e-14);
    EXPECT_NEAR(ev.centroid_W[0].x(), 0.125, 1e-14);
    EXPECT_NEAR(ev.centroid_W[0].y(), 0.5, 1e-14);
  }
}

}  // namespace
}  // namespace hovcov::test
