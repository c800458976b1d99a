// SPDX-License-Identifier: GPL-3.0-or-later
// Order-k diagrams in regions with holes and non-convex outer rings, against the brute-force
// oracle extended with holes (every k-subset clipped exactly, then cut by the outer ring and the
// holes): the same T, adjacency (a shared boundary segment of positive length inside Q, issue
// 20), P_i and N_i, areas and
// centroids, on random and degenerate layouts, built whole and split; and which path of the cut
// (the direct clip or, where the configuration is not in general position, CGAL's Boolean
// operations) the layouts take.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

#include "../../../src/voronoi/k_set_construction.hpp"
#include "../../../src/voronoi/region_cut.hpp"
#include "diagram_vs_oracle.hpp"
#include "hovcov/geometry/region.hpp"
#include "hovcov/voronoi/order_k_diagram.hpp"
#include "support/brute_force_oracle.hpp"

namespace hovcov::test {
namespace {

const Points kSquare = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
const Points kLShape = {{0, 0}, {4, 0}, {4, 3}, {2, 3}, {2, 1.5}, {0, 1.5}};

Points rect(double x0, double y0, double x1, double y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }

// The diagram against the oracle: T, adjacency, cells_of, N_i, area and centroid; and the
// invariants (check(): Σ areas = |Q|, Σ |W_i| = k |Q|).
::testing::AssertionResult agrees(const OrderKDiagram& d, const OracleDiagram& o) {
  if (!o.exact_areas_tile_region) return ::testing::AssertionFailure() << "oracle: areas do not tile Q";
  const ValidityReport report = d.check();
  if (!report.ok()) return ::testing::AssertionFailure() << "check(): " << report.problems.front();
  std::vector<std::vector<int>> got_t, want_t;
  for (const auto& c : d.cells()) got_t.push_back(c.sites);
  for (const auto& c : o.cells) want_t.push_back(c.sites);
  if (got_t != want_t) {
    std::ostringstream s;
    s << "k-subsets differ: got " << got_t.size() << ", expected " << want_t.size();
    for (const auto& t : want_t)
      if (std::find(got_t.begin(), got_t.end(), t) == got_t.end()) s << " missing " << subset_string(t);
    for (const auto& t : got_t)
      if (std::find(want_t.begin(), want_t.end(), t) == want_t.end()) s << " extra " << subset_string(t);
    return ::testing::AssertionFailure() << s.str();
  }
  if (d.adjacency() != o.adjacency) {
    std::ostringstream s;
    s << "adjacency differs";
    const SubsetPairs g = adjacent_subset_pairs(d.cells(), d.adjacency()), w = adjacent_subset_pairs(o.cells, o.adjacency);
    for (const auto& p : w)
      if (!g.count(p)) s << "\n  missing " << subset_string(p.first) << " - " << subset_string(p.second);
    for (const auto& p : g)
      if (!w.count(p)) s << "\n  extra " << subset_string(p.first) << " - " << subset_string(p.second);
    return ::testing::AssertionFailure() << s.str();
  }
  const double q_area = d.domain().area();
  for (std::size_t c = 0; c < o.cells.size(); ++c) {
    const OrderKCell& got = d.cells()[c];
    if (!(std::abs(got.area - o.cells[c].area) <= 1e-12 * q_area))
      return ::testing::AssertionFailure() << "cell " << subset_string(got.sites) << ": area " << got.area
                                           << ", expected " << o.cells[c].area;
    if (!((got.centroid - o.cells[c].centroid).norm() <= 1e-9 * std::sqrt(q_area) * std::max(1.0, q_area / got.area)))
      return ::testing::AssertionFailure() << "cell " << subset_string(got.sites) << ": centroid "
                                           << got.centroid.transpose() << ", expected "
                                           << o.cells[c].centroid.transpose();
    if (got.pieces.empty()) return ::testing::AssertionFailure() << "cell without pieces";
  }
  const std::vector<std::vector<int>> nb = oracle_neighbors(o, d.num_sites());
  for (int i = 0; i < d.num_sites(); ++i)
    if (d.neighbors(i) != nb[static_cast<std::size_t>(i)])
      return ::testing::AssertionFailure() << "N_" << i << " differs";
  double total = 0, w_total = 0;
  for (const auto& c : d.cells()) total += c.area;
  for (int i = 0; i < d.num_sites(); ++i) w_total += d.area_W(i);
  if (!(std::abs(total - q_area) <= 1e-12 * q_area)) return ::testing::AssertionFailure() << "Σ areas " << total;
  if (!(std::abs(w_total - d.order() * q_area) <= 1e-12 * d.order() * q_area))
    return ::testing::AssertionFailure() << "Σ |W_i| " << w_total;
  return ::testing::AssertionSuccess();
}

OrderKOptions split_options() {
  OrderKOptions o;
  o.tuning.split_min_sites = 2;
  return o;
}

// Whole, split and with a builder: all agree with the oracle.
void expect_agrees(const Points& sites, const Points& outer, const std::vector<Points>& holes, int k) {
  const Region q(outer, holes);
  const OracleDiagram o = brute_force_order_k_with_holes(sites, outer, holes, k);
  EXPECT_TRUE(agrees(OrderKDiagram(sites, q, k), o)) << "whole, k = " << k;
  EXPECT_TRUE(agrees(OrderKDiagram(sites, q, k, split_options()), o)) << "split, k = " << k;
  OrderKBuilder builder;
  EXPECT_TRUE(agrees(builder.build(sites, q, k), o)) << "builder, k = " << k;
}

TEST(RegionWithHoles, ConvexRegionGivesTheConvexBuildsBits) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  Points sites;
  for (int i = 0; i < 40; ++i) sites.emplace_back(u(rng), u(rng));
  const OrderKDiagram a(sites, ConvexPolygon(kSquare), 2), b(sites, Region(kSquare), 2);
  ASSERT_EQ(a.cells().size(), b.cells().size());
  for (std::size_t c = 0; c < a.cells().size(); ++c) {
    EXPECT_EQ(a.cells()[c].sites, b.cells()[c].sites);
    EXPECT_EQ(a.cells()[c].polygon, b.cells()[c].polygon);
    EXPECT_EQ(a.cells()[c].area, b.cells()[c].area);
    EXPECT_TRUE(b.cells()[c].pieces.empty());
  }
  EXPECT_EQ(a.adjacency(), b.adjacency());
}

TEST(RegionWithHoles, RandomLayoutsAgreeWithTheOracle) {
  std::mt19937 rng(20);
  std::uniform_real_distribution<double> u(0, 1);
  for (int trial = 0; trial < 6; ++trial) {
    // Up to three disjoint rectangles in the square's quadrants, sites anywhere in it.
    std::vector<Points> holes;
    for (int h = 0; h < 1 + trial % 3; ++h) {
      const double x = 0.5 * (h % 2) + 0.05 + 0.2 * u(rng), y = 0.5 * (h / 2) + 0.05 + 0.2 * u(rng);
      holes.push_back(rect(x, y, x + 0.05 + 0.15 * u(rng), y + 0.02 + 0.2 * u(rng)));
    }
    Points sites;
    for (int i = 0; i < 7 + trial; ++i) sites.emplace_back(u(rng), u(rng));
    for (int k = 1; k <= 3; ++k) expect_agrees(sites, kSquare, holes, k);
  }
}

TEST(RegionWithHoles, LShapeWithAPillarAgreesWithTheOracle) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ux(0, 4), uy(0, 3);
  const std::vector<Points> holes = {rect(0.5, 0.5, 0.8, 0.8), rect(3.0, 2.0, 3.3, 2.4)};
  Points sites;
  for (int i = 0; i < 10; ++i) sites.emplace_back(ux(rng), uy(rng));  // some outside the L
  for (int k = 1; k <= 3; ++k) expect_agrees(sites, kLShape, holes, k);
}

