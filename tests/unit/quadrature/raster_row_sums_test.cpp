// SPDX-License-Identifier: GPL-3.0-or-later
// raster_moments_about (prefix sums for whole pixels, clipping at the boundary) against the
// pixel-by-pixel clipping of for_each_raster_piece: random rasters and random convex polygons
// (inside the grid, overhanging its bounds, thin slivers, edges on pixel lines), all five moments
// to rounding; and the polygon's exact moments when the raster is constant.
#include "hovcov/quadrature/raster_row_sums.hpp"

#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "hovcov/quadrature/raster_clipping.hpp"

namespace hovcov {
namespace {

RasterGrid random_grid(int w, int h, Vec2 lo, Vec2 hi, std::mt19937_64& rng) {
  RasterGrid g;
  g.width = w;
  g.height = h;
  g.lower = lo;
  g.upper = hi;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < w * h; ++i) g.values.push_back(u(rng) < 0.1 ? 0.0 : u(rng));
  return g;
}

PolygonMoments pixel_by_pixel(const RasterGrid& g, const Points& poly, const Vec2& o) {
  PolygonMoments m;
  for_each_raster_piece(g, poly, [&](int row, int col, const Points& piece) {
    m += polygon_moments(piece, 0, o).scaled(g.at(row, col));
  });
  return m;
}

// A random convex polygon: m points on an ellipse of random centre, radii and rotation.
Points random_convex(std::mt19937_64& rng, Vec2 centre_lo, Vec2 centre_hi, double r_max) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Vec2 c(centre_lo.x() + u(rng) * (centre_hi.x() - centre_lo.x()),
               centre_lo.y() + u(rng) * (centre_hi.y() - centre_lo.y()));
  const double a = r_max * (0.05 + u(rng)), b = r_max * (0.01 + u(rng)), rot = u(rng) * 3.0;
  const int m = 3 + static_cast<int>(u(rng) * 9);
  std::vector<double> t(static_cast<std::size_t>(m));
  for (auto& x : t) x = u(rng) * 2 * std::numbers::pi;
  std::sort(t.begin(), t.end());
  Points p;
  for (double s : t) {
    const Vec2 e(a * std::cos(s), b * std::sin(s));
    p.emplace_back(c.x() + std::cos(rot) * e.x() - std::sin(rot) * e.y(),
                   c.y() + std::sin(rot) * e.x() + std::cos(rot) * e.y());
  }
  return p;
}

void expect_same(const PolygonMoments& got, const PolygonMoments& want, double L) {
  // Scales: mass, mass L, mass L^2 (L the polygon's extent about o).
  const double s0 = std::max(std::abs(want.area), 1e-300), s1 = s0 * L, s2 = s0 * L * L;
  const double tol = 1e-11;
  EXPECT_NEAR(got.area, want.area, tol * s0);
  EXPECT_NEAR(got.first.x(), want.first.x(), tol * s1);
  EXPECT_NEAR(got.first.y(), want.first.y(), tol * s1);
  EXPECT_NEAR(got.xx, want.xx, tol * s2);
  EXPECT_NEAR(got.xy, want.xy, tol * s2);
  EXPECT_NEAR(got.yy, want.yy, tol * s2);
}

double extent_about(const Points& p, const Vec2& o) {
  double L = 0;
  for (const Vec2& v : p) L = std::max(L, (v - o).norm());
  return L;
}

TEST(RasterRowSums, MatchesPixelByPixelClipping) {
  std::mt19937_64 rng(24);
  for (const auto& [w, h] : std::vector<std::pair<int, int>>{{1, 1}, {7, 5}, {64, 64}, {300, 170}}) {
    const Vec2 lo(-0.3, 0.2), hi(1.7, 1.4);
    const RasterGrid g = random_grid(w, h, lo, hi, rng);
    const RasterRowSums sums = raster_row_sums(g);
    for (int trial = 0; trial < 60; ++trial) {
      SCOPED_TRACE(std::to_string(w) + "x" + std::to_string(h) + " trial " + std::to_string(trial));
      // A third overhang the bounds.
      const Points poly = trial % 3 == 0 ? random_convex(rng, lo - Vec2(0.3, 0.3), hi + Vec2(0.3, 0.3), 0.8)
                                         : random_convex(rng, lo, hi, 0.4);
      Vec2 o = Vec2::Zero();
      for (const Vec2& v : poly) o += v / static_cast<double>(poly.size());
      long pieces = 0;
      const PolygonMoments got = raster_moments_about(g, sums, poly, o, &pieces);
      expect_same(got, pixel_by_pixel(g, poly, o), extent_about(poly, o));
    }
  }
}

