// SPDX-License-Identifier: GPL-3.0-or-later
// Tests of hovcov/render/run_animation.hpp's frames: drawn in the region itself (a region with
// holes: no cell colour in a hole or outside a non-convex outer ring, each point in its k-set's
// colour, the same pixels as the partition picture of that step), and a moving density drawn
// at each frame's time (the heat map's peak follows the Gaussian).
#include "hovcov/render/run_animation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "hovcov/density/density_over_time.hpp"
#include "hovcov/error.hpp"
#include "hovcov/render/colour_map.hpp"

namespace hovcov::render {
namespace {

// An L-shaped floor (the notch [1, 2] x [1, 2] is outside Q) with a square pillar.
Region floor_plan() {
  return Region({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}, {{{0.4, 0.4}, {0.7, 0.4}, {0.7, 0.7}, {0.4, 0.7}}});
}

Rgb pixel_at(const Image& im, const Vec2& px) {
  return im.at(static_cast<int>(std::floor(px.x())), static_cast<int>(std::floor(px.y())));
}

// Two steps of six agents in the floor plan.
Trajectories two_steps() {
  Trajectories t;
  t.times = {0.0, 1.0};
  t.positions = {{{0.2, 0.2}, {1.5, 0.3}, {0.3, 1.6}, {0.9, 0.5}, {0.6, 1.2}, {1.8, 0.8}},
                 {{0.25, 0.15}, {1.4, 0.4}, {0.35, 1.5}, {0.95, 0.6}, {0.5, 1.1}, {1.7, 0.7}}};
  return t;
}

TEST(RunAnimationFrame, RegionWithHolesIsDrawnFromTheCellsPieces) {
  const Region Q = floor_plan();
  const Trajectories run = two_steps();
  const CostSeries cost{{0.0, 1.0}, {0.5, 0.4}};
  FigureStyle style;
  style.width = 240;
  const AnimationContent content;
  const Image frame = run_animation_frame(Q, 2, run, cost, style, content, 1);
  // The partition picture of step 1, with the same trail and title: the same pixels.
  const OrderKDiagram diagram(run.positions[1], Q, 2);
  PartitionPicture picture;
  picture.title = title_line(1.0, 0.4);
  picture.trail = &run;
  const Image expected = render_partition(diagram, style, picture);
  ASSERT_EQ(frame.width(), expected.width());
  ASSERT_EQ(frame.height(), expected.height());
  EXPECT_TRUE(frame.pixels() == expected.pixels());

  const WorldFrame f = world_frame(Q.hull(), style, false, true);
  // Inside the pillar: its fill; in the notch (outside Q, inside its hull): the background.
  EXPECT_EQ(pixel_at(frame, f.to_pixel({0.55, 0.55})), style.obstacle_colour);
  for (const Vec2& q : {Vec2(1.5, 1.5), Vec2(1.3, 1.7), Vec2(1.8, 1.2)}) {
    EXPECT_EQ(pixel_at(frame, f.to_pixel(q)), style.background) << q.transpose();
  }
  // Points of Q clear of cell edges and agents: the colour of their k-set's cell.
  const std::vector<int> colour = cell_colouring(diagram);
  int checked = 0;
  for (double x = 0.05; x < 2; x += 0.1) {
    for (double y = 0.05; y < 2; y += 0.1) {
      const Vec2 q(x, y);
      if (!Q.contains(q) || (q - Vec2(0.55, 0.55)).cwiseAbs().maxCoeff() < 0.25) continue;
      std::vector<int> order(6);
      std::iota(order.begin(), order.end(), 0);
      const Points& p = run.positions[1];
      std::sort(order.begin(), order.end(), [&](int a, int b) { return (p[a] - q).norm() < (p[b] - q).norm(); });
      const double gap = (p[order[2]] - q).norm() - (p[order[1]] - q).norm();
      if (gap < 0.08 || (p[order[0]] - q).norm() < 0.08) continue;
      // Clear of Q's boundary too (the outline).
      if (std::min({x, y, 2 - std::max(x, y), std::abs(x - 1) + (y < 1), std::abs(y - 1) + (x < 1)}) < 0.06) continue;
      std::vector<int> T(order.begin(), order.begin() + 2);
      std::sort(T.begin(), T.end());
      const auto& cells = diagram.cells();
      const auto c = std::find_if(cells.begin(), cells.end(), [&](const OrderKCell& cell) { return cell.sites == T; });
      ASSERT_NE(c, cells.end());
      EXPECT_EQ(pixel_at(frame, f.to_pixel(q)), pastel_colour(colour[static_cast<std::size_t>(c - cells.begin())]))
          << q.transpose();
      ++checked;
    }
  }
  EXPECT_GE(checked, 40);
  EXPECT_THROW(run_animation_frame(Q, 2, run, cost, style, content, 2), InvalidInput);
}

// A run with events: agents 1 and 4 have left by step 1 (held where they were last), so the
// frame is the partition of the four present, and a wrong team list is refused.
TEST(RunAnimationFrame, ChangingTeamIsDrawnFromTheAgentsPresent) {
  const Region Q({{0, 0}, {2, 0}, {2, 2}, {0, 2}});
  Trajectories run = two_steps();
  run.present = {{0, 1, 2, 3, 4, 5}, {0, 2, 3, 5}};
  const CostSeries cost{{0.0, 1.0}, {0.5, 0.4}};
  FigureStyle style;
  style.width = 200;
  const AnimationContent content;
  const Image frame = run_animation_frame(Q, 2, run, cost, style, content, 1);
  const Points& p = run.positions[1];
  PartitionPicture picture;
  picture.title = title_line(1.0, 0.4);
  picture.trail = &run;
  const Image four = render_partition(OrderKDiagram(Points{p[0], p[2], p[3], p[5]}, Q, 2), style, picture);
  const Image six = render_partition(OrderKDiagram(p, Q, 2), style, picture);
  EXPECT_TRUE(frame.pixels() == four.pixels());
  EXPECT_FALSE(frame.pixels() == six.pixels());  // the check can tell the teams apart
  for (const std::vector<std::vector<int>>& bad :
       {std::vector<std::vector<int>>{{0, 1, 2, 3, 4, 5}},  // one list for two steps
        std::vector<std::vector<int>>{{0, 1, 2, 3, 4, 5}, {0, 3, 2, 5}},  // not ascending
        std::vector<std::vector<int>>{{0, 1, 2, 3, 4, 5}, {0, 2, 6}}}) {  // no agent 6
    Trajectories broken = run;
    broken.present = bad;
    EXPECT_THROW(run_animation_frame(Q, 2, broken, cost, style, content, 1), InvalidInput);
  }
}

TEST(RunAnimationFrame, MovingDensityIsDrawnAtTheFramesTime) {
  const Region Q(ConvexPolygon({{0, 0}, {1, 0}, {1, 1}, {0, 1}}));
  MovingGaussianComponent g;
  g.start = {1.0, Vec2(0.25, 0.5), Eigen::Matrix2d::Identity() * 0.004};
  g.velocity = Vec2(0.5, 0.0);  // the mean at (0.75, 0.5) at t = 1
  const MovingGaussianMixture phi({g});
  Trajectories run;
  run.positions.assign(2, Points{{0.1, 0.1}, {0.9, 0.15}, {0.5, 0.9}});
  const CostSeries cost{{0.0, 1.0}, {0.3, 0.3}};
  FigureStyle style;
  style.width = 200;
  style.layers.colour_bar = false;
  AnimationContent content;
  content.density_over_time = &phi;
  const Image at0 = run_animation_frame(Q, 1, run, cost, style, content, 0);
  const Image at1 = run_animation_frame(Q, 1, run, cost, style, content, 1);
  const WorldFrame f = world_frame(Q.hull(), style, false, true);
  auto distance = [](Rgb a, Rgb b) { return std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b); };
  const Rgb top = colour_at(ColourMap::viridis, 1.0), bottom = colour_at(ColourMap::viridis, 0.0);
  EXPECT_LE(distance(pixel_at(at0, f.to_pixel({0.25, 0.5})), top), 12);
  EXPECT_LE(distance(pixel_at(at0, f.to_pixel({0.75, 0.5})), bottom), 12);
  EXPECT_LE(distance(pixel_at(at1, f.to_pixel({0.75, 0.5})), top), 12);
  EXPECT_LE(distance(pixel_at(at1, f.to_pixel({0.25, 0.5})), bottom), 12);
}

// The frames share one colour scale: a target whose weight fades from 1 to 1/4 has its peak in
// the top colour at t = 0 and in the colour of 1/4 at t = 1 (not stretched to the top again).
TEST(RunAnimationFrame, MovingDensityFramesShareOneColourScale) {
  const Region Q(ConvexPolygon({{0, 0}, {1, 0}, {1, 1}, {0, 1}}));
  MovingGaussianComponent g;
  g.start = {1.0, Vec2(0.5, 0.5), Eigen::Matrix2d::Identity() * 0.004};
  g.waypoints = {{0.0, Vec2(0.5, 0.5), 1.0}, {1.0, Vec2(0.5, 0.5), 0.25}};
  const MovingGaussianMixture phi({g});
  Trajectories run;
  run.positions.assign(3, Points{{0.1, 0.1}, {0.9, 0.15}, {0.5, 0.9}});
  const CostSeries cost{{0.0, 0.5, 1.0}, {0.3, 0.3, 0.3}};
  FigureStyle style;
  style.width = 200;
  AnimationContent content;
  content.density_over_time = &phi;
  const WorldFrame f = world_frame(Q.hull(), style, true, true);
  auto distance = [](Rgb a, Rgb b) { return std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b); };
  const Vec2 peak = f.to_pixel({0.5, 0.5});
  const Image at0 = run_animation_frame(Q, 1, run, cost, style, content, 0, 2);
  const Image at1 = run_animation_frame(Q, 1, run, cost, style, content, 2, 2);
  EXPECT_LE(distance(pixel_at(at0, peak), colour_at(ColourMap::viridis, 1.0)), 12);
  EXPECT_LE(distance(pixel_at(at1, peak), colour_at(ColourMap::viridis, 0.25)), 15);
  EXPECT_GT(distance(pixel_at(at1, peak), colour_at(ColourMap::viridis, 1.0)), 100);
  // Step 1 is not a frame when every = 2 (steps 0 and 2 are).
  EXPECT_THROW(run_animation_frame(Q, 1, run, cost, style, content, 1, 2), InvalidInput);
  EXPECT_THROW(run_animation_frame(Q, 1, run, cost, style, content, 0, 0), InvalidInput);
}

}  // namespace
}  // namespace hovcov::render