TEST(RegionWithHoles, CellEdgeAlongAnObstacleEdge) {
  // Bisector x = 0.5 of the two sites runs along the hole's left edge.
  const Points sites = {{0.25, 0.5}, {0.75, 0.5}, {0.5, 0.9}};
  const std::vector<Points> holes = {rect(0.5, 0.2, 0.7, 0.4)};
  for (int k = 1; k <= 2; ++k) expect_agrees(sites, kSquare, holes, k);
}

TEST(RegionWithHoles, BisectorThroughObstacleCorners) {
  const Points sites = {{0.25, 0.5}, {0.75, 0.5}, {0.5, 0.05}, {0.5, 0.95}};
  const std::vector<Points> holes = {{{0.5, 0.6}, {0.6, 0.7}, {0.5, 0.8}, {0.4, 0.7}},  // corners on x = 0.5
                                     {{0.5, 0.3}, {0.45, 0.4}, {0.4, 0.3}}};           // one corner on it
  for (int k = 1; k <= 3; ++k) expect_agrees(sites, kSquare, holes, k);
}

TEST(RegionWithHoles, AgentsOnObstacleBoundaries) {
  const std::vector<Points> holes = {rect(0.3, 0.3, 0.5, 0.4), rect(0.6, 0.6, 0.8, 0.7)};
  const Points sites = {{0.3, 0.3}, {0.4, 0.4}, {0.8, 0.65}, {0.1, 0.9}, {0.9, 0.1}, {0.6, 0.6}};
  for (int k = 1; k <= 3; ++k) expect_agrees(sites, kSquare, holes, k);
}

