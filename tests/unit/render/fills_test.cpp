// SPDX-License-Identifier: GPL-3.0-or-later
// Tests of the painted fills (convex polygons painted into the canvas after OpenGL, as the
// partition's cells and outline are), pixel by pixel against their definition: a canvas pixel
// whose centre is strictly inside the polygon takes its colour, one strictly outside keeps its
// own; and at the boundary, the half-open rule: polygons that share an edge paint each pixel
// of their union exactly once. Also the default 2x2 box filter against its definition.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "../../../src/render/gl_canvas.hpp"
#include "test_canvas.hpp"
#include "hovcov/render/figures.hpp"

namespace hovcov::render {
namespace {

using detail::paint_fill;
using detail::Rgba8;


// The smallest signed distance of p inside the edge lines of the polygon, ccw or cw (> 0:
// strictly inside, < 0: strictly outside), in the units of p.
double inside_margin(const Vec2& p, const Points& poly) {
  double area2 = 0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[(i + 1) % poly.size()];
    area2 += a.x() * b.y() - a.y() * b.x();
  }
  const double orientation = area2 > 0 ? 1.0 : -1.0;
  double m = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2 a = poly[i], d = poly[(i + 1) % poly.size()] - a;
    m = std::min(m, orientation * (d.x() * (p.y() - a.y()) - d.y() * (p.x() - a.x())) / d.norm());
  }
  return m;
}

// A random convex polygon of 3..9 vertices: points on an ellipse at sorted random angles, cw or
// ccw.
Points random_convex(std::mt19937& rng, double cx, double cy, double rx, double ry) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int n = 3 + static_cast<int>(u(rng) * 7);
  std::vector<double> angles(static_cast<std::size_t>(n));
  for (double& a : angles) a = 2 * M_PI * u(rng);
  std::sort(angles.begin(), angles.end());
  if (u(rng) < 0.5) std::reverse(angles.begin(), angles.end());
  Points p;
  for (double a : angles) p.emplace_back(cx + rx * std::cos(a), cy + ry * std::sin(a));
  return p;
}

TEST(Fills, PaintFillCoversExactlyTheCentresInsideAndBlends) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Rgba8 under{10, 200, 40, 255};
  int tested = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const int scale = 1 + trial % 3;
    const Rgba8 colour{250, 20, 100, static_cast<std::uint8_t>(trial % 2 ? 255 : 64)};
    // Scene pixels; some polygons reach over the canvas's sides.
    const Points poly = random_convex(rng, 30 * u(rng), 25 * u(rng), 2 + 14 * u(rng), 2 + 14 * u(rng));
    Canvas canvas(61, 47, under);
    paint_fill(poly.data(), poly.size(), colour, scale, canvas.px.data(), canvas.w, canvas.h);
    Points canvas_poly;
    for (const Vec2& q : poly) canvas_poly.push_back(q * scale);
    auto mix = [a = colour.a](int src, int dst) { return std::lround((src * a + dst * (255 - a)) / 255.0); };
    for (int y = 0; y < canvas.h; ++y) {
      for (int x = 0; x < canvas.w; ++x) {
        const double m = inside_margin(Vec2(x + 0.5, y + 0.5), canvas_poly);
        if (std::abs(m) < 1e-9) continue;  // on the boundary: the half-open rule, tested below
        const bool in = m > 0;
        const std::uint8_t* p = canvas.at(x, y);
        const long want[3] = {in ? mix(250, 10) : 10, in ? mix(20, 200) : 200, in ? mix(100, 40) : 40};
        for (int k = 0; k < 3; ++k) {
          ASSERT_EQ(p[k], want[k]) << "trial " << trial << " pixel (" << x << ", " << y << ") channel " << k;
        }
        ASSERT_EQ(p[3], 255);
        tested += in;
      }
    }
  }
  EXPECT_GT(tested, 20000);
}

