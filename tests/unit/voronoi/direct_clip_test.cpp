// SPDX-License-Identifier: GPL-3.0-or-later
// The direct clip of a cell by Q's boundary (src/voronoi/direct_clip.cpp) against CGAL's
// Boolean operations, the exact path it stands in for: on random layouts the two give the same
// cells, pieces, triangles, moments and adjacency, bit for bit (the pieces are canonical before
// the triangulation), and the direct clip takes the cells in general position; layouts that
// are not in general position in each way it checks go to the Boolean operations. The oracle
// tests of region_with_holes_test.cpp run the direct clip (the default) too.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

#include "../../../src/voronoi/k_set_construction.hpp"
#include "../../../src/voronoi/region_cut.hpp"
#include "hovcov/geometry/region.hpp"
#include "support/brute_force_oracle.hpp"

namespace hovcov::test {
namespace {

using detail::ClipOutcome;
using detail::CutOptions;
using detail::KSetResult;

const Points kSquare = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};

Points regular(const Vec2& c, double r, int m, double turn) {
  Points ring;
  for (int i = 0; i < m; ++i) {
    const double a = turn + 6.283185307179586 * i / m;
    ring.emplace_back(c.x() + r * std::cos(a), c.y() + r * std::sin(a));
  }
  return ring;
}

struct Cut {
  KSetResult result;
  std::vector<int> outcomes;  // per ClipOutcome
  int count(ClipOutcome o) const { return outcomes[static_cast<std::size_t>(o)]; }
};

// The cells of Q's hull, cut to Q by the direct clip (with the Boolean operations where it
// declines) or by the Boolean operations only.
Cut cut(const Points& sites, const Region& q, int k, bool boolean_only) {
  Cut out;
  out.result = detail::build_order_k(sites, q.hull().vertices(), k, detail::BuildSettings{});
  detail::cut_to_region(out.result, sites, q, detail::Parallelism{}, CutOptions{boolean_only, &out.outcomes});
  return out;
}

bool near(const Points& a, const Points& b, double tol) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!((a[i] - b[i]).lpNorm<Eigen::Infinity>() <= tol)) return false;
  return true;
}

// The same triangle, from any of its corners (CGAL's constrained triangulation of the same
// exact ring may start a face at another corner).
bool same_triangle(const Points& a, const Points& b, double tol) {
  if (a.size() != 3 || b.size() != 3) return false;
  for (std::size_t r = 0; r < 3; ++r)
    if (near(a, {b[r], b[(r + 1) % 3], b[(r + 2) % 3]}, tol)) return true;
  return false;
}

// The two cuts of the same cells: the same cells, adjacency and pieces (the same exact rings:
// their corners rounded within the rounding, config::vertex_rounding_rel_precision, of each),
// the same triangles likewise (and in the same order), and the same moments up to rounding. Bits may differ at the last
// place: a rounded corner is formed from its lazy interval when that is tight enough, and the
// two paths form the crossings differently.
::testing::AssertionResult same_cells(const KSetResult& a, const KSetResult& b, double scale) {
  const double tol = 2 * 1e-14 * 2 * scale;  // two roundings, each within 1e-14 (|v| + scale), |v| <= scale
  if (a.cells.size() != b.cells.size())
    return ::testing::AssertionFailure() << a.cells.size() << " cells against " << b.cells.size();
  if (a.adjacency != b.adjacency) return ::testing::AssertionFailure() << "adjacency differs";
  for (std::size_t c = 0; c < a.cells.size(); ++c) {
    const auto &u = a.cells[c], &v = b.cells[c];
    std::ostringstream where;
    where << "cell " << c << " (" << u.pieces.size() << " pieces against " << v.pieces.size() << "): ";
    auto fail = [&](const char* what) { return ::testing::AssertionFailure() << where.str() << what; };
    if (u.sites != v.sites) return fail("T differs");
    if (u.polygon != v.polygon) return fail("polygon differs");
    if (u.moments.has_value() != v.moments.has_value()) return fail("moments on one side only");
    if (u.moments && (!(std::abs(u.moments->first - v.moments->first) <= 1e-14 * scale * scale) ||
                      !near({u.moments->second}, {v.moments->second}, 1e-12 * scale)))
      return fail("moments differ");
    if (u.pieces.size() != v.pieces.size()) return fail("piece count differs");
    for (std::size_t p = 0; p < u.pieces.size(); ++p) {
      if (!near(u.pieces[p].outer, v.pieces[p].outer, tol)) return fail("a piece's outer ring differs");
      if (u.pieces[p].holes.size() != v.pieces[p].holes.size()) return fail("a piece's hole count differs");
      for (std::size_t h = 0; h < u.pieces[p].holes.size(); ++h)
        if (!near(u.pieces[p].holes[h], v.pieces[p].holes[h], tol)) return fail("a piece's hole differs");
    }
    if (u.triangles.size() != v.triangles.size()) return fail("triangle count differs");
    for (std::size_t t = 0; t < u.triangles.size(); ++t)
      if (!same_triangle(u.triangles[t], v.triangles[t], tol)) return fail("a triangle differs");
  }
  return ::testing::AssertionSuccess();
}

