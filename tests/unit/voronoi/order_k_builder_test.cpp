// Warm start (OrderKOptions::warm_start): a level takes an earlier diagram's triangulation only
// when it certifies, and the diagram is bitwise the same as a fresh build's, along drifting
// paths whose triangulations flip edges, for degenerate input (not kept, so never warm) and for
// warm starts from unrelated diagrams. The certificate rejects crafted wrong triangulations: a
// flipped edge, a clockwise face, and a hull that winds around twice (every face
// counter-clockwise, every turn left, every edge locally Delaunay: only the winding test
// catches it).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numeric>
#include <random>

#include "../../../src/voronoi/k_set_construction.hpp"
#include "../../../src/voronoi/level.hpp"
#include "hovcov/geometry/convex_polygon.hpp"
#include "hovcov/voronoi/order_k_diagram.hpp"
#include "support/bit_identical_diagrams.hpp"
#include "support/configurations.hpp"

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

TEST(WarmStart, SameBitsAsFreshBuildsAlongDriftingPaths) {
  const ConvexPolygon square(region_outline(RegionKind::square));
  for (int k : {1, 2, 3}) {
    SCOPED_TRACE("k = " + std::to_string(k));
    const auto path = drifting_path(50, 60, 11 + k);
    std::optional<OrderKDiagram> previous;
    int warm = 0, rejected = 0, kept = 0, rederived = 0;
    for (std::size_t s = 0; s < path.size(); ++s) {
      const OrderKDiagram fresh(path[s], square, k, {1});
      OrderKOptions o;
      o.threads = 1;
      o.keep_structure = true;
      o.warm_start = previous ? &*previous : nullptr;
      OrderKDiagram next(path[s], square, k, o);
      const detail::BuildStats stats = detail::last_build_stats();
      ASSERT_TRUE(bit_identical(fresh, next)) << "step " << s;
      ASSERT_TRUE(next.has_structure());
      EXPECT_EQ(stats.exact_levels, 0);
      if (s > 0) {
        warm += stats.warm_levels;
        rejected += k - stats.warm_levels;
        kept += stats.kept_candidates;
        rederived += stats.rederived_candidates;
      }
      previous.emplace(std::move(next));
    }
    // Both ways are exercised: most levels warm, some rejected after the jumps (and, at k = 3,
    // level 2 between levels when it has hidden candidates: such a level is not kept).
    EXPECT_GT(rejected, 0);
    EXPECT_GT(warm, rejected);
    // After warm levels the next level's candidates are the warm start's (the flags stayed).
    if (k > 1) {
      EXPECT_GT(kept, 0);
    }
    std::printf("[drift k=%d] warm levels %d, rejected %d, candidates kept %d, derived again %d\n", k, warm, rejected,
                kept, rederived);
  }
}

// A warm start from the same sites in another region: the same triangulations, but other cells
// have their power cell inside Q, so the next level's candidates must be derived again (kept
// ones would be wrong: an interior cell takes fewer candidates). The same region keeps them.
TEST(WarmStart, NextCandidatesKeptOnlyWithTheSameFlags) {
  const ConvexPolygon square(region_outline(RegionKind::square));
  const ConvexPolygon large(Points{{-1, -1}, {2, -1}, {2, 2}, {-1, 2}});
  const Points sites = random_sites_in(region_outline(RegionKind::square), 40, 5);
  for (int k : {2, 3}) {
    SCOPED_TRACE("k = " + std::to_string(k));
    OrderKOptions keep;
    keep.threads = 1;
    keep.keep_structure = true;
    const OrderKDiagram in_square(sites, square, k, keep), in_large(sites, large, k, keep);
    const OrderKDiagram fresh_square(sites, square, k, {1}), fresh_large(sites, large, k, {1});
    OrderKOptions o = keep;
    o.warm_start = &in_large;
    EXPECT_TRUE(bit_identical(OrderKDiagram(sites, square, k, o), fresh_square));
    EXPECT_GE(detail::last_build_stats().warm_levels, 1);
    EXPECT_EQ(detail::last_build_stats().kept_candidates, 0);
    EXPECT_GE(detail::last_build_stats().rederived_candidates, 1);
    o.warm_start = &in_square;
    EXPECT_TRUE(bit_identical(OrderKDiagram(sites, large, k, o), fresh_large));
    EXPECT_EQ(detail::last_build_stats().kept_candidates, 0);
    EXPECT_GE(detail::last_build_stats().rederived_candidates, 1);
    EXPECT_TRUE(bit_identical(OrderKDiagram(sites, square, k, o), fresh_square));
    EXPECT_GE(detail::last_build_stats().kept_candidates, 1);  // (k = 3: level 2 has hidden candidates, not kept)
    EXPECT_EQ(detail::last_build_stats().rederived_candidates, 0);
  }
}