TEST(Fills, RowWindowPaintsTheSameRowsAsTheWhole) {
  const Points poly{{3.2, 1.1}, {27.9, 6.3}, {22.4, 21.7}, {1.5, 17.2}};
  const Rgba8 under{0, 0, 0, 255}, colour{9, 99, 199, 255};
  Canvas whole(57, 45, under), pieces(57, 45, under);
  paint_fill(poly.data(), poly.size(), colour, 2, whole.px.data(), whole.w, whole.h);
  for (int r = 0; r < 45; r += 7) paint_fill(poly.data(), poly.size(), colour, 2, pieces.px.data(), 57, 45, r, r + 7);
  EXPECT_EQ(whole.px, pieces.px);
  Canvas window(57, 45, under);
  paint_fill(poly.data(), poly.size(), colour, 2, window.px.data(), 57, 45, 10, 20);
  for (int y = 0; y < 45; ++y) {
    for (int x = 0; x < 57; ++x) {
      const bool painted = window.at(x, y)[2] == 199;
      ASSERT_EQ(painted, y >= 10 && y < 20 && whole.at(x, y)[2] == 199) << "pixel (" << x << ", " << y << ")";
    }
  }
}

// Convex polygons with their vertices on pixel centres (at scale 1 their edges pass through
// pixel centres: the ties), one cut along a diagonal, one (a rectangle) along a horizontal line
// through centres: each pixel of the whole is painted by exactly one piece, and the whole paints
// the pixels the pieces do.
TEST(Fills, PiecesSharingAnEdgePaintEachPixelOnce) {
  struct Cut {
    Points whole;
    std::vector<Points> pieces;
  };
  const std::vector<Cut> cuts{
      {{{2.5, 1.5}, {20.5, 4.5}, {24.5, 18.5}, {8.5, 22.5}, {1.5, 12.5}},
       {{{2.5, 1.5}, {20.5, 4.5}, {24.5, 18.5}}, {{2.5, 1.5}, {24.5, 18.5}, {8.5, 22.5}, {1.5, 12.5}}}},
      {{{2.5, 2.5}, {20.5, 2.5}, {20.5, 14.5}, {2.5, 14.5}},
       {{{2.5, 2.5}, {20.5, 2.5}, {20.5, 8.5}, {2.5, 8.5}}, {{2.5, 8.5}, {20.5, 8.5}, {20.5, 14.5}, {2.5, 14.5}}}}};
  const Rgba8 under{0, 0, 0, 255};
  for (int scale : {1, 2}) {
   for (const auto& [whole, pieces] : cuts) {
    Canvas all(60, 50, under), count(60, 50, under);
    paint_fill(whole.data(), whole.size(), Rgba8{255, 0, 0, 255}, scale, all.px.data(), all.w, all.h);
    for (const Points& piece : pieces) {
      Canvas one(60, 50, under);
      paint_fill(piece.data(), piece.size(), Rgba8{1, 0, 0, 255}, scale, one.px.data(), one.w, one.h);
      for (std::size_t i = 0; i < one.px.size(); i += 4) count.px[i] = static_cast<std::uint8_t>(count.px[i] + one.px[i]);
    }
    int painted = 0;
    for (int y = 0; y < all.h; ++y) {
      for (int x = 0; x < all.w; ++x) {
        ASSERT_EQ(count.at(x, y)[0], all.at(x, y)[0] == 255 ? 1 : 0) << "scale " << scale << " pixel (" << x << ", " << y << ")";
        painted += all.at(x, y)[0] == 255;
      }
    }
    EXPECT_GT(painted, 200 * scale * scale);
   }
  }
}