TEST(RegionWithHoles, GridSitesWithHolesAtVoronoiVertices) {
  Points sites;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) sites.emplace_back(1.0 / 6 + i / 3.0, 1.0 / 6 + j / 3.0);
  // Corners at the co-circular Voronoi vertices (1/3, 1/3) and (2/3, 2/3).
  const std::vector<Points> holes = {{{1.0 / 3, 1.0 / 3}, {0.45, 0.4}, {0.4, 0.45}},
                                     {{2.0 / 3, 2.0 / 3}, {0.6, 0.55}, {0.55, 0.6}}};
  for (int k = 1; k <= 3; ++k) expect_agrees(sites, kSquare, holes, k);
}

TEST(RegionWithHoles, CellInsideAnObstacleIsDropped) {
  const Points sites = {{0.5, 0.5}, {0.7, 0.5}, {0.3, 0.5}, {0.5, 0.7}, {0.5, 0.3}};
  const std::vector<Points> holes = {rect(0.35, 0.35, 0.65, 0.65)};
  const OrderKDiagram d(sites, Region(kSquare, holes), 1);
  for (const auto& c : d.cells()) EXPECT_NE(c.sites, std::vector<int>{0});
  EXPECT_TRUE(d.cells_of(0).empty());
  expect_agrees(sites, kSquare, holes, 1);
  expect_agrees(sites, kSquare, holes, 2);
}

TEST(RegionWithHoles, ThinWallSplitsACellIntoPieces) {
  // A wall from y = 0.1 to 0.9 at x in [0.49, 0.51]: the cell of the top site, which spans it,
  // is in two pieces... joined above the wall; the bottom site's cell likewise below.
  const std::vector<Points> holes = {rect(0.49, 0.1, 0.51, 0.9)};
  const Points sites = {{0.5, 0.95}, {0.5, 0.05}, {0.2, 0.5}, {0.8, 0.5}};
  expect_agrees(sites, kSquare, holes, 1);
  expect_agrees(sites, kSquare, holes, 2);
  // Order 1 with only the left and right sites: the bisector lies inside the wall except
  // at its ends, so the cells still meet (above and below the wall).
  const OrderKDiagram d({{0.2, 0.5}, {0.8, 0.5}}, Region(kSquare, holes), 1);
  ASSERT_EQ(d.cells().size(), 2u);
  EXPECT_EQ(d.adjacency()[0], std::vector<int>{1});
  // A wall from bottom to (almost) top with the bisector inside: the cells meet only above it.
  const OrderKDiagram d2({{0.2, 0.5}, {0.8, 0.5}}, Region(kSquare, {rect(0.49, 0.0001, 0.51, 0.9999)}), 1);
  EXPECT_EQ(d2.adjacency()[0], std::vector<int>{1});
  EXPECT_EQ(d2.cells()[0].pieces.size(), 1u);
  EXPECT_EQ(d2.cells()[0].pieces[0].holes.size(), 0u);
}

