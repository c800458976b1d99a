// SPDX-License-Identifier: GPL-3.0-or-later
// RasterSequence: phi(., t) is the frames' pixel-wise linear interpolation (checked at pixel
// centres against the test's own interpolation), held outside the frames' times; dphi/dt is the
// exact central difference of phi in t; the tracking law's dC_W/dt, integrated from the rate's
// pixels (raster_moments), matches the central difference in t of C_W evaluated afresh at
// t +- h; broken sequences are refused naming the frame.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "hovcov/control/tracking.hpp"
#include "hovcov/coverage/evaluate.hpp"
#include "hovcov/cost/make_cost.hpp"
#include "hovcov/density/raster_sequence.hpp"
#include "hovcov/error.hpp"
#include "hovcov/voronoi/order_k_diagram.hpp"

namespace hovcov {
namespace {

// A w x h grid over [0, 1]^2 with values from the generator (in [lo, 1]).
RasterGrid random_grid(int w, int h, std::mt19937_64& rng, double lo = 0.0) {
  RasterGrid g;
  g.width = w;
  g.height = h;
  g.lower = Vec2(0, 0);
  g.upper = Vec2(1, 1);
  std::uniform_real_distribution<double> u(lo, 1.0);
  for (int i = 0; i < w * h; ++i) g.values.push_back(u(rng));
  return g;
}

// Pixel (row, col)'s centre (row 0 at the top).
Vec2 centre(const RasterGrid& g, int row, int col) {
  return Vec2((col + 0.5) / g.width, 1.0 - (row + 0.5) / g.height);
}

struct Fixture {
  std::mt19937_64 rng{2026};
  std::vector<RasterFrame> frames;
  Fixture() {
    frames.push_back({1.0, random_grid(5, 4, rng)});
    frames.push_back({2.5, random_grid(5, 4, rng)});
    frames.push_back({4.0, random_grid(5, 4, rng, 0.2)});
  }
};

TEST(RasterSequence, LinearInTimeBetweenFramesHeldOutside) {
  Fixture f;
  const RasterSequence seq(f.frames);
  const std::vector<RasterFrame>& fr = f.frames;
  for (double t : {-3.0, 0.0, 1.0, 1.2, 2.0, 2.5, 3.1, 3.999, 4.0, 9.0}) {
    const auto phi = seq.at(t);
    for (int row = 0; row < 4; ++row) {
      for (int col = 0; col < 5; ++col) {
        double want = 0.0;
        if (t <= 1.0) {
          want = fr[0].grid.at(row, col);
        } else if (t >= 4.0) {
          want = fr[2].grid.at(row, col);
        } else {
          const std::size_t j = t < 2.5 ? 0 : 1;
          const double s = (t - fr[j].t) / (fr[j + 1].t - fr[j].t);
          want = (1 - s) * fr[j].grid.at(row, col) + s * fr[j + 1].grid.at(row, col);
        }
        EXPECT_NEAR(phi->value(centre(fr[0].grid, row, col)), want, 1e-15) << "t " << t << " pixel " << row << "," << col;
      }
    }
    EXPECT_EQ(phi->value(Vec2(1.5, 0.5)), 0.0);  // outside the bounds
  }
}

TEST(RasterSequence, RateIsTheExactTimeDerivative) {
  Fixture f;
  const RasterSequence seq(f.frames);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double h = 1e-3;
  for (double t : {1.3, 2.0, 2.9, 3.7}) {
    for (int k = 0; k < 50; ++k) {
      const Vec2 q(u(f.rng), u(f.rng));
      const double fd = (seq.at(t + h)->value(q) - seq.at(t - h)->value(q)) / (2 * h);
      EXPECT_NEAR(seq.rate(q, t), fd, 1e-11) << "t " << t;  // phi is linear in t: exact but rounding
    }
  }
  // At a frame time, the segment that starts there; outside the frames' span, zero.
  const Vec2 q = centre(f.frames[0].grid, 1, 2);
  const double second = (f.frames[2].grid.at(1, 2) - f.frames[1].grid.at(1, 2)) / 1.5;
  EXPECT_DOUBLE_EQ(seq.rate(q, 2.5), second);
  EXPECT_EQ(seq.rate(q, 0.5), 0.0);
  EXPECT_EQ(seq.rate(q, 4.0), 0.0);
  EXPECT_EQ(seq.rate(Vec2(-0.1, 0.5), 2.0), 0.0);
  ASSERT_NE(seq.rate_grid(2.0), nullptr);
}

// dC_W/dt from the rate's pixels against the central difference of C_W at fixed positions.
TEST(RasterSequence, TrackingCentroidRatesMatchTheTimeDifferenceOfCentroids) {
  Fixture f;
  const RasterSequence seq(f.frames);
  const Points sites{{0.2, 0.3}, {0.7, 0.2}, {0.5, 0.6}, {0.15, 0.85}, {0.8, 0.75}, {0.45, 0.35}};
  const ConvexPolygon square({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  const std::unique_ptr<CostFunction> cost = make_cost(CostSpec{});
  for (int k : {1, 2}) {
    const OrderKDiagram d(sites, square, k);
    const double t = 2.0, h = 1e-4;
    const coverage::Evaluation e = coverage::evaluate(d, *seq.at(t), *cost);
    const Points rates = control::centroid_rates(d, e, seq, t, 1e-12);
    const Points plus = coverage::evaluate(d, *seq.at(t + h), *cost).centroid_W;
    const Points minus = coverage::evaluate(d, *seq.at(t - h), *cost).centroid_W;
    for (std::size_t i = 0; i < sites.size(); ++i) {
      const Vec2 fd = (plus[i] - minus[i]) / (2 * h);
      EXPECT_NEAR((rates[i] - fd).norm(), 0.0, 1e-7 * (1 + fd.norm())) << "k " << k << " agent " << i;
    }
  }
}

TEST(RasterSequence, BrokenSequencesNameTheFrame) {
  Fixture f;
  auto expect_throw = [](std::vector<RasterFrame> frames, const std::string& fragment) {
    try {
      const RasterSequence seq(std::move(frames));
      ADD_FAILURE() << "no error, expected " << fragment;
    } catch (const InvalidInput& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  expect_throw({f.frames[0]}, "needs at least 2 frames");
  auto frames = f.frames;
  frames[2].t = 2.5;
  expect_throw(frames, "frame 2: time is not after the previous frame's");
  frames = f.frames;
  frames[1].grid = random_grid(4, 4, f.rng);
  expect_throw(frames, "frame 1: image is 4x4 pixels, frame 0's is 5x4");
  frames = f.frames;
  frames[1].grid.upper = Vec2(2, 1);
  expect_throw(frames, "frame 1: bounds differ");
  frames = f.frames;
  frames[2].grid.values[3] = -1.0;
  expect_throw(frames, "frame 2: ");
}

}  // namespace
}  // namespace hovcov
