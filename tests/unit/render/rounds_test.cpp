// SPDX-License-Identifier: GPL-3.0-or-later
// Tests of the rounds (discs and rings), which are painted into the canvas after OpenGL, pixel
// by pixel against their definition: a canvas pixel takes the round's colour exactly when its
// centre lies in the annulus inner <= d <= outer, and an image pixel is the rounded mean of its
// supersample x supersample canvas pixels.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "../../../src/render/gl_canvas.hpp"
#include "test_canvas.hpp"
#include "hovcov/render/figures.hpp"

namespace hovcov::render {
namespace {

using detail::paint_round;
using detail::Rgba8;
using detail::Scene;

std::string str(Rgb c) {
  std::string s = std::to_string(c.r);  // built by appending: GCC 12 warns on "(" + string&&
  s.append(",").append(std::to_string(c.g)).append(",").append(std::to_string(c.b));
  return s;
}

// The trajectory picture of one step: at each agent the start disc and, on top, the final ring
// (inner 13, outer 17 pixels about the same centre; disc radius 10). Each image pixel near an
// agent is compared with the mean of its canvas pixels, each of which is the disc's, the ring's
// or the background's colour by the distance of its centre.
TEST(Rounds, PicturePixelsAreTheMeanOfCanvasPixelsInTheAnnulus) {
  const ConvexPolygon region({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  Trajectories tr;
  tr.times = {0.0};
  // The last agent sits on image row 128, a boundary of the row blocks painted in parallel.
  tr.positions = {{Vec2(0.4137, 0.5821), Vec2(0.7071, 0.3003), Vec2(0.25, 0.25), Vec2(0.6, 0.7717391304347826)}};
  for (int ss : {1, 2, 3}) {
    FigureStyle style;
    style.width = style.height = 512;  // lengths scale by 1/2
    style.supersample = ss;
    style.trajectory_width = 0.0;
    style.start_radius = 20.0;
    style.final_radius = 30.0;
    style.final_ring_width = 8.0;
    const Image im = render_trajectories(region, tr, style);
    const WorldFrame f = world_frame(region, style);
    const double disc = 10.0 * ss, inner = 13.0 * ss, outer = 17.0 * ss;  // canvas pixels
    const int n = ss * ss;
    int exact = 0, mixed = 0;
    for (const Vec2& p : tr.positions.front()) {
      const Vec2 c = f.to_pixel(p) * ss;  // the centre in canvas pixels
      const int x0 = static_cast<int>(c.x() / ss), y0 = static_cast<int>(c.y() / ss);
      for (int y = y0 - 20; y <= y0 + 20; ++y) {
        for (int x = x0 - 20; x <= x0 + 20; ++x) {
          int sum[3] = {0, 0, 0}, kinds = 0, last = -1;
          for (int j = 0; j < ss; ++j) {
            for (int i = 0; i < ss; ++i) {
              const double dx = x * ss + i + 0.5 - c.x(), dy = y * ss + j + 0.5 - c.y();
              const double d2 = dx * dx + dy * dy;
              const int kind = d2 <= disc * disc ? 0 : (d2 >= inner * inner && d2 <= outer * outer) ? 1 : 2;
              const Rgb col = kind == 0 ? style.agent_colour : kind == 1 ? style.final_colour : style.background;
              sum[0] += col.r, sum[1] += col.g, sum[2] += col.b;
              if (kind != last) ++kinds, last = kind;
            }
          }
          auto mean = [&](int s) { return static_cast<std::uint8_t>((s + n / 2) / n); };
          const Rgb want{mean(sum[0]), mean(sum[1]), mean(sum[2])};
          ASSERT_EQ(im.at(x, y), want) << "supersample " << ss << ", pixel (" << x << ", " << y << "): "
                                       << str(im.at(x, y)) << " instead of " << str(want);
          ++(kinds > 1 ? mixed : exact);
        }
      }
    }
    EXPECT_GT(exact, 3000) << "supersample " << ss;
    if (ss > 1) {
      EXPECT_GT(mixed, 100) << "supersample " << ss << ": the boundaries are antialiased";
    }
  }
}

// paint_round alone on a small canvas: translucent blending, a ring, and rounds partly or wholly
// off the canvas, huge or not finite.
TEST(Rounds, PaintRoundCoversExactlyTheCentresInTheAnnulusAndBlends) {
  const Rgba8 under{10, 200, 40, 255};
  const Rgba8 colour{250, 20, 100, 64};
  const int scale = 2;
  const Scene::Round ring{Vec2(9.3, 7.71), 6.2, 2.5, colour};  // scene pixels
  Canvas canvas(37, 29, under);
  paint_round(ring, scale, canvas.px.data(), canvas.w, canvas.h);
  int inside = 0;
  for (int y = 0; y < canvas.h; ++y) {
    for (int x = 0; x < canvas.w; ++x) {
      const double dx = x + 0.5 - 9.3 * scale, dy = y + 0.5 - 7.71 * scale, d2 = dx * dx + dy * dy;
      const bool in = d2 <= (6.2 * scale) * (6.2 * scale) && d2 >= (2.5 * scale) * (2.5 * scale);
      const std::uint8_t* p = canvas.at(x, y);
      auto mix = [](int src, int dst) { return std::lround((src * 64 + dst * 191) / 255.0); };
      const long want[3] = {in ? mix(250, 10) : 10, in ? mix(20, 200) : 200, in ? mix(100, 40) : 40};
      for (int k = 0; k < 3; ++k) ASSERT_EQ(p[k], want[k]) << "pixel (" << x << ", " << y << ") channel " << k;
      ASSERT_EQ(p[3], 255);
      inside += in;
    }
  }
  EXPECT_GT(inside, 300);

  // A disc far larger than the canvas covers all of it; rounds off the canvas, or with a centre
  // or radius that is not finite, leave it alone.
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  Canvas c2(13, 11, under);
  for (const Scene::Round& r : {Scene::Round{Vec2(-50, -50), 40, 0, colour}, Scene::Round{Vec2(1e300, 3), 5, 0, colour},
                                Scene::Round{Vec2(nan, 3), 5, 0, colour}, Scene::Round{Vec2(3, 3), inf, 0, colour},
                                Scene::Round{Vec2(3, 3), nan, 0, colour}, Scene::Round{Vec2(3, 3), -2, 0, colour},
                                Scene::Round{Vec2(3, 3), 40, 45, colour}}) {
    paint_round(r, scale, c2.px.data(), c2.w, c2.h);
  }
  for (int y = 0; y < c2.h; ++y) {
    for (int x = 0; x < c2.w; ++x) ASSERT_EQ(c2.at(x, y)[0], under.r) << "pixel (" << x << ", " << y << ")";
  }
  paint_round({Vec2(3, 2), 1e9, 0, Rgba8{1, 2, 3, 255}}, scale, c2.px.data(), c2.w, c2.h);
  for (int y = 0; y < c2.h; ++y) {
    for (int x = 0; x < c2.w; ++x) {
      const std::uint8_t* p = c2.at(x, y);
      ASSERT_TRUE(p[0] == 1 && p[1] == 2 && p[2] == 3 && p[3] == 255) << "pixel (" << x << ", " << y << ")";
    }
  }
}

}  // namespace
}  // namespace hovcov::render