TEST(RasterRowSums, EdgesOnPixelLinesAndConstantRaster) {
  RasterGrid g;
  g.width = 16;
  g.height = 8;
  g.lower = Vec2(0, 0);
  g.upper = Vec2(2, 1);
  g.values.assign(128, 0.75);
  const RasterRowSums sums = raster_row_sums(g);
  // A rectangle on pixel lines, a rotated square, a triangle with a horizontal edge on a row line.
  const std::vector<Points> polys{{{0.25, 0.25}, {1.5, 0.25}, {1.5, 0.875}, {0.25, 0.875}},
                                  {{1.0, 0.05}, {1.45, 0.5}, {1.0, 0.95}, {0.55, 0.5}},
                                  {{0.0, 0.5}, {2.0, 0.5}, {1.0, 1.0}},
                                  {{-1, -1}, {3, -1}, {3, 2}, {-1, 2}}};
  for (const Points& p : polys) {
    const Vec2 o(0.9, 0.4);
    long pieces = 0;
    const PolygonMoments got = raster_moments_about(g, sums, p, o, &pieces);
    expect_same(got, pixel_by_pixel(g, p, o), 2.5);
    // Constant raster: the exact moments of polygon ∩ bounds.
    const Points inside = clip_axis_halfplane(
        clip_axis_halfplane(clip_axis_halfplane(clip_axis_halfplane(p, 0, 0.0, false), 0, 2.0, true), 1,
                            0.0, false),
        1, 1.0, true);
    expect_same(got, polygon_moments(inside, 0, o).scaled(0.75), 2.5);
    EXPECT_GT(pieces, 0);
  }
  // The whole grid: one run per row, no pixel clipped.
  long pieces = 0;
  raster_moments_about(g, sums, polys[3], Vec2(0, 0), &pieces);
  EXPECT_EQ(pieces, 8);
  // A cell reaching 1e12 beyond the grid (no integer overflow): the whole grid's moments.
  pieces = 0;
  const Points huge{{-1e12, -1e12}, {1e12, -1e12}, {1e12, 1e12}, {-1e12, 1e12}};
  const PolygonMoments all = raster_moments_about(g, sums, huge, Vec2(1, 0.5), &pieces);
  EXPECT_EQ(pieces, 8);
  expect_same(all, polygon_moments(Points{{0, 0}, {2, 0}, {2, 1}, {0, 1}}, 0, Vec2(1, 0.5)).scaled(0.75), 1.2);
  expect_same(pixel_by_pixel(g, huge, Vec2(1, 0.5)), all, 1.2);
}

TEST(RasterRowSums, ManyCorneredPolygon) {
  std::mt19937_64 rng(7);
  const RasterGrid g = random_grid(50, 40, Vec2(0, 0), Vec2(1, 1), rng);
  const RasterRowSums sums = raster_row_sums(g);
  Points circle;  // 200 corners: its row strips overflow the fixed buffer near the poles
  for (int i = 0; i < 200; ++i)
    circle.emplace_back(0.5 + 0.45 * std::cos(2 * std::numbers::pi * i / 200),
                        0.5 + 0.45 * std::sin(2 * std::numbers::pi * i / 200));
  const Vec2 o(0.5, 0.5);
  expect_same(raster_moments_about(g, sums, circle, o), pixel_by_pixel(g, circle, o), 0.5);
}

TEST(RasterRowSums, EmptyAndDegenerate) {
  RasterGrid g;
  g.width = g.height = 4;
  g.lower = Vec2(0, 0);
  g.upper = Vec2(1, 1);
  g.values.assign(16, 1.0);
  const RasterRowSums sums = raster_row_sums(g);
  EXPECT_EQ(raster_moments_about(g, sums, Points{}, Vec2(0, 0)).area, 0.0);
  EXPECT_EQ(raster_moments_about(g, sums, Points{{0, 0}, {1, 1}}, Vec2(0, 0)).area, 0.0);
  EXPECT_EQ(raster_moments_about(g, sums, Points{{2, 2}, {3, 2}, {3, 3}}, Vec2(0, 0)).area, 0.0);
}

}  // namespace
}  // namespace hovcov
