// SPDX-License-Identifier: GPL-3.0-or-later
// Bitwise identical results for 1, 2, 3 threads and the default arena; the sums over cells and
// agents taken in the documented fixed order (so no thread-dependent split can slip in).
#include <algorithm>
#include <cstring>

#include <gtest/gtest.h>

#include "coverage_test_helpers.hpp"
#include "hovcov/coverage/coverage_config.hpp"
#include "hovcov/coverage/evaluate.hpp"

namespace hovcov::test {
namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool same_bits(const Vec2& a, const Vec2& b) { return same_bits(a.x(), b.x()) && same_bits(a.y(), b.y()); }
template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!same_bits(a[i], b[i])) return false;
  return true;
}

void expect_identical(const coverage::Evaluation& a, const coverage::Evaluation& b) {
  EXPECT_TRUE(same_bits(a.H, b.H));
  EXPECT_TRUE(same_bits(a.gradient, b.gradient));
  EXPECT_TRUE(same_bits(a.mass_W, b.mass_W));
  EXPECT_TRUE(same_bits(a.centroid_W, b.centroid_W));
  EXPECT_TRUE(same_bits(a.cell_H, b.cell_H));
  EXPECT_TRUE(same_bits(a.cell_mass, b.cell_mass));
  EXPECT_TRUE(same_bits(a.cell_mass_centroid, b.cell_mass_centroid));
  EXPECT_TRUE(same_bits(a.error.H, b.error.H));
  EXPECT_TRUE(same_bits(a.error.gradient, b.error.gradient));
  EXPECT_EQ(a.stats.evaluations, b.stats.evaluations);
  EXPECT_EQ(a.stats.elements, b.stats.elements);
}

TEST(Determinism, BitwiseIdenticalForAnyThreadCount) {
  for (DensityKind dk : all_density_kinds()) {
    const auto phi = make_density(dk);
    for (CostKind ck : {CostKind::sum_sq, CostKind::max, CostKind::bistatic_radar}) {
      const int k = ck == CostKind::max ? 3 : 2;
      // Enough cells that the closed forms run in parallel too.
      const int n = ck == CostKind::sum_sq ? 400 : 40;
      SCOPED_TRACE(to_string(ck) + " " + to_string(dk));
      const auto cost = make_test_cost(ck);
      const OrderKDiagram diagram(random_agents(n, 81), unit_square(), k);
      coverage::EvaluateOptions o;
      o.rel_tol = 1e-9;
      o.threads = 1;
      const auto one = coverage::evaluate(diagram, *phi, *cost, o);
      for (int threads : {2, 3, 0}) {
        o.threads = threads;
        expect_identical(one, coverage::evaluate(diagram, *phi, *cost, o));
      }
    }
  }
}

// Enough agents and cells that every pass (cells, their sums, agents) runs in parallel over
// many reduction chunks; the 2-thread run is repeated since the work stealing differs per run.
TEST(Determinism, BitwiseIdenticalWhenEveryPassIsParallel) {
  const std::size_t chunk = config::coverage_reduction_chunk;
  struct Case { DensityKind density; int n; };  // closed forms (uniform, raster), adaptive
  for (const Case& c : {Case{DensityKind::uniform, 2000}, Case{DensityKind::raster, 2000},
                        Case{DensityKind::gaussian, 600}}) {
    SCOPED_TRACE(to_string(c.density));
    const auto phi = make_density(c.density);
    const auto cost = make_test_cost(CostKind::sum_sq);
    const OrderKDiagram diagram(random_agents(c.n, 82), unit_square(), 2);
    ASSERT_GE(diagram.cells().size(), 4 * chunk);
    ASSERT_GE(static_cast<std::size_t>(c.n), config::coverage_parallel_min_closed_form_cells);
    coverage::EvaluateOptions o;
    o.rel_tol = 1e-8;
    o.threads = 1;
    const auto one = coverage::evaluate(diagram, *phi, *cost, o);
    for (int threads : {2, 2, 2, 3, 0}) {
      o.threads = threads;
      expect_identical(one, coverage::evaluate(diagram, *phi, *cost, o));
    }
  }
}

// H sums the cells in fixed chunks of config::coverage_reduction_chunk (each in cell order, then
// the chunks in order), M_W[i] the cells of P_i in ascending order (evaluate.hpp, "Determinism").
// Recomputed here from the per-cell outputs: a reduction that split by thread would differ.
TEST(Determinism, SumsRunInTheDocumentedOrder) {
  const std::size_t chunk = config::coverage_reduction_chunk;
  const auto cost = make_test_cost(CostKind::sum_sq);
  const OrderKDiagram diagram(random_agents(2000, 83), unit_square(), 3);
  for (DensityKind dk : {DensityKind::uniform, DensityKind::raster}) {
    SCOPED_TRACE(to_string(dk));
    const auto phi = make_density(dk);
    for (int threads : {1, 2}) {
      coverage::EvaluateOptions o;
      o.threads = threads;
      const auto ev = coverage::evaluate(diagram, *phi, *cost, o);
      const std::size_t nc = ev.cell_H.size();
      ASSERT_GT(nc, 4 * chunk);
      double H = 0.0, serial = 0.0;
      for (std::size_t begin = 0; begin < nc; begin += chunk) {
        double part = 0.0;
        for (std::size_t c = begin; c < std::min(nc, begin + chunk); ++c) part += ev.cell_H[c];
        H += part;
      }
      for (double h : ev.cell_H) serial += h;
      EXPECT_TRUE(same_bits(ev.H, H)) << ev.H << " vs " << H;
      EXPECT_NEAR(ev.H, serial, 1e-13 * serial);
      for (int i = 0; i < diagram.num_sites(); ++i) {
        double mass = 0.0;
        for (int c : diagram.cells_of(i)) mass += ev.cell_mass[static_cast<std::size_t>(c)];
        ASSERT_TRUE(same_bits(ev.mass_W[static_cast<std::size_t>(i)], mass)) << "agent " << i;
      }
    }
  }
}

}  // namespace
}  // namespace hovcov::test