TEST(RegionWithHoles, CellsMeetingOnlyInsideAnObstacleAreNotAdjacent) {
  // Three sites; the order-1 cells of the outer two touch only near the middle, inside the hole.
  const Points sites = {{0.1, 0.5}, {0.9, 0.5}, {0.5, 0.55}, {0.5, 0.45}};
  const std::vector<Points> holes = {rect(0.4, 0.3, 0.6, 0.7)};
  const OrderKDiagram convex(sites, ConvexPolygon(kSquare), 1);
  const OrderKDiagram holed(sites, Region(kSquare, holes), 1);
  expect_agrees(sites, kSquare, holes, 1);
  EXPECT_GE(convex.adjacency()[2].size(), holed.adjacency()[2].size());
}

// Issue 20's adjacency rule: a shared boundary segment of positive length inside Q. Four
// dyadic sites around (0.5, 0.5): a, b left and right, c, d above and below; the order-1 cells
// of a and b share the segment x = 0.5, 0.40625 <= y <= 0.59375 (exact), the others meet them
// along edges. Under the rule of closed cells sharing a point of Q, a and b stay adjacent in
// the two regions below (the segment's ends, or all of it, lie in closed Q).
const Points kAcrossSites = {{0.375, 0.5}, {0.625, 0.5}, {0.5, 0.75}, {0.5, 0.25}};

TEST(RegionWithHoles, CellsMeetingOnlyAcrossAnObstacleCornerAreNotAdjacent) {
  // A diamond holding the shared segment, its top and bottom corners at the segment's ends.
  const std::vector<Points> holes = {{{0.5, 0.40625}, {0.5625, 0.5}, {0.5, 0.59375}, {0.4375, 0.5}}};
  const OrderKDiagram d(kAcrossSites, Region(kSquare, holes), 1);
  ASSERT_EQ(d.cells().size(), 4u);
  EXPECT_EQ(d.adjacency()[0], (std::vector<int>{2, 3}));
  EXPECT_EQ(d.adjacency()[1], (std::vector<int>{2, 3}));
  EXPECT_EQ(d.neighbors(0), (std::vector<int>{2, 3}));
  for (int k = 1; k <= 3; ++k) expect_agrees(kAcrossSites, kSquare, holes, k);
}

TEST(RegionWithHoles, CellsMeetingOnlyAlongAnObstacleEdgeAreNotAdjacent) {
  // The shared segment lies on the hole's left edge: the obstacle is between the two cells.
  const std::vector<Points> holes = {rect(0.5, 0.375, 0.5625, 0.625)};
  const OrderKDiagram d(kAcrossSites, Region(kSquare, holes), 1);
  ASSERT_EQ(d.cells().size(), 4u);
  EXPECT_EQ(d.adjacency()[0], (std::vector<int>{2, 3}));
  EXPECT_EQ(d.neighbors(1), (std::vector<int>{2, 3}));
  for (int k = 1; k <= 3; ++k) expect_agrees(kAcrossSites, kSquare, holes, k);
}

TEST(RegionWithHoles, CellsTouchingAtOnePointInsideQAreNotAdjacent) {
  // Co-circular sites: the four order-1 cells meet at (0.5, 0.5), far from the hole; the
  // diagonal pairs touch there only. At order 2, {0, 1} and {2, 3} likewise.
  const Points sites = {{0.25, 0.25}, {0.75, 0.25}, {0.75, 0.75}, {0.25, 0.75}};
  const std::vector<Points> holes = {rect(0.05, 0.05, 0.1, 0.1)};
  const OrderKDiagram d(sites, Region(kSquare, holes), 1);
  ASSERT_EQ(d.cells().size(), 4u);
  EXPECT_EQ(d.adjacency()[0], (std::vector<int>{1, 3}));
  EXPECT_EQ(d.adjacency()[1], (std::vector<int>{0, 2}));
  EXPECT_EQ(d.neighbors(0), (std::vector<int>{1, 3}));
  // The convex square keeps the convex rule (closed cells share a point): all four touch.
  EXPECT_EQ(OrderKDiagram(sites, ConvexPolygon(kSquare), 1).adjacency()[0], (std::vector<int>{1, 2, 3}));
  const OrderKDiagram d2(sites, Region(kSquare, holes), 2);
  for (std::size_t c = 0; c < d2.cells().size(); ++c)
    for (int e : d2.adjacency()[c]) {
      std::vector<int> both = d2.cells()[c].sites;
      both.insert(both.end(), d2.cells()[static_cast<std::size_t>(e)].sites.begin(),
                  d2.cells()[static_cast<std::size_t>(e)].sites.end());
      std::sort(both.begin(), both.end());
      EXPECT_NE(std::unique(both.begin(), both.end()), both.end()) << "disjoint T adjacent at order 2";
    }
  for (int k = 1; k <= 3; ++k) expect_agrees(sites, kSquare, holes, k);
}

