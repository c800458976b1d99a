// SPDX-License-Identifier: GPL-3.0-or-later
// Self-tests of the brute-force oracle (tests/support/brute_force_oracle.hpp) on hand-computed
// cases and on random inputs (exact tiling, symmetric adjacency, brute-force point location).
#include "support/brute_force_oracle.hpp"

#include <gtest/gtest.h>

#include <random>
#include <set>
#include <stdexcept>

#include "support/configurations.hpp"
#include "voronoi_test_helpers.hpp"

namespace hovcov::test {
namespace {

const Points kUnitSquare = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};

// Hand-computed values are exact dyadic rationals, so 1e-15 leaves only the final rounding.
constexpr double kTol = 1e-15;

std::vector<std::vector<int>> subsets_of(const OracleDiagram& d) {
  std::vector<std::vector<int>> out;
  for (const OracleCell& c : d.cells) out.push_back(c.sites);
  return out;
}

std::set<std::pair<int, int>> adjacent_pairs(const OracleDiagram& d) {
  std::set<std::pair<int, int>> out;
  for (std::size_t a = 0; a < d.adjacency.size(); ++a) {
    for (int b : d.adjacency[a]) out.insert({static_cast<int>(a), b});
  }
  return out;
}

void expect_point(const Vec2& got, double x, double y) {
  EXPECT_NEAR(got.x(), x, kTol);
  EXPECT_NEAR(got.y(), y, kTol);
}

TEST(BruteForceOracle, TwoSitesOrderOneSplitTheSquareInHalves) {
  const OracleDiagram d = brute_force_order_k({{0.25, 0.5}, {0.75, 0.5}}, kUnitSquare, 1);
  ASSERT_EQ(subsets_of(d), (std::vector<std::vector<int>>{{0}, {1}}));
  EXPECT_NEAR(d.cells[0].area, 0.5, kTol);
  EXPECT_NEAR(d.cells[1].area, 0.5, kTol);
  expect_point(d.cells[0].centroid, 0.25, 0.5);
  expect_point(d.cells[1].centroid, 0.75, 0.5);
  ASSERT_EQ(d.cells[0].polygon.size(), 4u);
  EXPECT_EQ(d.adjacency, (std::vector<std::vector<int>>{{1}, {0}}));
  EXPECT_TRUE(d.exact_areas_tile_region);
  // The left half is x <= 0.5: every vertex has x in {0, 0.5}.
  for (const Vec2& p : d.cells[0].polygon) EXPECT_TRUE(p.x() == 0.0 || p.x() == 0.5) << p.transpose();
}

TEST(BruteForceOracle, ClockwiseRegionIsAccepted) {
  const Points cw(kUnitSquare.rbegin(), kUnitSquare.rend());
  const OracleDiagram d = brute_force_order_k({{0.25, 0.5}, {0.75, 0.5}}, cw, 1);
  ASSERT_EQ(d.cells.size(), 2u);
  EXPECT_NEAR(d.cells[0].area, 0.5, kTol);
}

TEST(BruteForceOracle, ThreeCollinearSites) {
  // Sites on y = 0.5 at x = 0, 0.5, 1: order-1 bisectors x = 0.25 and x = 0.75.
  const Points sites = {{0, 0.5}, {0.5, 0.5}, {1, 0.5}};
  const OracleDiagram d1 = brute_force_order_k(sites, kUnitSquare, 1);
  ASSERT_EQ(subsets_of(d1), (std::vector<std::vector<int>>{{0}, {1}, {2}}));
  EXPECT_NEAR(d1.cells[0].area, 0.25, kTol);
  EXPECT_NEAR(d1.cells[1].area, 0.5, kTol);
  EXPECT_NEAR(d1.cells[2].area, 0.25, kTol);
  expect_point(d1.cells[0].centroid, 0.125, 0.5);
  expect_point(d1.cells[1].centroid, 0.5, 0.5);
  expect_point(d1.cells[2].centroid, 0.875, 0.5);
  // The outer strips do not touch.
  EXPECT_EQ(d1.adjacency, (std::vector<std::vector<int>>{{1}, {0, 2}, {1}}));
  // Order 2: {0,1} is x <= 0.5, {1,2} is x >= 0.5, {0,2} would need x <= 0.25 and x >= 0.75.
  const OracleDiagram d2 = brute_force_order_k(sites, kUnitSquare, 2);
  ASSERT_EQ(subsets_of(d2), (std::vector<std::vector<int>>{{0, 1}, {1, 2}}));
  EXPECT_NEAR(d2.cells[0].area, 0.5, kTol);
  expect_point(d2.cells[0].centroid, 0.25, 0.5);
  expect_point(d2.cells[1].centroid, 0.75, 0.5);
  EXPECT_EQ(d2.adjacency, (std::vector<std::vector<int>>{{1}, {0}}));
}

TEST(BruteForceOracle, CoincidentPairFollowsTheTieRule) {
  // p0 == p1: the lower index is closer, so {1} has no order-1 cell and {1,2} no order-2 cell.
  const Points sites = {{0.25, 0.5}, {0.25, 0.5}, {0.75, 0.5}};
  const OracleDiagram d1 = brute_force_order_k(sites, kUnitSquare, 1);
  ASSERT_EQ(subsets_of(d1), (std::vector<std::vector<int>>{{0}, {2}}));
  EXPECT_NEAR(d1.cells[0].area, 0.5, kTol);
  EXPECT_NEAR(d1.cells[1].area, 0.5, kTol);
  const OracleDiagram d2 = brute_force_order_k(sites, kUnitSquare, 2);
  ASSERT_EQ(subsets_of(d2), (std::vector<std::vector<int>>{{0, 1}, {0, 2}}));
  expect_point(d2.cells[0].centroid, 0.25, 0.5);
  expect_point(d2.cells[1].centroid, 0.75, 0.5);
  EXPECT_TRUE(d2.exact_areas_tile_region);
  // Swapping the copies' role: p1 == p2, so {2} never appears at order 1.
  const OracleDiagram e = brute_force_order_k({{0.75, 0.5}, {0.25, 0.5}, {0.25, 0.5}}, kUnitSquare, 1);
  EXPECT_EQ(subsets_of(e), (std::vector<std::vector<int>>{{0}, {1}}));
}

TEST(BruteForceOracle, AllSitesCoincident) {
  const Points sites(4, Vec2(0.3, 0.6));
  for (int k = 1; k <= 3; ++k) {
    const OracleDiagram d = brute_force_order_k(sites, kUnitSquare, k);
    ASSERT_EQ(d.cells.size(), 1u) << "k = " << k;
    std::vector<int> first_k(static_cast<std::size_t>(k));
    for (int i = 0; i < k; ++i) first_k[static_cast<std::size_t>(i)] = i;
    EXPECT_EQ(d.cells[0].sites, first_k);
    EXPECT_NEAR(d.cells[0].area, 1.0, kTol);
    expect_point(d.cells[0].centroid, 0.5, 0.5);
  }
}

TEST(BruteForceOracle, CoCircularSquareOfSites) {
  // Four co-circular sites: order 1 gives quadrants, all pairwise adjacent (the diagonal pairs
  // share only the centre). Order 2 gives four triangles; the diagonal pairs {0,3}, {1,2} have
  // the single point (0.5, 0.5), which is not a cell.
  const Points sites = {{0.25, 0.25}, {0.75, 0.25}, {0.25, 0.75}, {0.75, 0.75}};
  const OracleDiagram d1 = brute_force_order_k(sites, kUnitSquare, 1);
  ASSERT_EQ(d1.cells.size(), 4u);
  for (const OracleCell& c : d1.cells) EXPECT_NEAR(c.area, 0.25, kTol);
  EXPECT_EQ(adjacent_pairs(d1).size(), 12u);  // 6 unordered pairs
  const OracleDiagram d2 = brute_force_order_k(sites, kUnitSquare, 2);
  ASSERT_EQ(subsets_of(d2), (std::vector<std::vector<int>>{{0, 1}, {0, 2}, {1, 3}, {2, 3}}));
  for (const OracleCell& c : d2.cells) {
    EXPECT_NEAR(c.area, 0.25, kTol);
    EXPECT_EQ(c.polygon.size(), 3u);
  }
  EXPECT_NEAR(d2.cells[0].centroid.x(), 0.5, kTol);
  EXPECT_NEAR(d2.cells[0].centroid.y(), 1.0 / 6, kTol);
  EXPECT_NEAR(d2.cells[1].centroid.x(), 1.0 / 6, kTol);
  EXPECT_EQ(adjacent_pairs(d2).size(), 12u);  // bottom and top triangles touch at the centre
}

TEST(BruteForceOracle, TwoSitesInATriangle) {
  // Triangle (0,0), (2,0), (0,2); sites symmetric about x = y: the bisector x = y halves it.
  const OracleDiagram d =
      brute_force_order_k({{1, 0.25}, {0.25, 1}}, {{0, 0}, {2, 0}, {0, 2}}, 1);
  ASSERT_EQ(d.cells.size(), 2u);
  EXPECT_NEAR(d.cells[0].area, 1.0, kTol);
  // Triangle (0,0), (2,0), (1,1): centroid (1, 1/3).
  EXPECT_NEAR(d.cells[0].centroid.x(), 1.0, kTol);
  EXPECT_NEAR(d.cells[0].centroid.y(), 1.0 / 3, kTol);
}

TEST(BruteForceOracle, SitesOutsideTheRegion) {
  // Both sites left of Q: the bisector x = -0.5 misses Q, so site 0 owns it all.
  const OracleDiagram d = brute_force_order_k({{-1, 0.5}, {0, 0.5}}, kUnitSquare, 1);
  ASSERT_EQ(subsets_of(d), (std::vector<std::vector<int>>{{1}}));
  EXPECT_NEAR(d.cells[0].area, 1.0, kTol);
}

TEST(BruteForceOracle, RejectsBadArguments) {
  EXPECT_THROW(brute_force_order_k({{0, 0}, {1, 1}}, kUnitSquare, 0), std::invalid_argument);
  EXPECT_THROW(brute_force_order_k({{0, 0}, {1, 1}}, kUnitSquare, 2), std::invalid_argument);
  EXPECT_THROW(brute_force_order_k({{0, 0}}, kUnitSquare, 1), std::invalid_argument);
  EXPECT_THROW(brute_force_order_k({{0, 0}, {1, 1}}, {{0, 0}, {1, 1}, {2, 2}}, 1),
               std::invalid_argument);
}

TEST(ConvexPolygonsTouch, ExactCases) {
  const Points a = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  EXPECT_TRUE(convex_polygons_touch(a, {{1, 1}, {2, 1}, {2, 2}, {1, 2}}));        // a corner
  EXPECT_TRUE(convex_polygons_touch(a, {{1, 0.25}, {2, 0.25}, {2, 0.5}, {1, 0.5}}));  // an edge
  EXPECT_TRUE(convex_polygons_touch(a, {{0.25, 0.25}, {0.5, 0.25}, {0.5, 0.5}}));  // inside
  EXPECT_TRUE(convex_polygons_touch(a, {{0.5, 0.5}, {3, 0.5}, {3, 3}}));           // overlap
  const double gap = 1 + 0x1p-52;  // the next double after 1
  EXPECT_FALSE(convex_polygons_touch(a, {{gap, gap}, {2, gap}, {2, 2}, {gap, 2}}));
  // A triangle whose tip touches the square's edge midpoint from the right, and one that misses.
  EXPECT_TRUE(convex_polygons_touch(a, {{1, 0.5}, {2, 0}, {2, 1}}));
  EXPECT_FALSE(convex_polygons_touch(a, {{gap, 0.5}, {2, 0}, {2, 1}}));
  // Not separable along an axis-aligned direction only: diagonal gap.
  EXPECT_FALSE(convex_polygons_touch({{0, 0}, {1, 0}, {0, 1}}, {{1, 0.25}, {1, 1}, {0.25, 1}}));
  EXPECT_TRUE(convex_polygons_touch({{0, 0}, {1, 0}, {0, 1}}, {{1, 0}, {1, 1}, {0, 1}}));
}

TEST(BinomialTest, SmallValues) {
  EXPECT_EQ(binomial(5, 2), 10u);
  EXPECT_EQ(binomial(25, 6), 177100u);
  EXPECT_EQ(binomial(3, 0), 1u);
  EXPECT_EQ(binomial(3, 4), 0u);
}

// Random inputs: the exact areas tile Q exactly, adjacency is symmetric, and brute-force point
// location agrees with the cells (a query point's k nearest sites form the T of a cell that
// contains it, up to 1e-12 times the region's diameter).
TEST(BruteForceOracle, RandomInputsAreConsistent) {
  std::mt19937_64 rng(20240601);
  int configurations = 0;
  for (RegionKind kind : all_region_kinds()) {
    const Points region = region_outline(kind);
    const double diam = diameter(region);
    for (int trial = 0; trial < 10; ++trial) {
      const int n = 3 + static_cast<int>(rng() % 10);
      const int k = 1 + static_cast<int>(rng() % static_cast<std::uint64_t>(std::min(n - 1, 4)));
      const Points sites = random_sites_in(region, n, rng());
      const OracleDiagram d = brute_force_order_k(sites, region, k);
      SCOPED_TRACE(to_string(kind) + " n = " + std::to_string(n) + " k = " + std::to_string(k));
      EXPECT_TRUE(d.exact_areas_tile_region);
      for (std::size_t a = 0; a < d.adjacency.size(); ++a) {
        for (int b : d.adjacency[a]) {
          const auto& back = d.adjacency[static_cast<std::size_t>(b)];
          EXPECT_TRUE(std::find(back.begin(), back.end(), static_cast<int>(a)) != back.end());
        }
        EXPECT_FALSE(d.adjacency[a].empty() && d.cells.size() > 1) << "isolated cell " << a;
      }
      const Points queries = random_sites_in(region, 50, rng());
      for (const Vec2& q : queries) {
        const auto t = k_nearest(sites, q, k, 1e-9 * diam);
        if (!t) continue;
        const auto it = std::find_if(d.cells.begin(), d.cells.end(),
                                     [&](const OracleCell& c) { return c.sites == *t; });
        ASSERT_NE(it, d.cells.end()) << "no cell for the k nearest sites of " << q.transpose();
        EXPECT_TRUE(in_convex_polygon(it->polygon, q, 1e-12 * diam)) << q.transpose();
      }
      ++configurations;
    }
  }
  EXPECT_EQ(configurations, 40);
}

// Degenerate layouts: still an exact tiling, and the tie rule holds (no cell has a higher copy
// of a coincident location without the lower copy).
TEST(BruteForceOracle, DegenerateLayoutsTileExactly) {
  for (RegionKind kind : all_region_kinds()) {
    const Points region = region_outline(kind);
    for (const Layout& layout : degenerate_layouts(region, 7)) {
      const int n = static_cast<int>(layout.sites.size());
      for (int k : {1, 2, 3}) {
        if (k > n - 1) continue;
        SCOPED_TRACE(to_string(kind) + " " + layout.name + " k = " + std::to_string(k));
        const OracleDiagram d = brute_force_order_k(layout.sites, region, k);
        EXPECT_TRUE(d.exact_areas_tile_region);
        for (const OracleCell& c : d.cells) {
          for (int v : c.sites) {
            for (int w = 0; w < v; ++w) {
              if (layout.sites[static_cast<std::size_t>(w)] == layout.sites[static_cast<std::size_t>(v)]) {
                EXPECT_TRUE(std::binary_search(c.sites.begin(), c.sites.end(), w));
              }
            }
          }
        }
      }
    }
  }
}

}  // namespace
}  // namespace hovcov::test