TEST(Fills, OffCanvasHugeAndNotFinitePolygons) {
  const Rgba8 under{10, 200, 40, 255}, colour{1, 2, 3, 255};
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  Canvas c(13, 11, under);
  for (const Points& p : {Points{{-50, -50}, {-40, -50}, {-45, -40}}, Points{{1e300, 3}, {2e300, 3}, {1e300, 9}},
                          Points{{nan, 3}, {5, 3}, {4, 9}}, Points{{1, 1}, {inf, 3}, {4, 9}},
                          Points{{1, 1}, {5, 1}, {9, 1}}, Points{{1, 1}, {5, 5}}}) {
    paint_fill(p.data(), p.size(), colour, 2, c.px.data(), c.w, c.h);
  }
  for (int y = 0; y < c.h; ++y) {
    for (int x = 0; x < c.w; ++x) ASSERT_EQ(c.at(x, y)[0], under.r) << "pixel (" << x << ", " << y << ")";
  }
  const Points huge{{-1e9, -1e9}, {1e9, -1e9}, {1e9, 1e9}, {-1e9, 1e9}};
  paint_fill(huge.data(), huge.size(), colour, 2, c.px.data(), c.w, c.h);
  for (int y = 0; y < c.h; ++y) {
    for (int x = 0; x < c.w; ++x) {
      const std::uint8_t* p = c.at(x, y);
      ASSERT_TRUE(p[0] == 1 && p[1] == 2 && p[2] == 3 && p[3] == 255) << "pixel (" << x << ", " << y << ")";
    }
  }
}

// A scene of fills and rounds only is painted without OpenGL; the same scene with one triangle
// of zero area (drawn by OpenGL, covering nothing) gives the same pixels: the canvas cleared
// here is OpenGL's clear.
TEST(Fills, ASceneWithoutTrianglesGivesOpenGLsPixels) {
  for (int ss : {1, 2, 3}) {
    detail::Scene scene;
    scene.paint_convex({{10.3, 12.1}, {90.7, 20.2}, {60.2, 70.9}}, Rgba8{200, 30, 60, 255});
    scene.paint_convex({{40.0, 5.0}, {120.5, 5.0}, {120.5, 40.25}, {40.0, 40.25}}, Rgba8{20, 130, 250, 100});
    scene.paint_polyline({{5.0, 90.0}, {70.0, 60.0}, {125.0, 95.0}}, 3.5, Rgba8{0, 0, 0, 255}, false);
    scene.disc(Vec2(64.2, 48.7), 9.0, Rgba8{0, 0, 0, 255});
    const Image painted = detail::rasterize(scene, 128, 100, ss, Rgb{240, 235, 220});
    scene.triangle(Vec2(3, 3), Vec2(3, 3), Vec2(3, 3), Rgba8{255, 0, 0, 255});
    ASSERT_GT(scene.vertex_count(), 0u);
    const Image drawn = detail::rasterize(scene, 128, 100, ss, Rgb{240, 235, 220});
    EXPECT_EQ(painted.pixels(), drawn.pixels()) << "supersample " << ss;
    EXPECT_EQ(painted.at(1, 1), (Rgb{240, 235, 220}));
    EXPECT_EQ(painted.at(30, 25), (Rgb{200, 30, 60}));
  }
}

// The 2x2 box filter (vectorised four image pixels at a time, the rest one by one) against its
// definition on random bytes, for widths around multiples of four.
TEST(BoxFilter, EachChannelIsTheMeanOfFourBytesRoundedHalfUp) {
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> byte(0, 255);
  std::vector<std::uint16_t> sum;
  for (int width : {1, 2, 3, 4, 5, 6, 7, 8, 9, 12, 13, 31, 1023, 1024}) {
    std::vector<std::uint8_t> r0(8 * static_cast<std::size_t>(width)), r1(r0.size()), dst(3 * static_cast<std::size_t>(width) + 1, 7);
    for (auto& b : r0) b = static_cast<std::uint8_t>(byte(rng));
    for (auto& b : r1) b = static_cast<std::uint8_t>(byte(rng));
    if (width == 13) std::fill(r0.begin(), r0.end(), 255), std::fill(r1.begin(), r1.end(), 255);
    detail::downsample_2x2(r0.data(), r1.data(), dst.data(), width, sum);
    for (int x = 0; x < width; ++x) {
      for (int c = 0; c < 3; ++c) {
        const int s = r0[8 * x + c] + r0[8 * x + 4 + c] + r1[8 * x + c] + r1[8 * x + 4 + c];
        ASSERT_EQ(dst[3 * static_cast<std::size_t>(x) + c], (s + 2) / 4) << "width " << width << " pixel " << x << " channel " << c;
      }
    }
    EXPECT_EQ(dst.back(), 7) << "width " << width << ": a byte written past the row";
  }
}

}  // namespace
}  // namespace hovcov::render
