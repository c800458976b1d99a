// SPDX-License-Identifier: GPL-3.0-or-later
// OrderKDiagram against the brute-force oracle (tests/support/brute_force_oracle.hpp): exactly
// the same k-subsets and adjacency, and areas, centroids and vertices to 1e-12 (scales stated in
// diagram_vs_oracle.hpp), on random and degenerate configurations in four regions.
#include "hovcov/voronoi/order_k_diagram.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>
#include <set>

#include "../../../src/voronoi/k_set_construction.hpp"
#include "diagram_vs_oracle.hpp"
#include "support/built_diagram.hpp"
#include "hovcov/geometry/convex_polygon.hpp"
#include "support/brute_force_oracle.hpp"
#include "support/configurations.hpp"
#include "support/test_budget.hpp"

namespace hovcov::test {
namespace {

// Keeps each oracle run short (the oracle visits all C(n,k) subsets).
constexpr std::size_t kRandomSubsetCap = 1500;
constexpr std::size_t kDegenerateSubsetCap = 3000;
// Lets the 5x5 grid reach k = 4 (12,650 subsets); the sanitizer builds stop at k = 3 there (the
// same code paths, a fifth of the oracle's work: that case alone took 95 s under ASan).
constexpr std::size_t kDegenerateSquareSubsetCap = full_or_sanitized<std::size_t>(13000, 3000);

std::string describe(const std::string& what, const Points& sites, const Points& region, int k) {
  return what + "\n  k = " + std::to_string(k) + "\n  sites = " + points_string(sites) +
         "\n  region = " + points_string(region);
}

// Configurations checked as a split build too (every region whose chords have exact ends).
int split_builds_checked = 0;

/// Returns true if everything matched (failures are recorded with a full reproduction).
/// Each configuration is built twice: whole, and split into two overlapping parts of Q
/// (detail::plan_split, forced for any number of sites) where Q allows it.
bool check_against_oracle(const Points& sites, const Points& region, int k, const std::string& what) {
  SCOPED_TRACE(describe(what, sites, region, k));
  const OracleDiagram want = brute_force_order_k(sites, region, k);
  EXPECT_TRUE(want.exact_areas_tile_region);
  bool ok = want.exact_areas_tile_region;
  for (const bool split : {false, true}) {
    SCOPED_TRACE(split ? "split build" : "whole build");
    const auto [got, stats] = build_with_stats(sites, ConvexPolygon(region), k, split_options(split ? 2 : kNeverSplit));
    if (split) {
      if (stats.split_parts != 2) break;
      ++split_builds_checked;
    }
    const ValidityReport report = got.check();
    EXPECT_TRUE(report.ok()) << (report.ok() ? "" : report.problems.front());
    ok = ok && report.ok() && got.order() == k && got.num_sites() == static_cast<int>(sites.size());
    EXPECT_EQ(got.order(), k);
    EXPECT_EQ(got.num_sites(), static_cast<int>(sites.size()));
    const ::testing::AssertionResult same = matches_oracle(got, want, region);
    EXPECT_TRUE(same);
    ok = ok && same;
  }
  return ok;
}

// Stop a sweep after a few failing configurations: their reproductions are enough.
constexpr int kMaxReportedFailures = 3;

TEST(OrderKDiagramVsOracle, HandComputedTwoSites) {
  check_against_oracle({{0.25, 0.5}, {0.75, 0.5}}, region_outline(RegionKind::square), 1, "two sites");
}

// 130 random configurations per region (520 in all): n in 3..25, k in 1..min(6, n-1), with
// C(n,k) <= kRandomSubsetCap.
TEST(OrderKDiagramVsOracle, RandomConfigurations) {
  std::mt19937_64 rng(0x5eed0001);
  const int split_before = split_builds_checked;
  int tested = 0, failures = 0;
  for (RegionKind kind : all_region_kinds()) {
    const Points region = region_outline(kind);
    for (int trial = 0; trial < 130; ++trial) {
      int n = 0, k = 0;
      do {
        n = 3 + static_cast<int>(rng() % 23);
        k = 1 + static_cast<int>(rng() % static_cast<std::uint64_t>(std::min(6, n - 1)));
      } while (binomial(n, k) > kRandomSubsetCap);
      const Points sites = random_sites_in(region, n, rng());
      if (!check_against_oracle(sites, region, k, to_string(kind) + " random #" + std::to_string(trial)) &&
          ++failures >= kMaxReportedFailures) {
        return;
      }
      ++tested;
    }
  }
  EXPECT_EQ(tested, 520);
  // The square's and the sliver's chords always have exact ends.
  EXPECT_GE(split_builds_checked - split_before, 260);
}

// Random sites in a tiny and in a large, offset copy of Q (scale invariance of the exactness).
TEST(OrderKDiagramVsOracle, RandomConfigurationsAtOtherScales) {
  std::mt19937_64 rng(0x5eed0002);
  int failures = 0;
  for (double scale : {1e-6, 1e3}) {
    for (RegionKind kind : all_region_kinds()) {
      Points region = region_outline(kind);
      for (Vec2& p : region) p = scale * p + Vec2(3 * scale, -2 * scale);
      for (int trial = 0; trial < 5; ++trial) {
        const int n = 4 + static_cast<int>(rng() % 8);
        const int k = 1 + static_cast<int>(rng() % 3);
        const Points sites = random_sites_in(region, n, rng());
        if (!check_against_oracle(sites, region, k, to_string(kind) + " scale " + std::to_string(scale)) &&
            ++failures >= kMaxReportedFailures) {
          return;
        }
      }
    }
  }
}

class OrderKDiagramDegenerate : public ::testing::TestWithParam<RegionKind> {};

// Every degenerate layout (and its 1e-12 perturbation) at k = 1, 2, 3, 4 (and n-2, n-1) where
// C(n,k) <= kDegenerateSubsetCap (kDegenerateSquareSubsetCap in the square).
TEST_P(OrderKDiagramDegenerate, MatchesOracle) {
  const Points region = region_outline(GetParam());
  const std::size_t cap = GetParam() == RegionKind::square ? kDegenerateSquareSubsetCap : kDegenerateSubsetCap;
  int failures = 0;
  for (const Layout& layout : degenerate_layouts(region, 11)) {
    const int n = static_cast<int>(layout.sites.size());
    // High orders cost the library a level per order: n-2 and n-1 for n <= 13, or in the square
    // (there for larger n in the release build only: under the sanitizers that alone took 100 s).
    std::set<int> orders = {1, 2, 3, 4};
    if (n <= 13 || (GetParam() == RegionKind::square && !kSanitizedBuild)) orders.insert({n - 2, n - 1});
    for (int k : orders) {
      if (k < 1 || k > n - 1 || binomial(n, k) > cap) continue;
      if (!check_against_oracle(layout.sites, region, k, to_string(GetParam()) + " " + layout.name) &&
          ++failures >= kMaxReportedFailures) {
        return;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(AllRegions, OrderKDiagramDegenerate, ::testing::ValuesIn(all_region_kinds()),
                         [](const auto& param_info) { return to_string(param_info.param); });

// Hand-made degenerate cases beyond the layouts.
TEST(OrderKDiagramVsOracle, SpecialCases) {
  const Points square = region_outline(RegionKind::square);
  // All sites coincident: one cell, the lowest indices.
  const Points same(5, Vec2(0.3, 0.7));
  for (int k = 1; k <= 4; ++k) check_against_oracle(same, square, k, "all coincident");
  // Two coincident groups.
  check_against_oracle({{0.2, 0.2}, {0.8, 0.8}, {0.2, 0.2}, {0.8, 0.8}, {0.2, 0.2}}, square, 2, "two groups");
  check_against_oracle({{0.2, 0.2}, {0.8, 0.8}, {0.2, 0.2}, {0.8, 0.8}, {0.2, 0.2}}, square, 3, "two groups");
  // Co-circular square of sites: cells meeting only at the centre.
  const Points cocircular = {{0.25, 0.25}, {0.75, 0.25}, {0.25, 0.75}, {0.75, 0.75}};
  for (int k = 1; k <= 3; ++k) check_against_oracle(cocircular, square, k, "co-circular square");
  // A bisector through a corner of Q, and one along an edge of Q.
  check_against_oracle({{0.25, 0.75}, {0.75, 0.25}, {0.9, 0.9}}, square, 1, "bisector through corners");
  check_against_oracle({{-0.5, 0.5}, {0.5, 0.5}, {0.5, 0.25}}, square, 1, "bisector along an edge");
  check_against_oracle({{-0.5, 0.5}, {0.5, 0.5}, {0.5, 0.25}}, square, 2, "bisector along an edge");
  // All sites outside Q, on one side.
  check_against_oracle({{-1, 0.1}, {-1, 0.5}, {-1, 0.9}, {-2, 0.5}}, square, 2, "all outside");
  // Two sites: k = 1 only.
  check_against_oracle({{0.1, 0.2}, {0.3, 0.9}}, region_outline(RegionKind::sliver), 1, "two in sliver");
}

// Minimal reproductions of failures found by the sweeps above (kept as their own tests).

// Two coincident groups, A = {0, 2} and B = {1, 3}: at k = 2 the cells {0,2} and {1,3} are the
// two halves of Q on either side of the bisector of A and B, so they share an edge.
TEST(OrderKDiagramVsOracle, CoincidentGroupsShareAnEdge) {
  const Points sites = {{0.2, 0.2}, {0.8, 0.8}, {0.2, 0.2}, {0.8, 0.8}};
  const Points square = region_outline(RegionKind::square);
  check_against_oracle(sites, square, 2, "two coincident pairs");
  const OrderKDiagram d(sites, ConvexPolygon(square), 2);
  ASSERT_EQ(d.cells().size(), 2u);
  EXPECT_EQ(d.adjacency(), (std::vector<std::vector<int>>{{1}, {0}}));
}

// Coincident pairs A at a and B at b: the candidate T + {a, b} has a power cell without
// interior, the edge shared by T + {a, a} and T + {b, b} (its power function is their mean),
// and those two are then no triangulation neighbours. In the sliver the edge's ends lie far
// outside Q, so no degenerate power vertex is near Q and the level certifies; the adjacency of
// the two cells must still be found (the exact level's touching test). Found by
// fuzz_order_k_diagram (regressions/order_k_diagram/zero_area_power_cell_between_copies); before
// the fix about one build in six here missed such a pair.
TEST(OrderKDiagramVsOracle, CoincidentPairsShareAnEdgeAcrossASliver) {
  const Points sliver = region_outline(RegionKind::sliver);
  std::mt19937_64 rng(0x5eed0007);
  auto dyadic = [&] { return static_cast<double>(rng() % 4096) / 4096.0; };
  int failures = 0;
  for (int trial = 0; trial < 24; ++trial) {
    const Vec2 a(dyadic(), dyadic() - 0.5), b(dyadic(), dyadic() - 0.5);
    Points sites{a, a, b, b};
    for (int i = 0; i < 5; ++i) sites.emplace_back(dyadic(), 2 * dyadic() - 1);
    if (trial % 2 == 1) sites.push_back(b);
    for (int k = 2; k <= 4; ++k)
      if (!check_against_oracle(sites, sliver, k, "coincident pairs, trial " + std::to_string(trial)) &&
          ++failures >= kMaxReportedFailures) {
        return;
      }
  }
}

// A sliver 1000 times longer than high, four times its length from the origin, with four
// copies of one site and one copy a 1e-13 nudge off them. Every order: the oracle's cells; and
// |W_0|, the sum of about ten cells, within the sum of their rounding tolerances (the harness
// once bounded it by diam(Q)^2, too small here: found by a randomised sweep of such layouts).
TEST(OrderKDiagramVsOracle, OffsetSliverWithACoincidentGroup) {
  const Points sliver{{128, 0}, {160, 0}, {160, 0.032000000000000001}, {128, 0.032000000000000001}};
  const Points sites{{144, 16}, {144, 16}, {144, -16}, {144, 16}, {144, 16.000000000003201}, {152, 16}};
  for (int k = 1; k <= 5; ++k) check_against_oracle(sites, sliver, k, "offset sliver, coincident group");
}

// Four sites of a rounded 0.2-spaced grid (0.7 and 0.9 are not exact in binary): at k = 3 the
// cell {1,2,3} (where site 0 is farthest) exists with exact area about 6.2e-33, a sliver along
// the top edge near (0.8, 1). It is a cell (positive area), so the diagram must be valid:
// positive area, convex ccw polygon without repeated vertices.
TEST(OrderKDiagramVsOracle, TinyCellStaysValid) {
  const Points sites = {{0.7, 0.7}, {0.9, 0.7}, {0.5, 0.9}, {0.9, 0.9}};
  const Points square = region_outline(RegionKind::square);
  const OracleDiagram want = brute_force_order_k(sites, square, 3);
  ASSERT_EQ(want.cells.size(), 4u);
  EXPECT_EQ(want.cells[3].sites, (std::vector<int>{1, 2, 3}));
  EXPECT_GT(want.cells[3].area, 0.0);
  EXPECT_LT(want.cells[3].area, 1e-30);
  check_against_oracle(sites, square, 3, "tiny cell");
}

// The region's orientation and a repeated closing vertex do not change the diagram.
TEST(OrderKDiagramVsOracle, RegionGivenClockwiseWithClosingRepeat) {
  Points cw = region_outline(RegionKind::hexagon);
  std::reverse(cw.begin(), cw.end());
  cw.push_back(cw.front());
  const Points sites = random_sites_in(region_outline(RegionKind::hexagon), 9, 5);
  const OracleDiagram want = brute_force_order_k(sites, region_outline(RegionKind::hexagon), 2);
  const OrderKDiagram got(sites, ConvexPolygon(cw), 2);
  EXPECT_TRUE(matches_oracle(got, want, region_outline(RegionKind::hexagon)));
}

}  // namespace
}  // namespace hovcov::test