TEST(RegionWithHoles, PiecesHaveHolesAroundObstacles) {
  const std::vector<Points> holes = {rect(0.4, 0.4, 0.6, 0.6)};
  const OrderKDiagram d({{0.5, 0.5}, {5, 5}}, Region(kSquare, holes), 1);
  ASSERT_EQ(d.cells().size(), 1u);
  const OrderKCell& c = d.cells()[0];
  ASSERT_EQ(c.pieces.size(), 1u);
  EXPECT_EQ(c.pieces[0].outer.size(), 4u);
  ASSERT_EQ(c.pieces[0].holes.size(), 1u);
  EXPECT_LT(polygon_area_centroid(c.pieces[0].holes[0]).area, 0.0);  // clockwise
  EXPECT_NEAR(c.area, 0.96, 1e-15);
  EXPECT_TRUE(c.polygon.empty());
  EXPECT_FALSE(c.triangles.empty());
}

// How many cells of the hull's order-k diagram took each outcome of the direct clip.
std::vector<int> clip_outcomes(const Points& sites, const Region& q, int k) {
  detail::KSetResult raw = detail::build_order_k(sites, q.hull().vertices(), k, detail::BuildSettings{});
  std::vector<int> outcomes;
  detail::cut_to_region(raw, sites, q, detail::Parallelism{}, detail::CutOptions{false, &outcomes});
  return outcomes;
}
int count(const std::vector<int>& outcomes, detail::ClipOutcome o) { return outcomes[static_cast<std::size_t>(o)]; }

// The direct clip, against the oracle, where its output has most structure: a hole inside a
// cell, a cell cut in two by a wall, a notch of the outer ring cutting a cell in two.
TEST(RegionWithHoles, DirectClipHoleInsideACell) {
  const Points sites = {{0.25, 0.5}, {0.75, 0.5}, {0.5, 0.9}};
  const std::vector<Points> holes = {rect(0.1, 0.3, 0.2, 0.45)};
  const Region q(kSquare, holes);
  const OrderKDiagram d(sites, q, 1);
  ASSERT_EQ(d.cells()[0].pieces.size(), 1u);
  EXPECT_EQ(d.cells()[0].pieces[0].holes.size(), 1u);
  EXPECT_EQ(count(clip_outcomes(sites, q, 1), detail::ClipOutcome::pieces), 1);
  for (int k = 1; k <= 2; ++k) expect_agrees(sites, kSquare, holes, k);
}

TEST(RegionWithHoles, DirectClipCellCutInTwoByAWall) {
  const Points sites = {{0.2, 0.5}, {0.5, 0.5}, {0.8, 0.5}};
  const std::vector<Points> holes = {rect(0.3, 0.45, 0.7, 0.55)};
  const Region q(kSquare, holes);
  const OrderKDiagram d(sites, q, 1);
  EXPECT_EQ(d.cells()[1].pieces.size(), 2u);
  const std::vector<int> o = clip_outcomes(sites, q, 1);
  EXPECT_EQ(count(o, detail::ClipOutcome::pieces), 3);
  EXPECT_EQ(count(o, detail::ClipOutcome::vertex_on_cell_boundary) + count(o, detail::ClipOutcome::corner_on_chain), 0);
  for (int k = 1; k <= 2; ++k) expect_agrees(sites, kSquare, holes, k);
}

