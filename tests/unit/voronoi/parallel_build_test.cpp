// SPDX-License-Identifier: GPL-3.0-or-later
// The multithreaded build: bitwise the same diagram for every thread count (1, 2 and oneTBB's
// default), and both the parallel and the serial path equal to the brute-force oracle. Small
// inputs are split into chunks of a few items (OrderKTuning::parallel_grain) so that they
// really run in parallel.
#include <gtest/gtest.h>

#include <set>

#include "diagram_vs_oracle.hpp"
#include "hovcov/error.hpp"
#include "hovcov/geometry/convex_polygon.hpp"
#include "hovcov/geometry/region.hpp"
#include "hovcov/voronoi/order_k_diagram.hpp"
#include "support/bit_identical_diagrams.hpp"
#include "support/built_diagram.hpp"
#include "support/brute_force_oracle.hpp"
#include "support/configurations.hpp"

namespace hovcov::test {
namespace {

OrderKOptions with_grain(int threads, int grain) {
  OrderKOptions o;
  o.threads = threads;
  o.tuning.parallel_grain = grain;
  return o;
}

struct Case {
  std::string name;
  Points sites;
  int k;
};

std::vector<Case> cases() {
  const Points square = region_outline(RegionKind::square);
  std::vector<Case> out;
  for (int k : {1, 2, 4}) out.push_back({"random 1200", random_sites_in(square, 1200, 40 + k), k});
  // Exactly degenerate: levels fall back to the exact path (serial), the others stay parallel.
  Points grid = grid_sites(square, 12);
  out.push_back({"grid 12x12", grid, 2});
  Points copies = random_sites_in(square, 600, 7);
  for (int i = 0; i < 100; ++i) copies.push_back(copies[3 * i]);  // coincident agents
  out.push_back({"coincident", copies, 3});
  out.push_back({"perturbed grid", perturbed(grid_sites(square, 12), 1e-12, 3), 3});
  return out;
}

TEST(ParallelBuild, EveryThreadCountGivesTheSameBits) {
  const ConvexPolygon square(region_outline(RegionKind::square));
  for (const Case& c : cases()) {
    SCOPED_TRACE(c.name + ", k = " + std::to_string(c.k));
    const auto [serial, serial_stats] = build_with_stats(c.sites, square, c.k, {1});
    for (int grain : {0, 5}) {
      for (int threads : {2, 0}) {
        SCOPED_TRACE("grain " + std::to_string(grain) + ", threads " + std::to_string(threads));
        const auto [parallel, stats] = build_with_stats(c.sites, square, c.k, with_grain(threads, grain));
        EXPECT_TRUE(bit_identical(serial, parallel));
        EXPECT_EQ(stats.certified_levels, serial_stats.certified_levels);
        EXPECT_EQ(stats.exact_levels, serial_stats.exact_levels);
        EXPECT_STREQ(stats.fallback_reason, serial_stats.fallback_reason);
        EXPECT_EQ(stats.candidates, serial_stats.candidates);
      }
    }
  }
}

// A region with holes: the cut (src/voronoi/region_cut.cpp) runs its cells in parallel too;
// cells, pieces, triangles and adjacency are the same bits for every thread count and chunking.
TEST(ParallelBuild, RegionWithHolesGivesTheSameBitsForEveryThreadCount) {
  const Points square = region_outline(RegionKind::square);
  std::vector<Points> holes;
  for (int h = 0; h < 6; ++h) {
    const double x = 0.1 + 0.3 * (h % 3), y = 0.2 + 0.4 * (h / 3);
    holes.push_back({{x, y}, {x + 0.12, y + 0.01}, {x + 0.1, y + 0.13}, {x - 0.01, y + 0.09}});
  }
  const Region q(square, holes);
  const Points sites = random_sites_in(square, 200, 20);
  const OrderKDiagram serial(sites, q, 2, with_grain(1, 0));
  for (const OrderKOptions& options : {with_grain(2, 5), with_grain(0, 0)}) {
    const OrderKDiagram parallel(sites, q, 2, options);
    EXPECT_TRUE(bit_identical(serial, parallel));
    ASSERT_EQ(serial.cells().size(), parallel.cells().size());
    for (std::size_t c = 0; c < serial.cells().size(); ++c) {
      const OrderKCell &a = serial.cells()[c], &b = parallel.cells()[c];
      EXPECT_EQ(a.triangles, b.triangles) << "cell " << c;
      ASSERT_EQ(a.pieces.size(), b.pieces.size()) << "cell " << c;
      for (std::size_t i = 0; i < a.pieces.size(); ++i) {
        EXPECT_EQ(a.pieces[i].outer, b.pieces[i].outer) << "cell " << c;
        EXPECT_EQ(a.pieces[i].holes, b.pieces[i].holes) << "cell " << c;
      }
    }
  }
}

// Both paths against the oracle, on random and on every degenerate layout, in every region.
TEST(ParallelBuild, ParallelAndSerialPathsMatchTheOracle) {
  int compared = 0;
  for (RegionKind kind : all_region_kinds()) {
    const Points region = region_outline(kind);
    std::vector<Case> inputs;
    for (int i = 0; i < 4; ++i) inputs.push_back({"random", random_sites_in(region, 18 + 4 * i, 900 + i), 1 + i % 3});
    for (const Layout& layout : degenerate_layouts(region, 5))
      for (int k : {2, 3})
        if (k < static_cast<int>(layout.sites.size()) && binomial(static_cast<int>(layout.sites.size()), k) <= 3000)
          inputs.push_back({layout.name, layout.sites, k});
    for (const Case& c : inputs) {
      SCOPED_TRACE(to_string(kind) + " " + c.name + ", k = " + std::to_string(c.k));
      const OracleDiagram want = brute_force_order_k(c.sites, region, c.k);
      for (int threads : {1, 2}) {
        const OrderKDiagram got(c.sites, ConvexPolygon(region), c.k, with_grain(threads, 3));
        EXPECT_TRUE(got.is_valid());
        EXPECT_TRUE(matches_oracle(got, want, region)) << "threads " << threads;
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 60);
}

TEST(ParallelBuild, NegativeThreadsAreRefused) {
  const ConvexPolygon square(region_outline(RegionKind::square));
  try {
    OrderKDiagram(random_sites_in(region_outline(RegionKind::square), 10, 1), square, 2, {-1});
    FAIL() << "threads = -1 accepted";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("threads = -1"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hovcov::test
