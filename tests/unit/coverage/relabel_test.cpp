// SPDX-License-Identifier: GPL-3.0-or-later
// Relabelling the agents permutes the per-agent outputs and the cells, and changes nothing else.
#include <algorithm>
#include <map>
#include <random>

#include <gtest/gtest.h>

#include "coverage_test_helpers.hpp"
#include "hovcov/coverage/evaluate.hpp"

namespace hovcov::test {
namespace {

TEST(Relabelling, PermutesOutputs) {
  coverage::EvaluateOptions o;
  o.rel_tol = 1e-12;
  std::mt19937_64 rng(61);
  for (DensityKind dk : all_density_kinds()) {
    const auto phi = make_density(dk);
    for (CostKind ck : all_cost_kinds())
      for (int k = 1; k <= 3; ++k) {
        if (!cost_accepts(ck, k)) continue;
        SCOPED_TRACE(to_string(ck) + " " + to_string(dk) + " k=" + std::to_string(k));
        const auto cost = make_test_cost(ck);
        const Points p = random_agents(7, 62u + static_cast<unsigned>(k));
        std::vector<int> perm(p.size());  // new label of old agent i: perm[i]
        std::iota(perm.begin(), perm.end(), 0);
        std::shuffle(perm.begin(), perm.end(), rng);
        Points q(p.size());
        for (std::size_t i = 0; i < p.size(); ++i) q[static_cast<std::size_t>(perm[i])] = p[i];
        const OrderKDiagram dp(p, unit_square(), k), dq(q, unit_square(), k);
        const auto a = coverage::evaluate(dp, *phi, *cost, o);
        const auto b = coverage::evaluate(dq, *phi, *cost, o);
        EXPECT_NEAR(a.H, b.H, 1e-12 * std::abs(a.H));
        const double gs = max_abs(a.gradient);
        for (std::size_t i = 0; i < p.size(); ++i) {
          const auto j = static_cast<std::size_t>(perm[i]);
          EXPECT_LT((a.gradient[i] - b.gradient[j]).cwiseAbs().maxCoeff(), 1e-11 * gs);
          EXPECT_NEAR(a.mass_W[i], b.mass_W[j], 1e-12 * a.mass_W[i] + 1e-300);
          EXPECT_LT((a.centroid_W[i] - b.centroid_W[j]).cwiseAbs().maxCoeff(), 1e-12);
        }
        // Cells: the same sets T up to the relabelling, with the same mass and centroid.
        std::map<std::vector<int>, std::size_t> index_b;
        for (std::size_t c = 0; c < dq.cells().size(); ++c) index_b[dq.cells()[c].sites] = c;
        ASSERT_EQ(dp.cells().size(), dq.cells().size());
        for (std::size_t c = 0; c < dp.cells().size(); ++c) {
          std::vector<int> t;
          for (int s : dp.cells()[c].sites) t.push_back(perm[static_cast<std::size_t>(s)]);
          std::sort(t.begin(), t.end());
          ASSERT_TRUE(index_b.count(t));
          const std::size_t cb = index_b[t];
          EXPECT_NEAR(a.cell_mass[c], b.cell_mass[cb], 1e-13);
          EXPECT_NEAR(a.cell_H[c], b.cell_H[cb], 1e-12 * std::abs(a.H));
          EXPECT_LT((a.cell_mass_centroid[c] - b.cell_mass_centroid[cb]).cwiseAbs().maxCoeff(), 1e-12);
        }
      }
  }
}

}  // namespace
}  // namespace hovcov::test
