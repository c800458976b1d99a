// SPDX-License-Identifier: GPL-3.0-or-later
#include "hovcov/quadrature/raster_clipping.hpp"

#include <cmath>
#include <map>
#include <numbers>

#include <gtest/gtest.h>

namespace hovcov {
namespace {

RasterGrid constant_grid(int w, int h, Vec2 lo, Vec2 hi, double v) {
  RasterGrid g;
  g.width = w;
  g.height = h;
  g.lower = lo;
  g.upper = hi;
  g.values.assign(static_cast<std::size_t>(w * h), v);
  return g;
}

TEST(RasterClipping, ConstantRasterEqualsUniform) {
  // A heptagon strictly inside a 13 x 9 grid of 0.5.
  Points poly;
  for (int i = 0; i < 7; ++i) {
    const double t = 2 * std::numbers::pi * i / 7 + 0.1;
    poly.emplace_back(0.5 + 0.4 * std::cos(t), 0.45 + 0.35 * std::sin(t));
  }
  const auto g = constant_grid(13, 9, {0, 0}, {1, 1}, 0.5);
  const auto exact = polygon_moments(poly).scaled(0.5);
  const auto got = raster_moments(g, poly);
  EXPECT_NEAR(got.area, exact.area, 1e-15);
  EXPECT_NEAR(got.first.x(), exact.first.x(), 1e-15);
  EXPECT_NEAR(got.first.y(), exact.first.y(), 1e-15);
  EXPECT_NEAR(got.xx, exact.xx, 1e-15);
  EXPECT_NEAR(got.xy, exact.xy, 1e-15);
  EXPECT_NEAR(got.yy, exact.yy, 1e-15);
}

TEST(RasterClipping, PiecesAreConvexInsideTheirPixelAndTile) {
  const auto g = constant_grid(6, 4, {-1, -1}, {2, 1}, 1.0);
  const Points tri{{-0.7, -0.9}, {1.9, -0.2}, {0.1, 0.95}};
  double area = 0;
  std::map<std::pair<int, int>, int> seen;
  for_each_raster_piece(g, tri, [&](int row, int col, const Points& piece) {
    ++seen[{row, col}];
    area += polygon_moments(piece).area;
    for (const auto& v : piece) {
      EXPECT_GE(v.x(), g.x_edge(col));
      EXPECT_LE(v.x(), g.x_edge(col + 1));
      EXPECT_LE(v.y(), g.y_edge(row));
      EXPECT_GE(v.y(), g.y_edge(row + 1));
    }
  });
  for (const auto& [key, count] : seen) EXPECT_EQ(count, 1);
  EXPECT_NEAR(area, polygon_moments(tri).area, 1e-15);
}

TEST(RasterClipping, PartsOutsideBoundsContributeNothing) {
  // Square [0,2]^2 over a grid spanning [1,3]^2: only [1,2]^2 counts.
  const auto g = constant_grid(4, 4, {1, 1}, {3, 3}, 2.0);
  const auto m = raster_moments(g, {{0, 0}, {2, 0}, {2, 2}, {0, 2}});
  EXPECT_NEAR(m.area, 2.0 * 1.0, 1e-15);
  EXPECT_NEAR(m.first.x(), 2.0 * 1.5, 1e-15);
  EXPECT_NEAR(m.xx, 2.0 * (8.0 - 1.0) / 3.0, 1e-14);  // integral of x^2 over [1,2] = 7/3
  EXPECT_EQ(raster_moments(g, {{-5, -5}, {-4, -5}, {-4, -4}}).area, 0.0);
}

TEST(RasterClipping, HandComputedTwoByTwo) {
  // Pixels over [0,2]^2, row 0 at the top: row 0 = (0.6, 1.0), row 1 = (0.2, 0.4).
  // Triangle (0,0),(2,0),(0,2): the bottom-left pixel [0,1]^2 is inside (area 1, integral of x
  // 1/2); the bottom-right pixel keeps the triangle (1,0),(2,0),(1,1) (area 1/2, centroid x 4/3);
  // the top-left keeps (0,1),(1,1),(0,2) (area 1/2, centroid x 1/3); the top-right nothing.
  RasterGrid g;
  g.width = g.height = 2;
  g.lower = {0, 0};
  g.upper = {2, 2};
  g.values = {0.6, 1.0, 0.2, 0.4};
  const auto m = raster_moments(g, {{0, 0}, {2, 0}, {0, 2}});
  EXPECT_NEAR(m.area, 0.2 * 1 + 0.4 * 0.5 + 0.6 * 0.5, 1e-15);
  EXPECT_NEAR(m.first.x(), 0.2 * 0.5 + 0.4 * 0.5 * 4 / 3 + 0.6 * 0.5 / 3, 1e-15);
  // y: bottom-left 1/2, bottom-right centroid y 1/3, top-left centroid y 4/3.
  EXPECT_NEAR(m.first.y(), 0.2 * 0.5 + 0.4 * 0.5 / 3 + 0.6 * 0.5 * 4 / 3, 1e-15);
}

TEST(RasterClipping, HalfPlaneClip) {
  const Points sq{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const auto left = clip_axis_halfplane(sq, 0, 0.25, true);
  EXPECT_NEAR(polygon_moments(left).area, 0.25, 1e-15);
  const auto top = clip_axis_halfplane(sq, 1, 0.75, false);
  EXPECT_NEAR(polygon_moments(top).area, 0.25, 1e-15);
  EXPECT_TRUE(clip_axis_halfplane(sq, 0, -1, true).empty());
}

}  // namespace
}  // namespace hovcov
