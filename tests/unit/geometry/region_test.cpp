// SPDX-License-Identifier: GPL-3.0-or-later
// Region: exact validation (errors name the ring and the vertex), cleaning, area, containment;
// move_in_free_space: stops at the first wall, slides along it, never tunnels.
#include <gtest/gtest.h>

#include <string>

#include "hovcov/geometry/free_space_motion.hpp"
#include "hovcov/geometry/region.hpp"

namespace hovcov {
namespace {

Points rect(double x0, double y0, double x1, double y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }
const Points kSquare = rect(0, 0, 1, 1);

// The message of the InvalidRegion thrown, with its ring and vertex.
std::string error_of(const Points& outer, const std::vector<Points>& holes, int* ring = nullptr, int* vertex = nullptr) {
  try {
    Region q(outer, holes);
  } catch (const InvalidRegion& e) {
    if (ring) *ring = e.ring();
    if (vertex) *vertex = e.vertex();
    return e.what();
  }
  return "";
}

TEST(Region, CleansAndOrients) {
  // Clockwise, a repeated closing vertex, a collinear vertex; a counter-clockwise hole.
  const Region q({{0, 0}, {0, 1}, {1, 1}, {1, 0.5}, {1, 0}, {0, 0}}, {rect(0.25, 0.25, 0.5, 0.5)});
  EXPECT_EQ(q.outer().size(), 4u);
  EXPECT_GT(polygon_area_centroid(q.outer()).area, 0);
  ASSERT_EQ(q.holes().size(), 1u);
  EXPECT_LT(polygon_area_centroid(q.holes()[0]).area, 0);
  EXPECT_DOUBLE_EQ(q.area(), 1 - 0.0625);
  EXPECT_FALSE(q.is_convex());
  EXPECT_TRUE(Region(kSquare).is_convex());
  EXPECT_FALSE(Region({{0, 0}, {4, 0}, {4, 3}, {2, 3}, {2, 1.5}, {0, 1.5}}).is_convex());
  EXPECT_EQ(Region({{0, 0}, {4, 0}, {4, 3}, {2, 3}, {2, 1.5}, {0, 1.5}}).hull().size(), 5u);
}

TEST(Region, ContainsIsExactOnTheBoundary) {
  const Region q(kSquare, {rect(0.25, 0.25, 0.5, 0.5)});
  EXPECT_TRUE(q.contains({0.25, 0.3}));   // on the hole's edge: in closed Q
  EXPECT_FALSE(q.contains({0.3, 0.3}));   // inside the hole
  EXPECT_TRUE(q.contains({1, 1}));
  EXPECT_FALSE(q.contains({1, 1.0000000000000002}));
  EXPECT_EQ(nearest_point_in(q, {0.3, 0.26}), Vec2(0.3, 0.25));
}

TEST(Region, ErrorsNameTheRingAndTheVertex) {
  int ring = 9, vertex = 9;
  // A bow tie: edges 0 and 2 cross.
  std::string e = error_of({{0, 0}, {1, 1}, {1, 0}, {0, 1}}, {}, &ring, &vertex);
  EXPECT_NE(e.find("outer boundary: not simple"), std::string::npos) << e;
  EXPECT_EQ(ring, -1);
  EXPECT_EQ(vertex, 2);
  // A hole touching the outer ring at a corner.
  e = error_of(kSquare, {rect(0.5, 0.5, 0.7, 0.7), {{0.1, 0.1}, {0.3, 0.1}, {0, 0}}}, &ring, &vertex);
  EXPECT_NE(e.find("hole 1: not strictly inside the outer boundary"), std::string::npos) << e;
  EXPECT_EQ(ring, 1);
  // Holes that touch, cross, nest; a hole outside.
  e = error_of(kSquare, {rect(0.1, 0.1, 0.3, 0.3), rect(0.3, 0.1, 0.5, 0.3)}, &ring);
  EXPECT_NE(e.find("hole 1: not disjoint from the hole 0"), std::string::npos) << e;
  e = error_of(kSquare, {rect(0.1, 0.1, 0.6, 0.6), rect(0.2, 0.2, 0.3, 0.3)}, &ring);
  EXPECT_NE(e.find("hole 1: lies inside the hole 0"), std::string::npos) << e;
  e = error_of(kSquare, {rect(0.2, 0.2, 0.3, 0.3), rect(0.1, 0.1, 0.6, 0.6)});
  EXPECT_NE(e.find("hole 1: contains the hole 0"), std::string::npos) << e;
  e = error_of(kSquare, {rect(2, 2, 3, 3)}, &ring, &vertex);
  EXPECT_NE(e.find("hole 0: not inside the outer boundary (vertex 0 (2, 2)"), std::string::npos) << e;
  // Degenerate rings, a spike, a NaN.
  e = error_of(kSquare, {{{0.2, 0.2}, {0.4, 0.4}, {0.3, 0.3}}}, &ring, &vertex);
  EXPECT_NE(e.find("hole 0: not simple: the ring folds back"), std::string::npos) << e;
  e = error_of({{0, 0}, {1, 0}}, {});
  EXPECT_NE(e.find("at least 3 vertices"), std::string::npos) << e;
  e = error_of(kSquare, {{{0.2, 0.2}, {0.4, 0.2}, {0.3, std::nan("")}}}, &ring, &vertex);
  EXPECT_NE(e.find("hole 0: vertex 2"), std::string::npos) << e;
  EXPECT_EQ(vertex, 2);
  e = error_of({{0, 0}, {1, 0}, {2, 0}, {0, 0}}, {});
  EXPECT_NE(e.find("outer boundary"), std::string::npos) << e;
}

// stop_in_free_space (unicycles): the same first contact, no slide. The contact points are
// where the straight path meets the wall's face x = 0.5 (y = 0.5 + 0.1 * 0.2 / 0.4) and the
// outer ring x = 0 (y = 0.2 + 0.2 * 0.2 / 0.5).
TEST(FreeSpaceMotion, StopWithoutSlideEndsAtTheFirstContact) {
  const Region q(kSquare, {rect(0.5, 0.1, 0.5001, 0.9)});
  const Vec2 wall = stop_in_free_space(q, {0.3, 0.5}, {0.7, 0.6});
  EXPECT_DOUBLE_EQ(wall.x(), 0.5);
  EXPECT_NEAR(wall.y(), 0.55, 1e-12);
  const Vec2 out = stop_in_free_space(q, {0.2, 0.2}, {-0.3, 0.4});
  EXPECT_NEAR(out.x(), 0.0, 1e-12);
  EXPECT_NEAR(out.y(), 0.28, 1e-12);
  EXPECT_TRUE(q.contains(out) || (nearest_point_in(q, out) - out).norm() < 1e-12);
  EXPECT_EQ(stop_in_free_space(q, {0.2, 0.2}, {0.3, 0.25}), Vec2(0.3, 0.25));  // free: kept
  EXPECT_EQ(stop_in_free_space(q, {0.5, 0.5}, {0.4, 0.5}), Vec2(0.4, 0.5));    // away from the wall
  EXPECT_EQ(stop_in_free_space(q, {0.5, 0.5}, {0.6, 0.55}), Vec2(0.5, 0.5));   // into it: stays
}

TEST(FreeSpaceMotion, StopsAtAThinWallAndSlidesAlongIt) {
  const Region q(kSquare, {rect(0.5, 0.1, 0.5001, 0.9)});
  // Straight through the wall (1e-4 thick, step 0.4): stops on its face, slides up by 0.1.
  const Vec2 end = move_in_free_space(q, {0.3, 0.5}, {0.7, 0.6});
  EXPECT_DOUBLE_EQ(end.x(), 0.5);
  EXPECT_NEAR(end.y(), 0.6, 1e-12);
  // Over the wall's end, out through the top: stops on the outer ring and slides along it.
  const Vec2 around = move_in_free_space(q, {0.3, 0.85}, {0.7, 1.5});
  EXPECT_NEAR(around.x(), 0.7, 1e-12);
  EXPECT_DOUBLE_EQ(around.y(), 1.0);
  // Out of Q through the outer ring: stops on it and slides along it.
  const Vec2 out = move_in_free_space(q, {0.2, 0.2}, {-0.3, 0.4});
  EXPECT_DOUBLE_EQ(out.x(), 0.0);
  EXPECT_NEAR(out.y(), 0.4, 1e-12);
  // A free step is kept as it is.
  EXPECT_EQ(move_in_free_space(q, {0.2, 0.2}, {0.3, 0.25}), Vec2(0.3, 0.25));
  // From a point on the wall, along it, and away from it.
  EXPECT_EQ(move_in_free_space(q, {0.5, 0.5}, {0.5, 0.7}), Vec2(0.5, 0.7));
  EXPECT_EQ(move_in_free_space(q, {0.5, 0.5}, {0.4, 0.5}), Vec2(0.4, 0.5));
  const Vec2 into = move_in_free_space(q, {0.5, 0.5}, {0.6, 0.55});
  EXPECT_DOUBLE_EQ(into.x(), 0.5);
  EXPECT_NEAR(into.y(), 0.55, 1e-12);
}

TEST(FreeSpaceMotion, NeverTunnelsWhateverTheStep) {
  const Region q(kSquare, {rect(0.5, 0.1, 0.5000001, 0.9)});
  for (double len : {0.01, 0.1, 1.0, 10.0, 1e6})
    for (double angle = -1.2; angle <= 1.2; angle += 0.3) {
      const Vec2 from(0.45, 0.5), to = from + len * Vec2(std::cos(angle), std::sin(angle));
      const Vec2 end = move_in_free_space(q, from, to);
      EXPECT_TRUE(q.contains(end) || (nearest_point_in(q, end) - end).norm() < 1e-12) << end.transpose();
      if (end.y() > 0.1 && end.y() < 0.9) {
        EXPECT_LE(end.x(), 0.5) << len << " " << angle;
      }
    }
}

}  // namespace
}  // namespace hovcov