TEST(RegionWithHoles, DirectClipNotchCutsACellInTwo) {
  // The notch's edges cross the middle cell's top and bottom edges, its tip below the cell;
  // the cell at the notch's mouth has the notch's ends on its top edge (the Boolean operations).
  const Points outer = {{0, 0}, {1, 0}, {1, 1}, {0.6, 1}, {0.5, 0.2}, {0.4, 1}, {0, 1}};
  const Points sites = {{0.5, 0.5}, {0.5, 0.9}, {0.1, 0.5}, {0.9, 0.5}, {0.5, 0.1}};
  const Region q(outer, {});
  const OrderKDiagram d(sites, q, 1);
  EXPECT_EQ(d.cells()[0].pieces.size(), 2u);
  const std::vector<int> o = clip_outcomes(sites, q, 1);
  EXPECT_GE(count(o, detail::ClipOutcome::pieces), 2);
  EXPECT_EQ(count(o, detail::ClipOutcome::vertex_on_cell_boundary), 1);
  for (int k = 1; k <= 3; ++k) expect_agrees(sites, outer, {}, k);
}

// Grid sites: many bisectors coincide (the line x = 3/8 is that of several pairs), so two cells'
// edges along the same line can carry different pairs; small obstacles in general position cut
// the cells around them by the direct clip, and their adjacency must still be found exactly.
TEST(RegionWithHoles, DirectClipOnGridSitesWithCoincidentBisectors) {
  Points grid;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) grid.emplace_back((i + 0.5) / 4, (j + 0.5) / 4);
  const std::vector<Points> holes = {{{0.31, 0.29}, {0.43, 0.33}, {0.36, 0.41}}, {{0.61, 0.58}, {0.7, 0.66}, {0.6, 0.71}}};
  const Region q(kSquare, holes);
  std::mt19937 rng(16);
  for (int shuffle = 0; shuffle < 3; ++shuffle) {  // the order of the sites decides which pair labels a line
    Points sites = grid;
    std::shuffle(sites.begin(), sites.end(), rng);
    for (int k = 2; k <= 3; ++k) {
      EXPECT_GT(count(clip_outcomes(sites, q, k), detail::ClipOutcome::pieces), 0) << "k = " << k;
      expect_agrees(sites, kSquare, holes, k);
    }
  }
}

// Layouts not in general position, each in one of the ways the direct clip checks: the cells
// go to the Boolean operations, and the diagram agrees with the oracle.
TEST(RegionWithHoles, DirectClipLeavesAnObstacleCornerOnACellEdge) {
  const Points sites = {{0.25, 0.5}, {0.75, 0.5}};
  const std::vector<Points> holes = {{{0.5, 0.3}, {0.625, 0.25}, {0.625, 0.375}}};  // (0.5, 0.3) on x = 0.5
  const std::vector<int> o = clip_outcomes(sites, Region(kSquare, holes), 1);
  EXPECT_EQ(count(o, detail::ClipOutcome::vertex_on_cell_boundary), 2);
  EXPECT_EQ(count(o, detail::ClipOutcome::pieces), 0);
  expect_agrees(sites, kSquare, holes, 1);
}

TEST(RegionWithHoles, DirectClipLeavesACellCornerOnAnObstacleEdge) {
  // The four cells meet at (0.5, 0.5), the middle of the hole's edge (0.375, 0.4375)-(0.625, 0.5625).
  const Points sites = {{0.25, 0.25}, {0.75, 0.25}, {0.75, 0.75}, {0.25, 0.75}};
  const std::vector<Points> holes = {{{0.375, 0.4375}, {0.625, 0.5625}, {0.4375, 0.625}}};
  const std::vector<int> o = clip_outcomes(sites, Region(kSquare, holes), 1);
  EXPECT_EQ(count(o, detail::ClipOutcome::corner_on_chain), 4);
  for (int k = 1; k <= 3; ++k) expect_agrees(sites, kSquare, holes, k);
}

TEST(RegionWithHoles, DirectClipLeavesAnObstacleEdgeAlongACellEdge) {
  // The hole's left edge, x = 0.5 from y = 0.3125 to 0.6875, holds the edge between the cells
  // of the left and right sites and overshoots it at both ends.
  const Points sites = {{0.25, 0.5}, {0.75, 0.5}, {0.5, 0.875}, {0.5, 0.125}};
  const std::vector<Points> holes = {rect(0.5, 0.3125, 0.5625, 0.6875)};
  const std::vector<int> o = clip_outcomes(sites, Region(kSquare, holes), 1);
  EXPECT_GE(count(o, detail::ClipOutcome::corner_on_chain), 1);
  for (int k = 1; k <= 3; ++k) expect_agrees(sites, kSquare, holes, k);
}

}  // namespace
}  // namespace hovcov::test
