// SPDX-License-Identifier: GPL-3.0-or-later
// Extreme inputs for coverage::evaluate (issue 7): tiny and huge scales, agents 1e-13 apart or
// collocated, and a density that is zero on most of Q (cells of zero mass). Each test says in one
// line what a user sees. Expected values come from scaling laws and the documented conventions
// (evaluate.hpp), never from a previous run.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "hovcov/cost/pnorm.hpp"
#include "hovcov/cost/sum_sq.hpp"
#include "hovcov/coverage/evaluate.hpp"
#include "hovcov/density/function_density.hpp"
#include "hovcov/density/uniform_density.hpp"
#include "hovcov/voronoi/order_k_diagram.hpp"
#include "support/configurations.hpp"

namespace hovcov::test {
namespace {

const Points unit_square{{0, 0}, {1, 0}, {1, 1}, {0, 1}};

void expect_finite(const coverage::Evaluation& e) {
  EXPECT_TRUE(std::isfinite(e.H));
  for (const Vec2& g : e.gradient) EXPECT_TRUE(g.allFinite());
  for (double m : e.mass_W) EXPECT_TRUE(std::isfinite(m));
  for (const Vec2& c : e.centroid_W) EXPECT_TRUE(c.allFinite());
  for (const Vec2& c : e.cell_mass_centroid) EXPECT_TRUE(c.allFinite());
}

// User sees: H scales as it should with the coordinates: x s^4 for sum_sq (area s^2 times
// squared distance s^2), x s^3 for pnorm (f is 1-homogeneous in the distances), gradients one
// power of s lower, at s = 1e-6 and 1e6, exact and adaptive alike.
TEST(ExtremeInputs, CostScalesWithTheCoordinates) {
  const Points sites = random_sites_in(unit_square, 12, 3);
  const UniformDensity phi;
  const SumSqCost sum_sq;
  const PNormCost pnorm(4.0);
  const OrderKDiagram unit(sites, ConvexPolygon(unit_square), 2);
  for (const bool closed : {true, false}) {
    coverage::EvaluateOptions opt;
    opt.closed_forms = closed;
    const coverage::Evaluation e1 = coverage::evaluate(unit, phi, sum_sq, opt);
    const coverage::Evaluation p1 = coverage::evaluate(unit, phi, pnorm, opt);
    for (double s : {1e-6, 1e6}) {
      SCOPED_TRACE(s);
      const OrderKDiagram d(scaled(sites, s), ConvexPolygon(scaled(unit_square, s)), 2);
      const coverage::Evaluation e = coverage::evaluate(d, phi, sum_sq, opt);
      const coverage::Evaluation p = coverage::evaluate(d, phi, pnorm, opt);
      expect_finite(e);
      expect_finite(p);
      EXPECT_NEAR(e.H / std::pow(s, 4), e1.H, 1e-8 * e1.H);
      EXPECT_NEAR(p.H / std::pow(s, 3), p1.H, 1e-6 * p1.H);
      for (std::size_t i = 0; i < sites.size(); ++i) {
        EXPECT_NEAR((e.gradient[i] / std::pow(s, 3) - e1.gradient[i]).norm(), 0.0, 1e-7 * e1.H);
        EXPECT_NEAR((p.gradient[i] / std::pow(s, 2) - p1.gradient[i]).norm(), 0.0, 1e-5 * p1.H);
        EXPECT_NEAR(e.mass_W[i] / (s * s), e1.mass_W[i], 1e-9);
      }
    }
  }
}

// User sees: agents 1e-13 apart and agents collocated give a finite H and finite gradients; a
// collocated pair has the same W and so the same sum_sq gradient M (p - C).
TEST(ExtremeInputs, NearAndExactlyCoincidentAgentsStayFinite) {
  Points sites = random_sites_in(unit_square, 6, 19);
  sites.push_back(sites[0] + Vec2(1e-13, 0));
  sites.push_back(sites[1]);
  sites.push_back(sites[1]);
  const UniformDensity phi;
  const SumSqCost sum_sq;
  const PNormCost pnorm(4.0);
  for (int k : {1, 2, 3}) {
    SCOPED_TRACE(k);
    const OrderKDiagram d(sites, ConvexPolygon(unit_square), k);
    const coverage::Evaluation e = coverage::evaluate(d, phi, sum_sq);
    const coverage::Evaluation p = coverage::evaluate(d, phi, pnorm);
    expect_finite(e);
    expect_finite(p);
    for (std::size_t i = 0; i < sites.size(); ++i) {
      const Vec2 expected = e.mass_W[i] * (sites[i] - e.centroid_W[i]);
      EXPECT_NEAR((e.gradient[i] - expected).norm(), 0.0, 1e-12);
    }
  }
  const Points together(5, Vec2(0.5, 0.25));
  const OrderKDiagram d(together, ConvexPolygon(unit_square), 2);
  const coverage::Evaluation p = coverage::evaluate(d, phi, pnorm);
  expect_finite(p);
}

// User sees: where phi = 0 (here on 97% of Q) cells have zero mass, and then, as documented,
// the cell's mass centroid is its geometric centroid, an agent's C_W is the area-weighted
// geometric centroid of W_i and its sum_sq gradient is 0: finite, never NaN.
TEST(ExtremeInputs, DensityZeroOnMostOfTheRegion) {
  const Vec2 hot(0.1, 0.1);
  const auto phi = make_function_density([hot](const Vec2& q) {
    const double r2 = (q - hot).squaredNorm() / 0.01;  // a bump of radius 0.1
    return r2 < 1 ? (1 - r2) * (1 - r2) : 0.0;
  });
  const Points sites = random_sites_in(unit_square, 20, 29);
  for (int k : {1, 2}) {
    SCOPED_TRACE(k);
    const OrderKDiagram d(sites, ConvexPolygon(unit_square), k);
    const coverage::Evaluation e = coverage::evaluate(d, phi, SumSqCost());
    expect_finite(e);
    int zero_cells = 0;
    for (std::size_t c = 0; c < d.cells().size(); ++c) {
      const OrderKCell& cell = d.cells()[c];
      double far = 1e9;  // nearest corner of the cell to the bump's centre, a lower bound
      bool holds_centre = true;
      for (std::size_t v = 0; v < cell.polygon.size(); ++v) {
        const Vec2 a = cell.polygon[v], b = cell.polygon[(v + 1) % cell.polygon.size()];
        const Vec2 ab = b - a;
        const double t = std::clamp((hot - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
        far = std::min(far, (a + t * ab - hot).norm());
        if (ab.x() * (hot - a).y() - ab.y() * (hot - a).x() < 0) holds_centre = false;
      }
      if (holds_centre || far < 0.1) continue;  // touches the bump
      ++zero_cells;
      EXPECT_EQ(e.cell_mass[c], 0.0);
      EXPECT_NEAR((e.cell_mass_centroid[c] - cell.centroid).norm(), 0.0, 1e-12);
    }
    EXPECT_GT(zero_cells, 5);
    for (int i = 0; i < d.num_sites(); ++i) {
      const auto ui = static_cast<std::size_t>(i);
      if (e.mass_W[ui] != 0.0) continue;
      Vec2 moment = Vec2::Zero();
      double area = 0;
      for (int c : d.cells_of(i)) {
        const OrderKCell& cell = d.cells()[static_cast<std::size_t>(c)];
        moment += cell.area * cell.centroid;
        area += cell.area;
      }
      EXPECT_NEAR((e.centroid_W[ui] - moment / area).norm(), 0.0, 1e-12);
      EXPECT_EQ(e.gradient[ui], Vec2::Zero());
    }
  }
}

}  // namespace
}  // namespace hovcov::test
