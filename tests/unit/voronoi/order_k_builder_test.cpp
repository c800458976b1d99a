// SPDX-License-Identifier: GPL-3.0-or-later
// OrderKBuilder: every build bitwise equal to a fresh one, whatever came before it (drifting
// paths whose triangulations flip edges, degenerate input whose levels are not kept, other
// sites, n, k and regions, recycled storage, a moved-from builder); a level takes the last
// build's triangulation only when it certifies. The certificate rejects crafted wrong
// triangulations: a flipped edge, a clockwise face, and a hull that winds around twice (every
// face counter-clockwise, every turn left, every edge locally Delaunay: only the winding test
// catches it).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numeric>
#include <random>

#include "../../../src/voronoi/level.hpp"
#include "hovcov/error.hpp"
#include "hovcov/geometry/convex_polygon.hpp"
#include "hovcov/voronoi/order_k_diagram.hpp"
#include "support/bit_identical_diagrams.hpp"
#include "support/configurations.hpp"
#include "support/test_budget.hpp"

namespace hovcov::test {
namespace {

// Sites that drift by random steps of about 1e-5, as agents do between the stages of a
// simulation, with a jump of about 3e-3 every tenth step, after which the triangulations have
// flipped edges (kept in the unit square).
std::vector<Points> drifting_path(int n, int steps, std::uint64_t seed) {
  const Points square = region_outline(RegionKind::square);
  Points p = random_sites_in(square, n, seed);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> d(0.0, 1.0);
  std::vector<Points> path{p};
  for (int s = 1; s < steps; ++s) {
    const double step = s % 10 == 0 ? 3e-3 : 1e-5;
    for (Vec2& q : p)
      q = Vec2(std::clamp(q.x() + step * d(rng), 0.0, 1.0), std::clamp(q.y() + step * d(rng), 0.0, 1.0));
    path.push_back(p);
  }
  return path;
}

TEST(OrderKBuilder, SameBitsAsFreshBuildsAlongDriftingPaths) {
  const ConvexPolygon square(region_outline(RegionKind::square));
  for (int k : {1, 2, 3}) {
    SCOPED_TRACE("k = " + std::to_string(k));
    const auto path = drifting_path(50, 60, 11 + k);
    OrderKBuilder builder({1});
    std::optional<OrderKDiagram> previous;
    int warm = 0, rejected = 0, kept = 0, rederived = 0;
    for (std::size_t s = 0; s < path.size(); ++s) {
      const OrderKDiagram fresh(path[s], square, k, {1});
      if (previous) builder.recycle(std::move(*previous));  // as simulate does
      OrderKDiagram next = builder.build(path[s], square, k);
      const OrderKBuildStats& stats = builder.last_stats();
      ASSERT_TRUE(bit_identical(fresh, next)) << "step " << s;
      EXPECT_EQ(stats.exact_levels, 0);
      if (s > 0) {
        warm += stats.warm_levels;
        rejected += k - stats.warm_levels;
        kept += stats.kept_candidates;
        rederived += stats.rederived_candidates;
      } else {
        EXPECT_EQ(stats.warm_levels, 0);
      }
      previous.emplace(std::move(next));
    }
    // Both ways are exercised: most levels warm, some rejected after the jumps (and, at k = 3,
    // level 2 between levels when it has hidden candidates: such a level is not kept).
    EXPECT_GT(rejected, 0);
    EXPECT_GT(warm, rejected);
    // After warm levels the next level's candidates are the last build's (the flags stayed).
    if (k > 1) {
      EXPECT_GT(kept, 0);
    }
    std::printf("[drift k=%d] warm levels %d, rejected %d, candidates kept %d, derived again %d\n", k, warm, rejected,
                kept, rederived);
  }
}

// After the same sites in another region: the same triangulations, but other cells have their
// power cell inside Q, so the next level's candidates must be derived again (kept ones would be
// wrong: an interior cell takes fewer candidates). The same region keeps them.
TEST(OrderKBuilder, NextCandidatesKeptOnlyWithTheSameFlags) {
  const ConvexPolygon square(region_outline(RegionKind::square));
  const ConvexPolygon large(Points{{-1, -1}, {2, -1}, {2, 2}, {-1, 2}});
  const Points sites = random_sites_in(region_outline(RegionKind::square), 40, 5);
  for (int k : {2, 3}) {
    SCOPED_TRACE("k = " + std::to_string(k));
    const OrderKDiagram fresh_square(sites, square, k, {1}), fresh_large(sites, large, k, {1});
    OrderKBuilder b({1});
    EXPECT_TRUE(bit_identical(b.build(sites, large, k), fresh_large));
    EXPECT_TRUE(bit_identical(b.build(sites, square, k), fresh_square));
    EXPECT_GE(b.last_stats().warm_levels, 1);
    EXPECT_EQ(b.last_stats().kept_candidates, 0);
    EXPECT_GE(b.last_stats().rederived_candidates, 1);
    EXPECT_TRUE(bit_identical(b.build(sites, large, k), fresh_large));
    EXPECT_EQ(b.last_stats().kept_candidates, 0);
    EXPECT_GE(b.last_stats().rederived_candidates, 1);
    EXPECT_TRUE(bit_identical(b.build(sites, large, k), fresh_large));
    EXPECT_GE(b.last_stats().kept_candidates, 1);  // (k = 3: level 2 has hidden candidates, not kept)
    EXPECT_EQ(b.last_stats().rederived_candidates, 0);
  }
}

// Recycled storage from diagrams with more and fewer cells, sites and orders (stale entries in
// a reused list would show); and builds after other n, k and regions.
TEST(OrderKBuilder, SameBitsAfterOtherSitesOrdersRegionsAndRecycledStorage) {
  const ConvexPolygon square(region_outline(RegionKind::square));
  const ConvexPolygon hexagon(region_outline(RegionKind::hexagon));
  const Points sites = random_sites_in(region_outline(RegionKind::square), 30, 21);
  for (int k : {1, 2, 3}) {
    SCOPED_TRACE("k = " + std::to_string(k));
    const OrderKDiagram fresh(sites, square, k, {1});
    for (int other_n : {12, 30, 80})
      for (int other_k : {1, 2, 4})
        for (bool recycle : {false, true}) {
          OrderKBuilder b({1});
          OrderKDiagram old = b.build(random_sites_in(region_outline(RegionKind::square), other_n, 7 + other_n),
                                      other_n == 30 ? hexagon : square, other_k);
          if (recycle) b.recycle(std::move(old));
          EXPECT_TRUE(bit_identical(b.build(sites, square, k), fresh)) << other_n << " " << other_k;
        }
  }
}

TEST(OrderKBuilder, SameBitsForDegenerateAndUnrelatedLastBuilds) {
  const Points square_outline = region_outline(RegionKind::square);
  const ConvexPolygon square(square_outline);
  const Points random = random_sites_in(square_outline, 50, 5);
  const Points grid = grid_sites(square_outline, 7);
  Points copies(random.begin(), random.end());
  copies.push_back(copies[3]);  // coincident agents
  struct Start {
    const Points* sites;
    int k;
  };
  for (const Start start : {Start{&random, 2}, Start{&grid, 2}, Start{&copies, 3}, Start{&random, 4}}) {
    for (const Points* sites : {&random, &grid, static_cast<const Points*>(&copies)}) {
      for (int k : {1, 2, 3}) {
        OrderKBuilder b({1});
        (void)b.build(*start.sites, square, start.k);
        EXPECT_TRUE(bit_identical(OrderKDiagram(*sites, square, k, {1}), b.build(*sites, square, k)));
      }
    }
  }
  // A grid's levels are degenerate (co-circular sites): not kept, so a grid never starts warm.
  OrderKBuilder b({1});
  (void)b.build(grid, square, 2);
  (void)b.build(grid, square, 2);
  EXPECT_EQ(b.last_stats().warm_levels, 0);
  // The same random sites start warm at every level, also after a build of a higher order.
  (void)b.build(random, square, 4);
  const OrderKDiagram same = b.build(random, square, 2);
  EXPECT_EQ(b.last_stats().warm_levels, 2);
  EXPECT_TRUE(bit_identical(same, OrderKDiagram(random, square, 2, {1})));
}

// A moved-from builder starts afresh; the one it moved to keeps the structure.
TEST(OrderKBuilder, MovedFromBuilderStartsAfresh) {
  const ConvexPolygon square(region_outline(RegionKind::square));
  const Points sites = random_sites_in(region_outline(RegionKind::square), 40, 8);
  const OrderKDiagram fresh(sites, square, 2, {1});
  OrderKBuilder a({1});
  (void)a.build(sites, square, 2);
  OrderKBuilder b = std::move(a);
  EXPECT_TRUE(bit_identical(b.build(sites, square, 2), fresh));
  EXPECT_EQ(b.last_stats().warm_levels, 2);
  EXPECT_EQ(a.last_stats().warm_levels, 0);  // NOLINT(bugprone-use-after-move): valid, empty
  EXPECT_TRUE(bit_identical(a.build(sites, square, 2), fresh));  // NOLINT(bugprone-use-after-move)
  EXPECT_EQ(a.last_stats().warm_levels, 0);
  a = std::move(b);
  EXPECT_TRUE(bit_identical(a.build(sites, square, 2), fresh));
  EXPECT_EQ(a.last_stats().warm_levels, 2);
  a.clear();
  EXPECT_TRUE(bit_identical(a.build(sites, square, 2), fresh));
  EXPECT_EQ(a.last_stats().warm_levels, 0);
}

TEST(OrderKBuilder, BadOptionsAndInputAreRefused) {
  const ConvexPolygon square(region_outline(RegionKind::square));
  OrderKOptions bad;
  bad.threads = -1;
  EXPECT_THROW(OrderKBuilder{bad}, InvalidInput);
  bad = {};
  bad.tuning.split_min_sites = 1;
  EXPECT_THROW(OrderKBuilder{bad}, InvalidInput);
  bad = {};
  bad.tuning.parallel_grain = -3;
  EXPECT_THROW(OrderKDiagram(random_sites_in(region_outline(RegionKind::square), 5, 1), square, 1, bad), InvalidInput);
  OrderKBuilder b;
  EXPECT_THROW((void)b.build({Vec2(0.5, 0.5)}, square, 1), InvalidInput);
  EXPECT_THROW((void)b.build(random_sites_in(region_outline(RegionKind::square), 5, 1), square, 5), InvalidInput);
  // After refused input the builder still works.
  const Points sites = random_sites_in(region_outline(RegionKind::square), 9, 3);
  EXPECT_TRUE(bit_identical(b.build(sites, square, 2), OrderKDiagram(sites, square, 2)));
}

// Level 1 of sites in general position, decided directly (detail::certified_level), fresh or
// from given faces.
struct LevelOne {
  detail::Locations loc;
  detail::Candidates cand;
  Points region = region_outline(RegionKind::square);
  explicit LevelOne(const Points& sites) {
    loc.position = sites;
    for (std::size_t i = 0; i < sites.size(); ++i) loc.members.push_back({static_cast<int>(i)});
    cand.flat.resize(sites.size());
    std::iota(cand.flat.begin(), cand.flat.end(), 0);
  }
  // final_level false: CGAL's Delaunay path (first_level); true: the regular triangulation path.
  detail::Certified<detail::LevelCells> run(bool final_level, const std::vector<int>* hint, bool record = false) const {
    detail::LevelInput in{loc, cand, region, final_level};
    in.hint_faces = hint;
    in.record = record;
    return detail::certified_level(in);
  }
};

TEST(OrderKBuilderCertificate, CertificateRejectsWrongTriangulations) {
  const Points sites = random_sites_in(region_outline(RegionKind::square), 30, 9);
  const LevelOne level(sites);
  for (bool final_level : {false, true}) {
    SCOPED_TRACE(final_level ? "regular triangulation path" : "Delaunay path");
    auto fresh = level.run(final_level, nullptr, true);
    ASSERT_TRUE(fresh);
    const std::vector<int> faces = fresh->faces;
    ASSERT_FALSE(faces.empty());
    auto warm = level.run(final_level, &faces);
    ASSERT_TRUE(warm);
    EXPECT_EQ(warm->has_cell, fresh->has_cell);
    EXPECT_EQ(warm->interior, fresh->interior);
    EXPECT_EQ(warm->empty_circle_neighbors, fresh->empty_circle_neighbors);
    if (final_level) {
      ASSERT_EQ(warm->polygon.size(), fresh->polygon.size());
      for (std::size_t c = 0; c < warm->polygon.size(); ++c) EXPECT_EQ(warm->polygon[c], fresh->polygon[c]);
    }

    // One interior edge flipped (a convex quadrilateral's other diagonal): still a triangulation,
    // but not locally Delaunay there.
    int flipped = 0;
    for (std::size_t f = 0; f < faces.size() / 3 && flipped == 0; ++f)
      for (std::size_t g = f + 1; g < faces.size() / 3 && flipped == 0; ++g) {
        const int* a = &faces[3 * f];
        const int* b = &faces[3 * g];
        for (int i = 0; i < 3 && flipped == 0; ++i)
          for (int e = 0; e < 3 && flipped == 0; ++e) {
            // Face a has edge (a[i], a[i+1]); face b has it reversed: (b[e], b[e+1]) = (a[i+1], a[i]).
            if (a[(i + 1) % 3] != b[e] || a[i] != b[(e + 1) % 3]) continue;
            const int p = a[i], q = a[(i + 1) % 3], r = a[(i + 2) % 3], s = b[(e + 2) % 3];
            auto ccw = [&](int u, int v, int w) {
              const Vec2 &x = sites[u], &y = sites[v], &z = sites[w];
              return (y - x).x() * (z - x).y() - (y - x).y() * (z - x).x() > 0;
            };
            if (!ccw(p, s, r) || !ccw(s, q, r)) continue;  // not convex: no flip
            std::vector<int> bad = faces;
            const int t1[3] = {p, s, r}, t2[3] = {s, q, r};
            std::copy(t1, t1 + 3, bad.begin() + 3 * f);
            std::copy(t2, t2 + 3, bad.begin() + 3 * g);
            EXPECT_FALSE(level.run(final_level, &bad)) << "flipped edge " << p << "-" << q;
            flipped = 1;
          }
      }
    EXPECT_EQ(flipped, 1);
    // One face reversed (clockwise): not even a surface any more, or not counter-clockwise.
    std::vector<int> reversed = faces;
    std::swap(reversed[1], reversed[2]);
    EXPECT_FALSE(level.run(final_level, &reversed));
  }
}

TEST(OrderKBuilderCertificate, CertificateRejectsAHullThatWindsTwice) {
  // A centre and a ring of ten sites going twice around it in steps of 72 degrees (radius 1
  // on the first lap, 1.1 on the second). The ten faces (centre, ring i, ring i+1) are all
  // counter-clockwise, every hull turn is a left turn, every interior edge is locally Delaunay;
  // but the hull winds around twice, so it is no triangulation.
  Points sites{Vec2(0.5, 0.5)};
  const double pi = std::acos(-1.0);
  for (int i = 0; i < 10; ++i) {
    const double r = 0.3 * (i < 5 ? 1.0 : 1.1), a = 2 * pi * i / 5;
    sites.emplace_back(0.5 + r * std::cos(a), 0.5 + r * std::sin(a));
  }
  const LevelOne level(sites);
  std::vector<int> faces;
  for (int i = 0; i < 10; ++i) faces.insert(faces.end(), {0, 1 + i, 1 + (i + 1) % 10});
  // The premises: every face counter-clockwise, every hull turn left.
  auto cross = [&](int u, int v, int w) {
    const Vec2 a = sites[v] - sites[u], b = sites[w] - sites[v];
    return a.x() * b.y() - a.y() * b.x();
  };
  for (int i = 0; i < 10; ++i) {
    EXPECT_GT(cross(0, 1 + i, 1 + (i + 1) % 10), 0);
    EXPECT_GT(cross(1 + i, 1 + (i + 1) % 10, 1 + (i + 2) % 10), 0);
  }
  EXPECT_FALSE(level.run(false, &faces));
  EXPECT_FALSE(level.run(true, &faces));
  // The true triangulation of these sites is accepted as a warm start.
  auto fresh = level.run(false, nullptr, true);
  ASSERT_TRUE(fresh);
  EXPECT_TRUE(level.run(false, &fresh->faces));
}

// The same input gives the same bits and the same certificates whatever the heap looks like.
// CGAL names an edge by the face at the lower address; the certificate once took that name, so
// the triangle's perturbed coincident pairs at k = 5 certified in some builds and fell back in
// others (6 of 40 in one process). Blocks of other sizes, kept alive between the builds, move
// the triangulations' storage.
TEST(OrderKBuilder, SameBitsWhateverTheHeapLayout) {
  std::mt19937 rng(5);
  std::vector<std::vector<char>> ballast;
  for (const RegionKind kind : all_region_kinds()) {
    // The sanitizer builds (10-40x slower) take the region of the known case only.
    if (kSanitizedBuild && kind != RegionKind::triangle) continue;
    const Points region = region_outline(kind);
    for (const Layout& layout : degenerate_layouts(region, 7)) {
      const int n = static_cast<int>(layout.sites.size());
      const bool known = kind == RegionKind::triangle && layout.name == "coincident_pairs+perturbed";
      for (int k = 1; k <= 5 && k < n; ++k) {
        OrderKBuilder first(OrderKOptions{1, {}});
        const OrderKDiagram a = first.build(layout.sites, ConvexPolygon(region), k);
        const OrderKBuildStats stats = first.last_stats();
        for (int rep = 0; rep < (known && k == 5 ? full_or_sanitized(24, 8) : 1); ++rep) {
          for (int b = 0; b < 8; ++b) ballast.emplace_back(std::uniform_int_distribution<int>(16, 4096)(rng));
          OrderKBuilder again(OrderKOptions{1, {}});
          const OrderKDiagram& d = again.build(layout.sites, ConvexPolygon(region), k);
          ASSERT_TRUE(bit_identical(a, d)) << to_string(kind) << " " << layout.name << " k=" << k;
          ASSERT_EQ(again.last_stats().certified_levels, stats.certified_levels)
              << to_string(kind) << " " << layout.name << " k=" << k;
          if (ballast.size() > 256) ballast.erase(ballast.begin(), ballast.begin() + 128);
        }
      }
    }
  }
}

}  // namespace
}  // namespace hovcov::test
