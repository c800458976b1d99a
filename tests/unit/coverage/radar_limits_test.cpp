// SPDX-License-Identifier: GPL-3.0-or-later
// The bistatic radar cost is finite everywhere: agents placed exactly on the reference's query
// points (Gauss nodes of its squares) and on Q's corners, pairs 1e-9 apart, and coincident pairs.
// All outputs are finite, -M_W <= contributions <= 0, and H agrees with the reference.
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "coverage_test_helpers.hpp"
#include "hovcov/coverage/evaluate.hpp"

namespace hovcov::test {
namespace {

void expect_finite(const coverage::Evaluation& ev) {
  EXPECT_TRUE(std::isfinite(ev.H));
  EXPECT_TRUE(std::isfinite(ev.error.H));
  for (const Vec2& g : ev.gradient) EXPECT_TRUE(g.allFinite());
  for (const Vec2& c : ev.centroid_W) EXPECT_TRUE(c.allFinite());
  for (double m : ev.mass_W) EXPECT_TRUE(std::isfinite(m));
  for (double h : ev.cell_H) EXPECT_TRUE(std::isfinite(h));
}

TEST(RadarLimits, FiniteOnQueryPointsAndAtTinySeparation) {
  const BistaticRadarCost radar(radar_K, radar_pfa);
  // A 4-point Gauss-Legendre node of the reference's base square [0, 1/32]^2 ... and others.
  const double g = 0.5 * (1 - 0.8611363115940526) / 32;
  const std::vector<std::pair<std::string, Points>> layouts{
      {"on reference nodes and corners",
       {{g, g}, {0.5 + g, 0.25 + g}, {0, 0}, {1, 1}, {0.75 + g, 0.5 + g}, {0.25 + g, 0.75 + g}}},
      {"pair 1e-9 apart", {{0.3, 0.3}, {0.3 + 1e-9, 0.3}, {0.7, 0.6}, {0.2, 0.8}, {0.8, 0.2}}},
      {"pair 1e-9 apart on a corner", {{0, 0}, {1e-9, 0}, {0.5, 0.5}, {0.9, 0.2}}},
      {"coincident pair", {{0.4, 0.6}, {0.4, 0.6}, {0.7, 0.3}, {0.1, 0.1}}},
  };
  const UniformDensity uniform;
  const GaussianMixture mixture = test_mixture();
  const std::vector<const Density*> densities{&uniform, &mixture};
  // The cases are independent and the reference is serial: compute them on every core, check
  // them afterwards in order.
  const int cases = static_cast<int>(layouts.size() * densities.size());
  std::vector<std::optional<coverage::Evaluation>> evs(static_cast<std::size_t>(cases));
  std::vector<Reference> refs(static_cast<std::size_t>(cases));
  run_jobs_in_parallel(cases, [&](int job) {
    const auto c = static_cast<std::size_t>(job);
    const Points& p = layouts[c / densities.size()].second;
    const Density* phi = densities[c % densities.size()];
    evs[c] = coverage::evaluate(OrderKDiagram(p, unit_square(), 2), *phi, radar);
    refs[c] = reference_integration(
        p, 2, [&](const Vec2& q) { return phi->value(q); }, radar, Vec2(0, 0), Vec2(1, 1), 32, 7);
  });
  for (std::size_t c = 0; c < static_cast<std::size_t>(cases); ++c) {
    const std::string& name = layouts[c / densities.size()].first;
    SCOPED_TRACE(name);
    const coverage::Evaluation& ev = *evs[c];
    const Reference& ref = refs[c];
    expect_finite(ev);
    EXPECT_TRUE(ev.stats.converged());
    for (std::size_t cell = 0; cell < ev.cell_H.size(); ++cell) {
      EXPECT_LE(ev.cell_H[cell], 0.0);
      EXPECT_GE(ev.cell_H[cell], -ev.cell_mass[cell] * (1 + 1e-12));
    }
    EXPECT_TRUE(std::isfinite(ref.H));
    const double rel = std::abs(ev.H - ref.H) / std::abs(ref.H);
    std::printf("[ radar limits ] %-30s %-8s H=%.12f  reference rel diff %.2e (cost calls: %ld, reference %ld)\n", name.c_str(),
                c % densities.size() == 0 ? "uniform" : "mixture", ev.H, rel, ev.stats.evaluations, 16 * ref.leaves);
    EXPECT_LT(rel, 1e-6);
  }
}

TEST(RadarLimits, NeedsOrderTwo) {
  const BistaticRadarCost radar(radar_K, radar_pfa);
  const UniformDensity u;
  const Points p = random_agents(5, 71);
  EXPECT_THROW(coverage::evaluate(OrderKDiagram(p, unit_square(), 1), u, radar), InvalidInput);
  EXPECT_THROW(coverage::evaluate(OrderKDiagram(p, unit_square(), 3), u, radar), InvalidInput);
}

}  // namespace
}  // namespace hovcov::test
