// SPDX-License-Identifier: GPL-3.0-or-later
// Extreme inputs for OrderKDiagram (issue 7): scales, near-coincident and coincident agents,
// k = n - 1, a sliver region, a 1000-vertex region and 10^5 agents. Each test says in one line
// what a user sees; every diagram is also checked by is_valid() and, where it is small enough,
// against the independent brute-force oracle (tests/support).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <vector>

#include "diagram_vs_oracle.hpp"
#include "hovcov/error.hpp"
#include "hovcov/voronoi/order_k_diagram.hpp"
#include "support/brute_force_oracle.hpp"
#include "support/configurations.hpp"

namespace hovcov::test {
namespace {

const Points unit_square{{0, 0}, {1, 0}, {1, 1}, {0, 1}};

double area_sum(const OrderKDiagram& d) {
  double s = 0;
  for (const OrderKCell& c : d.cells()) s += c.area;
  return s;
}

// User sees: at 1e-6 and at 1e6 scale the partition is the unit one scaled: the same k-subsets,
// areas times s^2, centroids times s (to 1e-9 relative), and the same cells as the oracle.
TEST(ExtremeInputs, TinyAndHugeCoordinatesGiveTheScaledPartition) {
  const Points sites = random_sites_in(unit_square, 25, 71);
  const OrderKDiagram unit(sites, ConvexPolygon(unit_square), 3);
  for (double s : {1e-6, 1e6}) {
    SCOPED_TRACE(s);
    const Points q = scaled(unit_square, s);
    const Points p = scaled(sites, s);
    const OrderKDiagram d(p, ConvexPolygon(q), 3);
    ASSERT_TRUE(d.is_valid()) << d.check().problems.front();
    ASSERT_EQ(d.cells().size(), unit.cells().size());
    for (std::size_t c = 0; c < d.cells().size(); ++c) {
      EXPECT_EQ(d.cells()[c].sites, unit.cells()[c].sites);
      EXPECT_NEAR(d.cells()[c].area, s * s * unit.cells()[c].area, 1e-9 * s * s);
      EXPECT_NEAR((d.cells()[c].centroid - s * unit.cells()[c].centroid).norm(), 0.0, 1e-9 * s);
    }
    EXPECT_TRUE(matches_oracle(d, brute_force_order_k(p, q, 3), q));
  }
}

// User sees: agents 1e-13 apart are distinct agents: the thin cells between them exist exactly
// as the oracle says, and the areas still sum to |Q|.
TEST(ExtremeInputs, AgentsOneEMinus13Apart) {
  Points sites = random_sites_in(unit_square, 8, 5);
  for (int i = 0; i < 4; ++i) sites.push_back(sites[static_cast<std::size_t>(i)] + Vec2(1e-13, 0));
  sites.push_back(sites[4] + Vec2(0, -1e-13));
  for (int k : {1, 2, 3}) {
    SCOPED_TRACE(k);
    const OrderKDiagram d(sites, ConvexPolygon(unit_square), k);
    ASSERT_TRUE(d.is_valid()) << d.check().problems.front();
    EXPECT_NEAR(area_sum(d), 1.0, 1e-12);
    EXPECT_TRUE(matches_oracle(d, brute_force_order_k(sites, unit_square, k), unit_square));
  }
}

// User sees: an agent a subnormal distance (1e-323) off a co-circular grid breaks the tie
// exactly: the order-2 cell this creates is listed with its T (as the oracle says), but its area
// is below the smallest double, so it reads 0 and its corners round to one point. Found by
// fuzz_order_k_diagram (regressions/order_k_diagram/subnormal_offset_grid), which then failed
// is_valid() on "area not positive".
TEST(ExtremeInputs, SubnormalOffsetKeepsTheCellWithZeroArea) {
  Points sites;
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < 5 && sites.size() < 13; ++i) sites.emplace_back(0.0625 * i, 0.0625 * j);
  }
  sites[0].x() = -9.8813129168249309e-324;  // -2 x the smallest subnormal
  const Points square2{{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  const OrderKDiagram d(sites, ConvexPolygon(square2), 2);
  ASSERT_TRUE(d.is_valid()) << d.check().problems.front();
  EXPECT_NEAR(area_sum(d), 4.0, 1e-12);
  EXPECT_TRUE(matches_oracle(d, brute_force_order_k(sites, square2, 2), square2));
  int zero_area = 0;
  for (const auto& cell : d.cells()) zero_area += cell.area == 0.0 ? 1 : 0;
  EXPECT_EQ(zero_area, 1);  // T = {1, 5}: exactly positive, below the double range
}

// User sees: the same on a slanted edge of Q. Agents a subnormal distance off x = 0 and 4e-10
// off a grid row leave the order-3 cell T = {0, 5, 10} as a sliver along the octagon's edge
// from (0, 1024) to (1024, 0): 3e-10 long, its width below the smallest double, so it reads
// area 0 and its corners round onto a diagonal segment. Found by fuzz_order_k_diagram
// (regressions/order_k_diagram/subnormal_sliver_on_slanted_edge): check() measured thinness
// along x and y only and called this valid cell wider than the rounding.
TEST(ExtremeInputs, SubnormalSliverAlongASlantedEdgeOfQ) {
  const Points octagon{{1024, 0}, {3072, 0}, {4096, 1024}, {4096, 3072},
                       {3072, 4096}, {1024, 4096}, {0, 3072}, {0, 1024}};
  Points sites;
  for (int i = 0; i < 12; ++i) sites.emplace_back(1024.0 * (i % 5), 1024.0 * (i / 5));
  const double subnormal = 2.0236928853657458e-320;
  sites[0].x() = subnormal;
  sites[5] = Vec2(subnormal, 1024.0000000004095);
  sites[10] = Vec2(-subnormal, 2047.9999999995905);
  const OrderKDiagram d(sites, ConvexPolygon(octagon), 3);
  ASSERT_TRUE(d.is_valid()) << d.check().problems.front();
  EXPECT_NEAR(area_sum(d), ConvexPolygon(octagon).area(), 1e-9 * ConvexPolygon(octagon).area());
  EXPECT_TRUE(matches_oracle(d, brute_force_order_k(sites, octagon, 3), octagon));
  const std::vector<int> sliver{0, 5, 10};
  const auto it = std::find_if(d.cells().begin(), d.cells().end(),
                               [&](const OrderKCell& c) { return c.sites == sliver; });
  ASSERT_NE(it, d.cells().end());
  EXPECT_EQ(it->area, 0.0);
  ASSERT_FALSE(it->polygon.empty());
  double x_extent = 0, y_extent = 0;
  for (const Vec2& v : it->polygon) {
    EXPECT_NEAR(v.x() + v.y(), 1024.0, 1e-9);  // on the edge x + y = 1024
    x_extent = std::max(x_extent, std::abs(v.x() - it->polygon.front().x()));
    y_extent = std::max(y_extent, std::abs(v.y() - it->polygon.front().y()));
  }
  EXPECT_GT(std::min(x_extent, y_extent), 1e-10);  // neither a point nor along x or y
}

// User sees: four agents at (0, 3088) within a subnormal distance (two coincident, one each
// side) and one a subnormal distance off x = 0 above them, in a 2^18 square: the cells of
// every order are the oracle's, the sliver x in [0, 6.5e-319] of the middle copies included,
// and the areas sum to |Q|. Found by fuzz_order_k_diagram
// (regressions/order_k_diagram/subnormal_cluster_overflow): CGAL's intersection of two Epeck
// lines reported no point when the interval approximation of the point overflowed, and the
// clipping then took a corner of Q for the vertex (an order-1 cell reached the far corner,
// the areas summed to 1.15 |Q|); the oracle, on the same call, threw "parallel lines".
TEST(ExtremeInputs, SubnormalClusterWhoseVertexApproximationOverflows) {
  const double s = 262144, subnormal = 1.2951634466340773e-318;
  const Points square{{0, 0}, {s, 0}, {s, s}, {0, s}};
  const Points sites{{118092, 84992}, {subnormal, 23568.000000026215}, {0, 3088},
                     {-subnormal, 3088}, {subnormal, 3088}, {0, 3088}};
  for (int k = 1; k <= 5; ++k) {
    SCOPED_TRACE(k);
    const OrderKDiagram d(sites, ConvexPolygon(square), k);
    ASSERT_TRUE(d.is_valid()) << d.check().problems.front();
    EXPECT_NEAR(area_sum(d), s * s, 1e-12 * s * s);
    EXPECT_TRUE(matches_oracle(d, brute_force_order_k(sites, square, k), square));
    if (k == 1) {  // site 2's cell: the strip between x = 0 and the bisector x = subnormal / 2
      ASSERT_EQ(d.cells().size(), 4u);
      EXPECT_EQ(d.cells()[2].sites, std::vector<int>{2});
      EXPECT_GT(d.cells()[2].area, 0.0);
      EXPECT_LT(d.cells()[2].area, subnormal * s);
    }
  }
}

// User sees: a region 7.6e-6 wide at x = 64 (a thin triangle) is valid at every order, and its
// cells are the oracle's. Corners are rounded to about 1e-14 of 64, so each cell's area is only
// that good times its perimeter; here the areas sum to |Q| = 2.1e-8 within 2e-7 relative, and
// check() once demanded 1e-9 (regressions/order_k_diagram/offset_thin_triangle_area_sum, found
// by fuzz_order_k_diagram at offset 16).
TEST(ExtremeInputs, ThinRegionFarFromTheOrigin) {
  const double w = std::ldexp(1.0, -17);
  const Points triangle{{64 + w, 0.96875}, {64, 0}, {64, 0.00555419921875}};
  Points sites;
  for (int i = 0; i < 12; ++i) sites.emplace_back(64 + 0.25 * (i % 5), 0.25 * (i / 5));
  for (int k = 1; k <= 4; ++k) {
    SCOPED_TRACE(k);
    const OrderKDiagram d(sites, ConvexPolygon(triangle), k);
    ASSERT_TRUE(d.is_valid()) << d.check().problems.front();
    EXPECT_TRUE(matches_oracle(d, brute_force_order_k(sites, triangle, k), triangle));
  }
}

// User sees: an octagon of width 2^20 at x = 2^22 is valid at order 2 and has the oracle's
// cells. A corner of Q rounded within 1e-14 of its coordinates may land 1e-8 outside Q, which
// check() once refused, allowing only 1e-9 whatever the coordinates
// (regressions/order_k_diagram/offset_octagon_corner_rounding, found by fuzz_order_k_diagram).
TEST(ExtremeInputs, CornerRoundingFarFromTheOrigin) {
  const double s = 1 << 20, x0 = 1 << 22;
  const Points octagon{{x0 + s / 4, 0},     {x0 + 3 * s / 4, 0}, {x0 + s, s / 4},     {x0 + s, 3 * s / 4},
                       {x0 + 3 * s / 4, s}, {x0 + s / 4, s},     {x0, 3 * s / 4},     {x0, s / 4}};
  Points sites;
  for (int i = 0; i < 12; ++i) sites.emplace_back(x0 + s / 8 * (i % 5), s / 8 * (i / 5));
  sites[4].y() = -1.048576e-07;
  sites[11].y() = 262143.99999989514;
  const OrderKDiagram d(sites, ConvexPolygon(octagon), 2);
  ASSERT_TRUE(d.is_valid()) << d.check().problems.front();
  EXPECT_TRUE(matches_oracle(d, brute_force_order_k(sites, octagon, 2), octagon));
}

// User sees: when all agents stand on one point, the partition is the single cell Q owned by
// the k lowest indices (the documented tie rule); no error, no empty diagram.
TEST(ExtremeInputs, AllAgentsCollocated) {
  const Points sites(7, Vec2(0.25, 0.625));
  for (int k = 1; k <= 6; ++k) {
    SCOPED_TRACE(k);
    const OrderKDiagram d(sites, ConvexPolygon(unit_square), k);
    ASSERT_TRUE(d.is_valid()) << d.check().problems.front();
    ASSERT_EQ(d.cells().size(), 1u);
    std::vector<int> lowest(static_cast<std::size_t>(k));
    for (int i = 0; i < k; ++i) lowest[static_cast<std::size_t>(i)] = i;
    EXPECT_EQ(d.cells()[0].sites, lowest);
    EXPECT_DOUBLE_EQ(d.cells()[0].area, 1.0);
    EXPECT_TRUE(matches_oracle(d, brute_force_order_k(sites, unit_square, k), unit_square));
  }
}

// User sees: k = n - 1 (every agent but one) works: each cell is "all but the farthest agent",
// matching the oracle, also on a co-circular layout.
TEST(ExtremeInputs, OrderNMinusOne) {
  const Points random = random_sites_in(unit_square, 30, 9);
  const Points circle = circle_sites(unit_square, true);
  for (const Points& sites : {random, circle}) {
    const int k = static_cast<int>(sites.size()) - 1;
    const OrderKDiagram d(sites, ConvexPolygon(unit_square), k);
    ASSERT_TRUE(d.is_valid()) << d.check().problems.front();
    for (const OrderKCell& c : d.cells()) EXPECT_EQ(static_cast<int>(c.sites.size()), k);
    EXPECT_TRUE(matches_oracle(d, brute_force_order_k(sites, unit_square, k), unit_square));
  }
}

// User sees: a region 1 long and 1e-6 wide (aspect ratio 1e6) is partitioned like any other,
// the cells stacked along it, matching the oracle.
TEST(ExtremeInputs, SliverRegionAspectRatio1e6) {
  const Points q{{0, 0}, {1, 0}, {1, 1e-6}, {0, 1e-6}};
  const Points sites = random_sites_in(q, 15, 13);
  for (int k : {1, 2, 4}) {
    SCOPED_TRACE(k);
    const OrderKDiagram d(sites, ConvexPolygon(q), k);
    ASSERT_TRUE(d.is_valid()) << d.check().problems.front();
    EXPECT_NEAR(area_sum(d), 1e-6, 1e-15);
    EXPECT_TRUE(matches_oracle(d, brute_force_order_k(sites, q, k), q));
  }
}

// User sees: a region given by 1000 vertices (a fine polygonal disc) is accepted and the cells
// along its boundary carry its many corners; same cells as the oracle.
TEST(ExtremeInputs, RegionOfThousandVertices) {
  Points q;
  for (int i = 0; i < 1000; ++i) {
    const double a = 2 * std::numbers::pi * i / 1000;
    q.emplace_back(std::cos(a), std::sin(a));
  }
  const ConvexPolygon region(q);
  ASSERT_EQ(region.size(), 1000u);
  const Points sites = random_sites_in(q, 20, 17);
  for (int k : {1, 3}) {
    SCOPED_TRACE(k);
    const OrderKDiagram d(sites, region, k);
    ASSERT_TRUE(d.is_valid()) << d.check().problems.front();
    std::size_t corners = 0;
    for (const OrderKCell& c : d.cells()) corners += c.polygon.size();
    EXPECT_GT(corners, 1000u);  // every corner of Q is a corner of some cell
    EXPECT_TRUE(matches_oracle(d, brute_force_order_k(sites, q, k), q));
  }
}

// User sees: 10^5 agents at order 1 (and 2 x 10^4 at order 2) build in seconds: one cell per
// agent at order 1, valid, areas summing to |Q|. (Order 1 keeps the sanitizer stage fast.)
TEST(ExtremeInputs, HundredThousandAgents) {
  const Points sites = random_sites_in(unit_square, 100000, 23);
  const OrderKDiagram d(sites, ConvexPolygon(unit_square), 1);
  ASSERT_TRUE(d.is_valid()) << d.check().problems.front();
  EXPECT_EQ(d.cells().size(), 100000u);
  std::set<int> owners;
  for (const OrderKCell& c : d.cells()) owners.insert(c.sites[0]);
  EXPECT_EQ(owners.size(), 100000u);
  EXPECT_NEAR(area_sum(d), 1.0, 1e-9);

  const Points fewer(sites.begin(), sites.begin() + 20000);
  const OrderKDiagram d2(fewer, ConvexPolygon(unit_square), 2);
  ASSERT_TRUE(d2.is_valid()) << d2.check().problems.front();
  EXPECT_NEAR(area_sum(d2), 1.0, 1e-9);
}

// User sees: coordinates whose squares would overflow (1e200) are refused with InvalidInput, not
// a NaN partition.
TEST(ExtremeInputs, OverflowingCoordinatesAreRefused) {
  const Points sites{{0.5, 0.5}, {1e200, 0.5}, {0.25, 0.75}};
  EXPECT_THROW(OrderKDiagram(sites, ConvexPolygon(unit_square), 1), InvalidInput);
}

}  // namespace
}  // namespace hovcov::test
