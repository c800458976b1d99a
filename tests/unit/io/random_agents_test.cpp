// SPDX-License-Identifier: GPL-3.0-or-later
// Tests of hovcov/io/random_agents.hpp: inside the region, reproducible, pinned bit patterns.
#include "hovcov/io/random_agents.hpp"

#include <gtest/gtest.h>

#include <random>

#include "hovcov/error.hpp"

namespace hovcov::io {
namespace {

ConvexPolygon unit_square() { return ConvexPolygon({{0, 0}, {1, 0}, {1, 1}, {0, 1}}); }

TEST(RandomAgents, UnitIntervalMappingUses53Bits) {
  EXPECT_EQ(unit_interval_from_bits(0), 0.0);
  EXPECT_EQ(unit_interval_from_bits(~std::uint64_t{0}), 1.0 - 0x1.0p-53);
  EXPECT_EQ(unit_interval_from_bits(std::uint64_t{1} << 63), 0.5);
  EXPECT_EQ(unit_interval_from_bits(2047), 0.0);  // the low 11 bits are dropped
}

TEST(RandomAgents, GeneratorIsTheStandardMt19937_64) {
  // The C++ standard fixes the 10000th output of a default-seeded mt19937_64.
  std::mt19937_64 g;
  g.discard(9999);
  EXPECT_EQ(g(), 9981545732273789042ull);
}

TEST(RandomAgents, SquareFromTheFirstDrawsWithoutRejection) {
  // In the unit square nothing is rejected, so point i is draws (2i, 2i+1) mapped exactly.
  std::mt19937_64 g(42);
  const Points pts = random_points_in(unit_square(), 5, 42);
  ASSERT_EQ(pts.size(), 5u);
  for (const Vec2& p : pts) {
    const double x = unit_interval_from_bits(g());
    const double y = unit_interval_from_bits(g());
    EXPECT_EQ(p, Vec2(x, y));
  }
}

TEST(RandomAgents, PinnedValuesDoNotChange) {
  // Pins the exact output for one seed, so that a change of the sampling scheme (which would
  // silently change every random scenario) cannot go unnoticed.
  const Points pts = random_points_in(unit_square(), 3, 7);
  const Points expected = {{0x1.823eca63d6cdbp-1, 0x1.e60acea8f4698p-1},
                           {0x1.e0edcc120696p-4, 0x1.c8a8d809b3fefp-1},
                           {0x1.2152fc3e853ecp-3, 0x1.c352ba403fbbp-5}};
  EXPECT_EQ(pts, expected);
}

TEST(RandomAgents, TriangleFollowsTheDocumentedRejectionScheme) {
  const Points pts = random_points_in(ConvexPolygon({{0, 0}, {4, 0}, {0, 3}}), 20, 7);
  std::mt19937_64 g(7);
  Points expected;
  while (expected.size() < 20) {
    const double x = 4.0 * unit_interval_from_bits(g());  // x is drawn first
    const double y = 3.0 * unit_interval_from_bits(g());
    if (3.0 * x + 4.0 * y <= 12.0) expected.emplace_back(x, y);  // exact for these doubles
  }
  EXPECT_EQ(pts, expected);
}

TEST(RandomAgents, InsideAndReproducibleInATriangle) {
  const ConvexPolygon triangle({{-1, -1}, {3, 0}, {0, 2}});
  const Points a = random_points_in(triangle, 500, 123);
  const Points b = random_points_in(triangle, 500, 123);
  const Points c = random_points_in(triangle, 500, 124);
  ASSERT_EQ(a.size(), 500u);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  Vec2 mean = Vec2::Zero();
  for (const Vec2& p : a) {
    EXPECT_TRUE(triangle.contains(p));
    mean += p / 500.0;
  }
  // The sample mean is near the centroid (2/3, 1/3): standard error about 0.04 per coordinate.
  EXPECT_NEAR(mean.x(), triangle.centroid().x(), 0.2);
  EXPECT_NEAR(mean.y(), triangle.centroid().y(), 0.2);
}

TEST(RandomAgents, PrefixProperty) {
  // Asking for fewer agents gives the first ones of a longer draw.
  const Points few = random_points_in(unit_square(), 3, 9);
  const Points many = random_points_in(unit_square(), 10, 9);
  EXPECT_EQ(few, Points(many.begin(), many.begin() + 3));
}

TEST(RandomAgents, SliverRegionFailsInsteadOfHanging) {
  const ConvexPolygon sliver({{0, 0}, {1, 1e-12}, {1, 1}});  // not thin: fine
  EXPECT_EQ(random_points_in(sliver, 10, 1).size(), 10u);
  const ConvexPolygon needle({{0, 0}, {1e6, 1e6 + 1e-6}, {1e6 - 1e-6, 1e6}});
  EXPECT_THROW(random_points_in(needle, 10, 1), InvalidInput);
}

}  // namespace
}  // namespace hovcov::io