// Regular polygons of 4 to 8 corners, turned at random, one in each of some of the cells of a
// 3 x 3 grid over the unit square (so disjoint and inside it).
std::vector<Points> random_holes(std::mt19937& rng, int count) {
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<int> slots = {0, 1, 2, 3, 4, 5, 6, 7, 8};
  std::shuffle(slots.begin(), slots.end(), rng);
  std::vector<Points> holes;
  for (int h = 0; h < count; ++h) {
    const int s = slots[static_cast<std::size_t>(h)];
    const double r = 0.04 + 0.1 * u(rng);
    const Vec2 c((s % 3 + 0.5) / 3 + 0.1 * (u(rng) - 0.5), (s / 3 + 0.5) / 3 + 0.1 * (u(rng) - 0.5));
    holes.push_back(regular(c, r, 4 + static_cast<int>(u(rng) * 5), 6.283185307179586 * u(rng)));
  }
  return holes;
}

// `pocket_ends`: the outer ring's runs' ends on C's boundary, each on the boundary of a cell,
// which the Boolean operations then cut.
void expect_same_as_boolean_operations(const Points& sites, const Region& q, int k, int& direct_cells,
                                       int pocket_ends = 0) {
  const Cut direct = cut(sites, q, k, false), boolean = cut(sites, q, k, true);
  EXPECT_TRUE(same_cells(direct.result, boolean.result, 1.0)) << "k = " << k;
  // Random layouts are in general position: the direct clip takes every cell it is asked about.
  for (ClipOutcome o : {ClipOutcome::straight_corner, ClipOutcome::corner_on_chain, ClipOutcome::unpaired_crossings})
    EXPECT_EQ(direct.count(o), 0) << "k = " << k << ", outcome " << static_cast<int>(o);
  EXPECT_LE(direct.count(ClipOutcome::vertex_on_cell_boundary), pocket_ends) << "k = " << k;
  direct_cells += direct.count(ClipOutcome::pieces);
  EXPECT_EQ(boolean.count(ClipOutcome::pieces), 0);  // the hook: the Boolean operations only
}

TEST(DirectClip, RandomLayoutsGiveTheBooleanOperationsCells) {
  std::mt19937 rng(2020);
  std::uniform_real_distribution<double> u(0, 1);
  int direct_cells = 0;
  for (int trial = 0; trial < 6; ++trial) {
    const Region q(kSquare, random_holes(rng, 2 + trial % 5));
    Points sites;
    for (int i = 0; i < 25 + 5 * trial; ++i) sites.emplace_back(u(rng), u(rng));
    for (int k = 1; k <= 3; ++k) expect_same_as_boolean_operations(sites, q, k, direct_cells);
  }
  EXPECT_GT(direct_cells, 300);
}

// A notched outer ring (its pocket a run of edges from C's boundary back to it) with holes.
TEST(DirectClip, NotchedOuterRingGivesTheBooleanOperationsCells) {
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> u(0, 1);
  int direct_cells = 0;
  for (int trial = 0; trial < 4; ++trial) {
    const double tip = 0.3 + 0.3 * u(rng);
    const Points outer = {{0, 0}, {1, 0}, {1, 1}, {0.55 + 0.1 * u(rng), 1}, {0.5, tip}, {0.35 + 0.1 * u(rng), 1}, {0, 1}};
    const Region q(outer, {regular({0.2 + 0.1 * u(rng), 0.25}, 0.08, 5, u(rng)),
                           regular({0.8, 0.3 + 0.2 * u(rng)}, 0.1, 7, u(rng))});
    Points sites;
    for (int i = 0; i < 40; ++i) sites.emplace_back(u(rng), u(rng));
    for (int k = 1; k <= 3; ++k) expect_same_as_boolean_operations(sites, q, k, direct_cells, 2);
  }
  EXPECT_GT(direct_cells, 100);
}
}  // namespace
}  // namespace hovcov::test
