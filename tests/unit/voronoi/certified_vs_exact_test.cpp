// SPDX-License-Identifier: GPL-3.0-or-later
// The certified double fast path and the Epeck path must give the same diagram; random inputs
// must actually take the fast path and exactly degenerate ones the exact path.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "../../../src/voronoi/k_set_construction.hpp"
#include "hovcov/geometry/convex_polygon.hpp"
#include "hovcov/voronoi/order_k_diagram.hpp"

namespace hovcov {
namespace {

Points random_sites(int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Points p(n);
  for (auto& q : p) q = Vec2(u(rng), u(rng));
  return p;
}

TEST(CertifiedVsExact, SameCellsPolygonsAndAdjacency) {
  const ConvexPolygon square({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  // The last trials are large enough for many cells to lie inside Q, where the fast path takes
  // its candidates from the neighbouring cells rather than from the Delaunay rule.
  for (int trial = 0; trial < 42; ++trial) {
    const int n = trial < 40 ? 5 + trial * 3 : 300;
    const int k = trial < 40 ? 1 + trial % 5 : 4 + trial % 2;
    if (k >= n) continue;
    const Points sites = random_sites(n, 1000 + trial);
    const auto fast = detail::build_order_k(sites, square.vertices(), k, detail::BuildSettings{});
    EXPECT_EQ(fast.stats.exact_levels, 0) << "n=" << n << " k=" << k << ": " << fast.stats.fallback_reason;
    detail::BuildSettings force_exact;
    force_exact.force_exact = true;
    const auto exact = detail::build_order_k(sites, square.vertices(), k, force_exact);
    EXPECT_EQ(exact.stats.certified_levels, 0);
    ASSERT_EQ(fast.cells.size(), exact.cells.size()) << "n=" << n << " k=" << k;
    for (std::size_t c = 0; c < fast.cells.size(); ++c) {
      ASSERT_EQ(fast.cells[c].sites, exact.cells[c].sites);
      ASSERT_EQ(fast.cells[c].polygon.size(), exact.cells[c].polygon.size());
      const auto& a = fast.cells[c].polygon;
      const auto& b = exact.cells[c].polygon;
      // Same corners, possibly starting at a different one.
      std::size_t shift = 0;
      for (std::size_t s = 0; s < b.size(); ++s)
        if ((b[s] - a[0]).norm() < (b[shift] - a[0]).norm()) shift = s;
      for (std::size_t i = 0; i < a.size(); ++i)
        EXPECT_LE((a[i] - b[(i + shift) % b.size()]).norm(), 1e-13) << "cell " << c << " vertex " << i;
    }
    EXPECT_EQ(fast.adjacency, exact.adjacency) << "n=" << n << " k=" << k;
  }
}

TEST(CertifiedVsExact, DegenerateGridFallsBackToExact) {
  const ConvexPolygon square({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  Points grid;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) grid.emplace_back(0.125 + 0.25 * i, 0.125 + 0.25 * j);
  EXPECT_GT(detail::build_order_k(grid, square.vertices(), 2, detail::BuildSettings{}).stats.exact_levels, 0);
}

}  // namespace
}  // namespace hovcov

namespace hovcov {
namespace {

// Bit-identical outputs for the same input, whatever ran before (CGAL's range insertion shuffles
// with a global generator; the construction must not depend on it).
TEST(Determinism, RepeatedBuildsAreBitIdentical) {
  const ConvexPolygon square({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  for (int k : {1, 2, 4}) {
    const Points sites = random_sites(800, 77 + k);
    const OrderKDiagram first(sites, square, k);
    const OrderKDiagram other(random_sites(500, 5), square, k);  // disturbs any global state
    const OrderKDiagram again(sites, square, k);
    ASSERT_EQ(first.cells().size(), again.cells().size());
    for (std::size_t c = 0; c < first.cells().size(); ++c) {
      const auto& a = first.cells()[c];
      const auto& b = again.cells()[c];
      ASSERT_EQ(a.sites, b.sites);
      ASSERT_EQ(a.polygon.size(), b.polygon.size());
      for (std::size_t i = 0; i < a.polygon.size(); ++i) ASSERT_TRUE(a.polygon[i] == b.polygon[i]);
      ASSERT_EQ(std::memcmp(&a.area, &b.area, sizeof(double)), 0);
      ASSERT_TRUE(a.centroid == b.centroid);
    }
    ASSERT_EQ(first.adjacency(), again.adjacency());
  }
}

}  // namespace
}  // namespace hovcov
