// SPDX-License-Identifier: GPL-3.0-or-later
// OrderKDiagram on larger inputs (n = 1000 and 10^4, k = 1, 2, 3), where the oracle is too slow:
// the invariants of is_valid(), and brute-force point location (a query point's k nearest
// sites under the tie rule are the T of a cell whose polygon contains it).
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <tuple>

#include "hovcov/geometry/convex_polygon.hpp"
#include "hovcov/voronoi/order_k_diagram.hpp"
#include "support/configurations.hpp"
#include "voronoi_test_helpers.hpp"

namespace hovcov::test {
namespace {

constexpr int kQueries = 300;

class OrderKDiagramLarge : public ::testing::TestWithParam<std::tuple<RegionKind, int, int>> {};

TEST_P(OrderKDiagramLarge, InvariantsAndPointLocation) {
  const auto [kind, n, k] = GetParam();
  const Points region = region_outline(kind);
  const std::uint64_t seed = 1000003u * static_cast<std::uint64_t>(n) + static_cast<std::uint64_t>(k);
  const Points sites = random_sites_in(region, n, seed);
  const OrderKDiagram d(sites, ConvexPolygon(region), k);
  const ValidityReport report = d.check();
  ASSERT_TRUE(report.ok()) << report.problems.front();
  ASSERT_TRUE(d.is_valid());

  // Independent sums (is_valid() checks them too, but with the library's own tolerance).
  const double area_q = ConvexPolygon(region).area();
  double total = 0, total_w = 0;
  for (const OrderKCell& c : d.cells()) {
    total += c.area;
    EXPECT_EQ(static_cast<int>(c.sites.size()), k);
    EXPECT_TRUE(std::is_sorted(c.sites.begin(), c.sites.end()));
  }
  for (int i = 0; i < n; ++i) total_w += d.area_W(i);
  EXPECT_NEAR(total, area_q, 1e-9 * area_q);
  EXPECT_NEAR(total_w, k * area_q, 1e-9 * k * area_q);
  for (std::size_t c = 1; c < d.cells().size(); ++c) {
    ASSERT_LT(d.cells()[c - 1].sites, d.cells()[c].sites) << "cells not sorted by T";
  }

  // Point location. Queries within 1e-9 diam(Q) of a distance tie are skipped; containment
  // allows 1e-12 diam(Q) (the vertices are rounded).
  const double diam = diameter(region);
  int located = 0;
  for (const Vec2& q : random_sites_in(region, kQueries, seed + 1)) {
    const auto t = k_nearest(sites, q, k, 1e-9 * diam);
    if (!t) continue;
    const auto it = std::lower_bound(d.cells().begin(), d.cells().end(), *t,
                                     [](const OrderKCell& c, const std::vector<int>& s) { return c.sites < s; });
    ASSERT_TRUE(it != d.cells().end() && it->sites == *t)
        << "no cell for the k nearest sites of (" << q.x() << ", " << q.y() << ")";
    EXPECT_TRUE(in_convex_polygon(it->polygon, q, 1e-12 * diam))
        << "cell does not contain (" << q.x() << ", " << q.y() << ")";
    ++located;
  }
  EXPECT_GT(located, kQueries * 9 / 10);
}

INSTANTIATE_TEST_SUITE_P(
    Sizes, OrderKDiagramLarge,
    ::testing::Values(std::make_tuple(RegionKind::square, 1000, 1), std::make_tuple(RegionKind::square, 1000, 2),
                      std::make_tuple(RegionKind::square, 1000, 3), std::make_tuple(RegionKind::hexagon, 1000, 2),
                      std::make_tuple(RegionKind::sliver, 1000, 3), std::make_tuple(RegionKind::square, 10000, 1),
                      std::make_tuple(RegionKind::square, 10000, 2), std::make_tuple(RegionKind::square, 10000, 3)),
    [](const auto& param_info) {
      return to_string(std::get<0>(param_info.param)) + "_n" + std::to_string(std::get<1>(param_info.param)) + "_k" +
             std::to_string(std::get<2>(param_info.param));
    });

// A 40x40 grid (heavily co-circular) with coincident copies: the same checks, where exact
// predicates matter. Grid points are dyadic so the degeneracy is exact.
TEST(OrderKDiagramLargeDegenerate, GridWithCopies) {
  const Points region = region_outline(RegionKind::square);
  Points sites;
  for (int j = 0; j < 40; ++j) {
    for (int i = 0; i < 40; ++i) sites.emplace_back((i + 0.5) / 64 + 0.1875, (j + 0.5) / 64 + 0.1875);
  }
  for (int i = 0; i < 50; ++i) sites.push_back(sites[static_cast<std::size_t>(i * 31)]);
  const int n = static_cast<int>(sites.size());
  for (int k : {1, 2, 3}) {
    SCOPED_TRACE("k = " + std::to_string(k));
    const OrderKDiagram d(sites, ConvexPolygon(region), k);
    const ValidityReport report = d.check();
    ASSERT_TRUE(report.ok()) << report.problems.front();
    std::mt19937_64 rng(77 + static_cast<std::uint64_t>(k));
    int located = 0;
    for (const Vec2& q : random_sites_in(region, kQueries, rng())) {
      const auto t = k_nearest(sites, q, k, 1e-9);
      if (!t) continue;
      const auto it = std::lower_bound(d.cells().begin(), d.cells().end(), *t,
                                       [](const OrderKCell& c, const std::vector<int>& s) { return c.sites < s; });
      ASSERT_TRUE(it != d.cells().end() && it->sites == *t);
      EXPECT_TRUE(in_convex_polygon(it->polygon, q, 1e-12));
      ++located;
    }
    EXPECT_GT(located, kQueries / 2);
    (void)n;
  }
}

}  // namespace
}  // namespace hovcov::test