// OrderKOptions::recycle: a diagram's storage reused by a later construction, from diagrams with
// more and fewer cells, sites and orders (stale entries in a reused list would show), never
// the warm start's; the recycled diagram is left without cells.
TEST(WarmStart, RecycledStorageGivesTheSameBits) {
  const ConvexPolygon square(region_outline(RegionKind::square));
  const Points sites = random_sites_in(region_outline(RegionKind::square), 30, 21);
  for (int k : {1, 2, 3}) {
    SCOPED_TRACE("k = " + std::to_string(k));
    const OrderKDiagram fresh(sites, square, k, {1});
    for (int other_n : {12, 30, 80})
      for (int other_k : {1, 2, 4}) {
        OrderKDiagram old(random_sites_in(region_outline(RegionKind::square), other_n, 7 + other_n), square, other_k, {1});
        OrderKOptions o;
        o.threads = 1;
        o.recycle = &old;
        EXPECT_TRUE(bit_identical(OrderKDiagram(sites, square, k, o), fresh)) << other_n << " " << other_k;
        EXPECT_TRUE(old.cells().empty());
      }
    // The warm start is never recycled.
    OrderKOptions keep;
    keep.threads = 1;
    keep.keep_structure = true;
    OrderKDiagram start(sites, square, k, keep);
    OrderKOptions o = keep;
    o.warm_start = &start;
    o.recycle = &start;
    EXPECT_TRUE(bit_identical(OrderKDiagram(sites, square, k, o), fresh));
    EXPECT_TRUE(bit_identical(start, fresh));
  }
}

TEST(WarmStart, SameBitsForDegenerateAndUnrelatedWarmStarts) {
  const Points square_outline = region_outline(RegionKind::square);
  const ConvexPolygon square(square_outline);
  const Points random = random_sites_in(square_outline, 50, 5);
  const Points grid = grid_sites(square_outline, 7);
  Points copies(random.begin(), random.end());
  copies.push_back(copies[3]);  // coincident agents
  OrderKOptions keep;
  keep.threads = 1;
  keep.keep_structure = true;
  const OrderKDiagram from_random(random, square, 2, keep), from_grid(grid, square, 2, keep),
      from_copies(copies, square, 3, keep);
  const OrderKDiagram from_other_order(random, square, 4, keep);
  for (const OrderKDiagram* start : {&from_random, &from_grid, &from_copies, &from_other_order}) {
    for (const Points* sites : {&random, &grid, static_cast<const Points*>(&copies)}) {
      for (int k : {1, 2, 3}) {
        OrderKOptions o;
        o.threads = 1;
        o.warm_start = start;
        const OrderKDiagram warm(*sites, square, k, o);
        EXPECT_TRUE(bit_identical(OrderKDiagram(*sites, square, k, {1}), warm));
      }
    }
  }
  // A grid's levels are degenerate (co-circular sites): not kept, so a grid never starts warm.
  OrderKOptions o = keep;
  o.warm_start = &from_grid;
  const OrderKDiagram again(grid, square, 2, o);
  EXPECT_EQ(detail::last_build_stats().warm_levels, 0);
  // The same random sites start warm at every level, also from a build of a higher order.
  o.warm_start = &from_other_order;
  const OrderKDiagram same(random, square, 2, o);
  EXPECT_EQ(detail::last_build_stats().warm_levels, 2);
  EXPECT_TRUE(bit_identical(same, from_random));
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
  std::optional<detail::LevelCells> run(bool final_level, const std::vector<int>* hint, bool record = false) const {
    detail::LevelInput in{loc, cand, region, final_level};
    in.hint_faces = hint;
    in.record = record;
    const char* reason = "";
    return detail::certified_level(in, reason);
  }
};

TEST(WarmStart, CertificateRejectsWrongTriangulations) {
  const Points sites = random_sites_in(region_outline(RegionKind::square), 30, 9);
  const LevelOne level(sites);
  for (bool final_level : {false, true}) {
    SCOPED_TRACE(final_level ? "regular triangulation path" : "Delaunay path");
    const auto fresh = level.run(final_level, nullptr, true);
    ASSERT_TRUE(fresh);
    const std::vector<int> faces = fresh->faces;
    ASSERT_FALSE(faces.empty());
    const auto warm = level.run(final_level, &faces);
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

TEST(WarmStart, CertificateRejectsAHullThatWindsTwice) {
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
  const auto fresh = level.run(false, nullptr, true);
  ASSERT_TRUE(fresh);
  EXPECT_TRUE(level.run(false, &fresh->faces));
}

}  // namespace
}  // namespace hovcov::test
