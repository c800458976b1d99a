// Bitwise identical results for 1, 2, 3 threads and the default arena.
#include <cstring>

#include <gtest/gtest.h>

#include "coverage_test_helpers.hpp"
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

}  // namespace
}  // namespace hovcov::test
