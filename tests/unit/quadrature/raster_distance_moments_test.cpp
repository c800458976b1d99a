// SPDX-License-Identifier: GPL-3.0-or-later
// raster_distance_moments (grid segments, shared between pixels) against the pixel-by-pixel
// sum of distance_moments over for_each_raster_piece (an independent route: every piece clipped
// and integrated on its own), on random convex polygons over a random raster with zero pixels:
// polygons inside the grid, across its bounds, a pixel-aligned rectangle (edges on grid lines),
// and points inside, outside, on a vertex and on a grid line.
#include "hovcov/quadrature/raster_distance_moments.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "hovcov/quadrature/raster_clipping.hpp"
#include "random_convex.hpp"

namespace hovcov {
namespace {

using test::random_convex;

RasterGrid random_grid(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0, 1);
  RasterGrid g;
  g.width = 13;
  g.height = 9;
  g.lower = Vec2(-0.2, 0.1);
  g.upper = Vec2(1.1, 1.0);
  for (int i = 0; i < g.width * g.height; ++i) g.values.push_back(u(rng) < 0.15 ? 0.0 : u(rng));
  return g;
}

DistanceMoments pixel_by_pixel(const RasterGrid& g, const Points& poly, const Vec2& p) {
  DistanceMoments s;
  for_each_raster_piece(g, poly, [&](int row, int col, const Points& piece) {
    const DistanceMoments d = distance_moments(piece, p);
    s.distance += g.at(row, col) * d.distance;
    s.towards += g.at(row, col) * d.towards;
  });
  return s;
}

void expect_same(const RasterGrid& g, const Points& poly, const std::vector<Vec2>& points) {
  std::vector<DistanceMoments> fast(points.size());
  raster_distance_moments(g, poly, points, fast);
  for (std::size_t t = 0; t < points.size(); ++t) {
    const DistanceMoments ref = pixel_by_pixel(g, poly, points[t]);
    // Scale: the integrals of |q - p| and of 1 over the polygon's box, max value 1.
    Vec2 lo = poly[0], hi = poly[0];
    for (const Vec2& v : poly) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
    const double box = (hi - lo).prod(), reach = (hi - lo).norm() + (points[t] - lo).norm();
    EXPECT_NEAR(fast[t].distance, ref.distance, 1e-12 * box * reach) << "point " << t;
    EXPECT_NEAR(fast[t].towards.x(), ref.towards.x(), 1e-12 * box) << "point " << t;
    EXPECT_NEAR(fast[t].towards.y(), ref.towards.y(), 1e-12 * box) << "point " << t;
  }
}

TEST(RasterDistanceMoments, EqualsPixelByPixelOnRandomPolygons) {
  std::mt19937 rng(24);
  const RasterGrid g = random_grid(rng);
  std::uniform_real_distribution<double> u(0, 1);
  for (int rep = 0; rep < 30; ++rep) {
    const double radius = rep % 3 == 0 ? 0.8 : 0.05 + 0.3 * u(rng);  // some cross the bounds
    const Points poly = random_convex(rng, 3 + rep % 6, Vec2(u(rng), 0.1 + u(rng)), radius);
    std::vector<Vec2> points{poly[0], 0.5 * (poly[0] + poly[1]), Vec2(u(rng), u(rng)),
                             Vec2(3.0, -2.0), Vec2(g.x_edge(4), 0.5)};
    Vec2 mean = Vec2::Zero();
    for (const Vec2& v : poly) mean += v / static_cast<double>(poly.size());
    points.push_back(mean);
    SCOPED_TRACE(rep);
    expect_same(g, poly, points);
  }
}

TEST(RasterDistanceMoments, EdgesOnGridLines) {
  std::mt19937 rng(7);
  const RasterGrid g = random_grid(rng);
  // A rectangle of whole pixels, both orientations, and one sticking out of the grid.
  const double x0 = g.x_edge(2), x1 = g.x_edge(7), y0 = g.y_edge(6), y1 = g.y_edge(1);
  Points rect{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  const std::vector<Vec2> points{{x0, y0}, {0.5 * (x0 + x1), y1}, {0.3, 0.4}, {x1 + 1.0, y0}};
  expect_same(g, rect, points);
  std::reverse(rect.begin(), rect.end());
  expect_same(g, rect, points);
  const Points out{{g.x_edge(10), g.y_edge(3)}, {2.0, g.y_edge(3)}, {2.0, 2.0}, {g.x_edge(10), 2.0}};
  expect_same(g, out, points);
  // A polygon beyond the grid: nothing.
  std::vector<DistanceMoments> none(1);
  raster_distance_moments(g, Points{{5, 5}, {6, 5}, {6, 6}}, std::vector<Vec2>{{0, 0}}, none);
  EXPECT_EQ(none[0].distance, 0.0);
}

}  // namespace
}  // namespace hovcov
