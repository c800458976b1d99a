// SPDX-License-Identifier: GPL-3.0-or-later
// The split build (src/voronoi/region_split.hpp): a diagram built as two overlapping parts of Q
// is the whole build's (the same T, adjacency, P_i and N_i; corners, areas and centroids to the
// rounding), also when the parts' middle runs through cell corners; its parts cover Q exactly;
// and it is bitwise the same for every thread count and with a warm start. (Every oracle check
// of order_k_diagram_test.cpp also builds its configuration split.)
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "../../../src/voronoi/region_split.hpp"
#include "diagram_vs_oracle.hpp"
#include "hovcov/geometry/convex_polygon.hpp"
#include "hovcov/voronoi/order_k_diagram.hpp"
#include "support/built_diagram.hpp"
#include "support/bit_identical_diagrams.hpp"
#include "support/brute_force_oracle.hpp"
#include "support/configurations.hpp"
#include "support/test_budget.hpp"
#include "voronoi_test_helpers.hpp"

namespace hovcov::test {
namespace {

constexpr int kNever = kNeverSplit;

OrderKDiagram build(const Points& sites, const Points& region, int k, int split_min_sites,
                    std::optional<double> at = std::nullopt, OrderKOptions options = {}) {
  auto [d, stats] = build_with_stats(sites, ConvexPolygon(region), k, split_options(split_min_sites, at, options));
  EXPECT_EQ(stats.split_parts, split_min_sites == kNever ? 0 : 2);
  return std::move(d);
}

// Settings that split builds of any size.
detail::BuildSettings split_settings() {
  detail::BuildSettings s;
  s.split_min_sites = 2;
  return s;
}

// The split diagram against the whole one: the same combinatorics exactly, and the geometry
// within the rounding of corners (config::vertex_rounding_rel_precision at Q's scale).
::testing::AssertionResult same_diagram(const OrderKDiagram& whole, const OrderKDiagram& split, double scale) {
  if (whole.cells().size() != split.cells().size()) return ::testing::AssertionFailure() << "cell counts differ";
  const double tol = 8 * config::vertex_rounding_rel_precision * scale;
  for (std::size_t c = 0; c < whole.cells().size(); ++c) {
    const OrderKCell &w = whole.cells()[c], &s = split.cells()[c];
    if (w.sites != s.sites) return ::testing::AssertionFailure() << "cell " << c << ": T differs";
    if (w.polygon.size() != s.polygon.size())
      return ::testing::AssertionFailure() << "cell " << subset_string(w.sites) << ": " << w.polygon.size()
                                           << " corners whole, " << s.polygon.size() << " split: "
                                           << points_string(w.polygon) << " vs " << points_string(s.polygon);
    // The same corners from the same start, up to a start moved by a near-tie of the lowest.
    const std::size_t m = w.polygon.size();
    std::size_t shift = 0;
    while (shift < m && (w.polygon[0] - s.polygon[shift]).lpNorm<Eigen::Infinity>() > tol) ++shift;
    for (std::size_t i = 0; i < m; ++i)
      if (shift == m || (w.polygon[i] - s.polygon[(i + shift) % m]).lpNorm<Eigen::Infinity>() > tol)
        return ::testing::AssertionFailure() << "cell " << subset_string(w.sites) << ": corner " << i << " differs: "
                                             << points_string(w.polygon) << " vs " << points_string(s.polygon);
    if (std::abs(w.area - s.area) > 1e-12 * w.area + tol * perimeter(w.polygon) ||
        (w.centroid - s.centroid).norm() > tol + 1e-12 * diameter(w.polygon))
      return ::testing::AssertionFailure() << "cell " << subset_string(w.sites) << ": area or centroid differs";
  }
  if (whole.adjacency() != split.adjacency()) return ::testing::AssertionFailure() << "adjacency differs";
  for (int i = 0; i < whole.num_sites(); ++i)
    if (whole.cells_of(i) != split.cells_of(i) || whole.neighbors(i) != split.neighbors(i))
      return ::testing::AssertionFailure() << "P_i or N_i differs for agent " << i;
  return ::testing::AssertionSuccess();
}

bool on_boundary_exactly(const Points& q, const Vec2& p) {
  using P = CGAL::Epick::Point_2;
  for (std::size_t i = 0; i < q.size(); ++i) {
    const Vec2 &a = q[i], &b = q[(i + 1) % q.size()];
    if (CGAL::orientation(P(a.x(), a.y()), P(b.x(), b.y()), P(p.x(), p.y())) == CGAL::COLLINEAR &&
        std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) && std::min(a.y(), b.y()) <= p.y() &&
        p.y() <= std::max(a.y(), b.y()))
      return true;
  }
  return false;
}

TEST(PlanSplit, PartsOverlapAndTheirCornersLieExactlyOnQ) {
  std::vector<Points> regions;
  for (RegionKind kind : all_region_kinds()) regions.push_back(region_outline(kind));
  regions.push_back({{0, 0}, {0.3, 0}, {0.3, 2}, {0, 2}});             // taller than wide: horizontal chords
  regions.push_back({{0.1, 0.1}, {0.9, 0.2}, {0.7, 0.8}, {0.2, 0.6}});  // no edge along an axis
  int planned = 0;
  for (const Points& q : regions) {
    SCOPED_TRACE(points_string(q));
    const auto split = detail::plan_split(random_sites_in(q, 50, 3), q, split_settings());
    if (!split) continue;
    ++planned;
    const int axis = split->axis;
    auto c = [axis](const Vec2& v) { return axis == 0 ? v.x() : v.y(); };
    double lower_max = -HUGE_VAL, upper_min = HUGE_VAL;
    for (const Vec2& v : split->lower) {
      EXPECT_TRUE(on_boundary_exactly(q, v)) << v.transpose();
      lower_max = std::max(lower_max, c(v));
    }
    for (const Vec2& v : split->upper) {
      EXPECT_TRUE(on_boundary_exactly(q, v)) << v.transpose();
      upper_min = std::min(upper_min, c(v));
    }
    // Overlapping, with the middle inside the overlap, far from both chords.
    EXPECT_LT(upper_min + 100 * split->zone, split->at);
    EXPECT_LT(split->at + 100 * split->zone, lower_max);
    EXPECT_NEAR(ConvexPolygon(split->lower).area() + ConvexPolygon(split->upper).area(), ConvexPolygon(q).area(),
                0.05 * ConvexPolygon(q).area());
  }
  EXPECT_GE(planned, 3);  // the square, the sliver and the tall rectangle at least
  // Below the threshold: whole.
  const Points square = region_outline(RegionKind::square);
  EXPECT_FALSE(detail::plan_split(random_sites_in(square, 50, 3), square, detail::BuildSettings{}));
}

// A part's build keeps every site that is among the k nearest of a point of the part (checked
// at random points by brute force), and leaves out most of the others.
TEST(PartSites, KeepTheKNearestOfEveryPointOfThePart) {
  std::mt19937_64 rng(77);
  for (const Points& q : {region_outline(RegionKind::square), Points{{0, 0}, {0.4, 0}, {0.4, 1.6}, {0, 1.6}}}) {
    for (const bool clustered : {false, true}) {
      Points sites = random_sites_in(q, 4000, rng());
      if (clustered)  // a quarter of the sites in a small clump near a corner, some outside Q
        for (int i = 0; i < 1000; ++i) sites[i] = 0.05 * sites[i] + Vec2(-0.01, -0.01);
      const auto split = detail::plan_split(sites, q, split_settings());
      ASSERT_TRUE(split);
      for (const int k : {1, 2, 5, 12}) {
        for (const bool lower : {true, false}) {
          SCOPED_TRACE("k = " + std::to_string(k) + (lower ? ", lower" : ", upper") + (clustered ? ", clustered" : ""));
          const std::vector<int> keep = detail::part_sites(sites, *split, lower, k);
          ASSERT_TRUE(std::is_sorted(keep.begin(), keep.end()));
          // Passing over boxes that cannot raise the reach changes nothing.
          ASSERT_EQ(keep, detail::part_sites(sites, *split, lower, k, false));
          std::vector<char> kept(sites.size(), 0);
          for (int i : keep) kept[i] = 1;
          const Points& part = lower ? split->lower : split->upper;
          for (int trial = 0; trial < 300; ++trial) {
            const Vec2 p = random_sites_in(part, 1, rng())[0];
            const auto nearest = k_nearest(sites, p, k, 0.0);
            ASSERT_TRUE(nearest);
            for (int i : *nearest) ASSERT_TRUE(kept[i]) << "site " << i << " is among the " << k << " nearest of " << p.transpose();
          }
          if (!clustered) {
            EXPECT_LT(keep.size(), (0.55 + 0.015 * k) * sites.size());  // the overlap grows with k
          }
        }
      }
    }
  }
}

struct Case {
  std::string name;
  Points sites, region;
  int k;
};

// (The sanitizer builds take every third case.)
std::vector<Case> cases() {
  const Points square = region_outline(RegionKind::square);
  const Points tall = {{0, 0}, {0.5, 0}, {0.5, 1.5}, {0, 1.5}};
  std::vector<Case> out;
  for (int k : {2, 1, 3}) out.push_back({"random 3000", random_sites_in(square, 3000, 10 + k), square, k});
  out.push_back({"random 2000 in a tall rectangle", random_sites_in(tall, 2000, 5), tall, 2});
  out.push_back({"grid 40x40", grid_sites(square, 40), square, 2});
  out.push_back({"perturbed grid", perturbed(grid_sites(square, 40), 1e-12, 9), square, 3});
  Points copies = random_sites_in(square, 1500, 8);
  for (int i = 0; i < 300; ++i) copies.push_back(copies[5 * i]);
  out.push_back({"coincident", copies, square, 2});
  if (kSanitizedBuild) {
    std::vector<Case> some;
    for (std::size_t i = 0; i < out.size(); i += 3) some.push_back(out[i]);
    return some;
  }
  return out;
}

TEST(SplitBuild, SameDiagramAsTheWholeBuild) {
  for (const Case& c : cases()) {
    SCOPED_TRACE(c.name + ", k = " + std::to_string(c.k));
    const OrderKDiagram whole = build(c.sites, c.region, c.k, kNever);
    const OrderKDiagram split = build(c.sites, c.region, c.k, 2);
    EXPECT_TRUE(split.is_valid());
    EXPECT_TRUE(same_diagram(whole, split, 1.5));
  }
}

// The parts' middle through cell corners and along cell edges: a 6x6 grid's order-1 edges and
// the grid's columns, at orders 1 and 2, against the oracle and the whole build.
TEST(SplitBuild, MiddleThroughCornersAndAlongEdges) {
  const Points square = region_outline(RegionKind::square);
  const Points grid = grid_sites(square, 6);
  std::vector<double> columns;
  for (const Vec2& p : grid) columns.push_back(p.x());
  std::sort(columns.begin(), columns.end());
  columns.erase(std::unique(columns.begin(), columns.end()), columns.end());
  ASSERT_EQ(columns.size(), 6u);
  std::vector<double> places = {columns[2], columns[3], 0.5 * (columns[2] + columns[3]), 0.5 * (columns[1] + columns[2])};
  for (int k : {1, 2}) {
    const OracleDiagram want = brute_force_order_k(grid, square, k);
    const OrderKDiagram whole = build(grid, square, k, kNever);
    for (double at : places) {
      SCOPED_TRACE("k = " + std::to_string(k) + ", middle at x = " + std::to_string(at));
      const OrderKDiagram split = build(grid, square, k, 2, at);
      EXPECT_TRUE(split.is_valid());
      EXPECT_TRUE(matches_oracle(split, want, square));
      EXPECT_TRUE(same_diagram(whole, split, 1.0));
    }
  }
}

TEST(SplitBuild, EveryThreadCountAndWarmStartGiveTheSameBits) {
  const Points square = region_outline(RegionKind::square);
  const Points sites = random_sites_in(square, 2500, 21);
  const OrderKDiagram serial = build(sites, square, 2, 2, std::nullopt, {1});
  for (int threads : {2, 0}) {
    SCOPED_TRACE("threads " + std::to_string(threads));
    EXPECT_TRUE(bit_identical(serial, build(sites, square, 2, 2, std::nullopt, {threads})));
  }
  // A builder's second split build of the same sites: each part certifies its own.
  OrderKBuilder builder(split_options(2));
  (void)builder.build(sites, ConvexPolygon(square), 2);
  const OrderKDiagram again = builder.build(sites, ConvexPolygon(square), 2);
  // The parts' recordable levels (those without hidden or degenerate points) certify.
  EXPECT_GE(builder.last_stats().warm_levels, 2);
  EXPECT_TRUE(bit_identical(serial, again));
  // After other sites (other locations), no level is warm, and the bits are the same.
  OrderKBuilder other(split_options(2));
  (void)other.build(random_sites_in(square, 2500, 22), ConvexPolygon(square), 2);
  const OrderKDiagram from_other = other.build(sites, ConvexPolygon(square), 2);
  EXPECT_EQ(other.last_stats().warm_levels, 0);
  EXPECT_TRUE(bit_identical(serial, from_other));
}

}  // namespace
}  // namespace hovcov::test
