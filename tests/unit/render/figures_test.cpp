// SPDX-License-Identifier: GPL-3.0-or-later
// Tests of hovcov/render/figures.hpp, on decoded pixels: each cell's interior has its colour, its
// edges the edge colour, the outside of the region the background; the cost curve's pixels are
// where H(t) maps and nowhere else; the same input gives the same bytes.
#include "hovcov/render/figures.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <thread>

#include "hovcov/density/gaussian_mixture.hpp"
#include "hovcov/error.hpp"
#include "hovcov/io/error.hpp"

namespace hovcov::render {
namespace {

namespace fs = std::filesystem;

ConvexPolygon hexagon() {
  Points v;
  for (int i = 0; i < 6; ++i) {
    const double a = 2 * M_PI * i / 6 + 0.2;
    v.emplace_back(0.5 + 0.5 * std::cos(a), 0.5 + 0.45 * std::sin(a));
  }
  return ConvexPolygon(v);
}

Points random_sites(int n, unsigned seed, const ConvexPolygon& region) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Points p;
  while (static_cast<int>(p.size()) < n) {
    const Vec2 q(u(rng), u(rng));
    if (region.contains(q)) p.push_back(q);
  }
  return p;
}

double distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double len2 = d.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * d)).norm();
}

// Largest signed distance of p beyond an edge line of the ccw polygon (> 0: outside; for a
// point outside a convex polygon, a lower bound of its distance to it).
double outside_offset(const Vec2& p, const Points& ccw) {
  double m = -1e300;
  for (std::size_t i = 0; i < ccw.size(); ++i) {
    const Vec2 a = ccw[i], d = ccw[(i + 1) % ccw.size()] - a;
    m = std::max(m, (d.x() * (a.y() - p.y()) - d.y() * (a.x() - p.x())) / d.norm());
  }
  return m;
}

Rgb pixel_at(const Image& im, const Vec2& px) {
  return im.at(static_cast<int>(std::floor(px.x())), static_cast<int>(std::floor(px.y())));
}

std::string str(Rgb c) {
  return "(" + std::to_string(c.r) + "," + std::to_string(c.g) + "," + std::to_string(c.b) + ")";
}

// (order, supersample): the default 2 has its own box filter, the other factors the general one.
class PartitionPixels : public ::testing::TestWithParam<std::pair<int, int>> {};

TEST_P(PartitionPixels, CellsEdgesAndOutsideHaveTheirColours) {
  const auto [order, supersample] = GetParam();
  const ConvexPolygon region = hexagon();
  const OrderKDiagram diagram(random_sites(14, 5, region), region, order);
  FigureStyle style;
  style.supersample = supersample;
  const Image im = decode_png(encode_png(render_partition(diagram, style)));
  // Axes on by default; the height follows the region's aspect (issue 22).
  const RegionLayout layout = region_layout(region, style);
  ASSERT_EQ(im.width(), 1024);
  ASSERT_EQ(im.height(), layout.height);
  ASSERT_LT(std::abs(layout.height - 1024 * 0.9), 100);
  const WorldFrame frame = layout.frame;
  const std::vector<int> colour = cell_colouring(diagram);
  Points sites_px;
  for (const Vec2& p : diagram.sites()) sites_px.push_back(frame.to_pixel(p));
  auto near_agent = [&](const Vec2& px, double r) {
    for (const Vec2& s : sites_px) {
      if ((s - px).norm() < r) return true;
    }
    return false;
  };

  int interiors = 0, edges = 0;
  for (std::size_t c = 0; c < diagram.cells().size(); ++c) {
    const Points& poly = diagram.cells()[c].polygon;
    // Interior: the centroid, if clear of edges and agent dots.
    const Vec2 centre = frame.to_pixel(diagram.cells()[c].centroid);
    double to_edge = 1e300;
    for (std::size_t i = 0; i < poly.size(); ++i) {
      to_edge = std::min(to_edge, distance_to_segment(centre, frame.to_pixel(poly[i]),
                                                      frame.to_pixel(poly[(i + 1) % poly.size()])));
    }
    if (to_edge > style.edge_width + 2 && !near_agent(centre, style.agent_radius + 3)) {
      EXPECT_EQ(pixel_at(im, centre), pastel_colour(colour[c])) << "cell " << c << " at " << centre.transpose();
      ++interiors;
    }
    // Edges: the midpoint of each edge long enough to have one clear of corners and agents; an
    // edge on the region's boundary is under the outline.
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const Vec2 a = frame.to_pixel(poly[i]), b = frame.to_pixel(poly[(i + 1) % poly.size()]);
      const Vec2 mid = (a + b) / 2;
      if ((b - a).norm() < 6 * style.edge_width || near_agent(mid, style.agent_radius + 3)) continue;
      const bool on_boundary = std::abs(outside_offset(poly[i], region.vertices())) < 1e-12 &&
                               std::abs(outside_offset(poly[(i + 1) % poly.size()], region.vertices())) < 1e-12 &&
                               std::abs(outside_offset((poly[i] + poly[(i + 1) % poly.size()]) / 2,
                                                       region.vertices())) < 1e-12;
      const Rgb expected = on_boundary ? style.outline_colour : style.edge_colour;
      EXPECT_EQ(pixel_at(im, mid), expected) << "cell " << c << " edge " << i << " got " << str(pixel_at(im, mid));
      ++edges;
    }
  }
  EXPECT_GE(interiors, static_cast<int>(diagram.cells().size()) / 2);
  EXPECT_GE(edges, static_cast<int>(diagram.cells().size()));

  // Outside the region (clear of the outline's antialiasing) and inside the axes' box (clear of
  // its lines): the background.
  int outside = 0;
  const int inner = static_cast<int>(std::ceil(style.axis_width)) + 2;
  for (int y = static_cast<int>(layout.top) + inner; y < static_cast<int>(layout.bottom) - inner; ++y) {
    for (int x = static_cast<int>(layout.left) + inner; x < static_cast<int>(layout.right) - inner; ++x) {
      const Vec2 centre_px(x + 0.5, y + 0.5);
      const Vec2 q((centre_px.x() - frame.origin.x()) / frame.scale, (frame.origin.y() - centre_px.y()) / frame.scale);
      if (outside_offset(q, region.vertices()) * frame.scale > style.outline_width / 2 + 1.5) {
        ASSERT_EQ(im.at(x, y), style.background) << "pixel " << x << "," << y;
        ++outside;
      }
    }
  }
  EXPECT_GT(outside, 60000);
}

INSTANTIATE_TEST_SUITE_P(OrdersAndSupersampling, PartitionPixels,
                         ::testing::Values(std::pair{1, 2}, std::pair{2, 2}, std::pair{3, 2}, std::pair{2, 1},
                                           std::pair{2, 3}));

TEST(CellColouring, AdjacentCellsDifferAndItIsGreedy) {
  const ConvexPolygon region({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  const OrderKDiagram diagram(random_sites(60, 11, region), region, 2);
  const std::vector<int> colour = cell_colouring(diagram);
  ASSERT_EQ(colour.size(), diagram.cells().size());
  for (std::size_t c = 0; c < colour.size(); ++c) {
    std::vector<char> used;
    for (int d : diagram.adjacency()[c]) {
      EXPECT_NE(colour[c], colour[static_cast<std::size_t>(d)]) << c << " and " << d;
      if (static_cast<std::size_t>(d) < c) {
        used.resize(std::max<std::size_t>(used.size(), colour[static_cast<std::size_t>(d)] + 1u), 0);
        used[static_cast<std::size_t>(colour[static_cast<std::size_t>(d)])] = 1;
      }
    }
    // Greedy: the smallest colour not used by a lower-indexed neighbour.
    int smallest = 0;
    while (smallest < static_cast<int>(used.size()) && used[static_cast<std::size_t>(smallest)]) ++smallest;
    EXPECT_EQ(colour[c], smallest);
  }
  EXPECT_EQ(cell_colouring(diagram), colour);
  for (int i = 0; i < 40; ++i) {
    for (int j = 0; j < i; ++j) EXPECT_NE(pastel_colour(i), pastel_colour(j)) << i << " " << j;
  }
}

TEST(PartitionPictureSize, IsConfigurable) {
  const ConvexPolygon region({{0, 0}, {2, 0}, {2, 1}, {0, 1}});
  const OrderKDiagram diagram(random_sites(10, 3, region), region, 1);
  FigureStyle style;
  style.width = 300;
  style.height = 200;
  const Image im = render_partition(diagram, style);
  EXPECT_EQ(im.width(), 300);
  EXPECT_EQ(im.height(), 200);
  EXPECT_EQ(im.at(0, 0), style.background);
  style.supersample = 0;
  EXPECT_THROW(render_partition(diagram, style), InvalidInput);
}

// The density as a viridis heat map under the cell outlines (issue 22): the peak's colour is
// the map's top, a far corner's near its bottom; the colour bar runs bottom (low) to top (high).
TEST(PartitionPictureDensity, HeatMapUnderOutlinesWithColourBar) {
  const ConvexPolygon region({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  const OrderKDiagram diagram(Points{{0.2, 0.2}, {0.8, 0.25}, {0.5, 0.8}}, region, 1);
  const GaussianMixture phi({{1.0, Vec2(0.3, 0.7), Eigen::Matrix2d::Identity() * 0.01}});
  PartitionPicture picture;
  picture.density = &phi;
  const FigureStyle style;
  const Image im = render_partition(diagram, style, picture);
  const RegionLayout L = region_layout(region, style, true);
  ASSERT_EQ(im.height(), L.height);
  const WorldFrame& f = L.frame;
  // The sample nearest the peak (256 grid cells a side) is within 1% of the maximum.
  auto distance = [](Rgb a, Rgb b) { return std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b); };
  EXPECT_LE(distance(pixel_at(im, f.to_pixel({0.3, 0.7})), colour_at(ColourMap::viridis, 1.0)), 12);
  EXPECT_EQ(pixel_at(im, f.to_pixel({0.98, 0.02})), colour_at(ColourMap::viridis, 0.0));
  // Colour bar: right of the axes' box, as tall as it.
  bool found = false;
  for (int x = static_cast<int>(L.right) + 5; x < im.width() && !found; ++x) {
    const int y_top = static_cast<int>(L.top) + 4, y_bottom = static_cast<int>(L.bottom) - 4;
    if (distance(im.at(x, y_top), colour_at(ColourMap::viridis, 1.0)) <= 12 &&
        distance(im.at(x, y_bottom), colour_at(ColourMap::viridis, 0.0)) <= 12) {
      found = true;
    }
  }
  EXPECT_TRUE(found) << "no colour bar right of the plot";
}

TEST(Trajectories, StartDotsFinalRingsAndCurves) {
  const ConvexPolygon region({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  Trajectories tr;
  for (int s = 0; s <= 100; ++s) {
    const double t = s / 100.0;
    tr.times.push_back(t);
    tr.positions.push_back({Vec2(0.2 + 0.5 * t, 0.2 + 0.1 * std::sin(3 * t)), Vec2(0.8, 0.2 + 0.6 * t)});
  }
  const FigureStyle style;
  const Image im = render_trajectories(region, tr, style);
  const WorldFrame f = world_frame(region, style);
  for (const Vec2& p : tr.positions.front()) EXPECT_EQ(pixel_at(im, f.to_pixel(p)), style.agent_colour);
  for (const Vec2& p : tr.positions.back()) {
    const Vec2 c = f.to_pixel(p);
    EXPECT_EQ(pixel_at(im, c + Vec2(style.final_radius, 0)), style.final_colour);
    EXPECT_EQ(pixel_at(im, c - Vec2(0, style.final_radius)), style.final_colour);
    EXPECT_EQ(pixel_at(im, c), style.trajectory_colour) << "the curve ends at the ring's centre";
  }
  EXPECT_EQ(pixel_at(im, f.to_pixel(tr.positions[50][1])), style.trajectory_colour);
  EXPECT_EQ(pixel_at(im, f.to_pixel({0.5, 0.9})), style.background);
  tr.positions[3].pop_back();
  EXPECT_THROW(render_trajectories(region, tr, style), InvalidInput);
  EXPECT_THROW(render_trajectories(region, Trajectories{}, style), InvalidInput);
}

// Discs and rings are true circles (painted into the canvas after OpenGL): every pixel whose centre
// is more than one pixel inside a shape's ideal boundary has the shape's colour, every pixel more
// than one pixel outside it has what is underneath (here the background).
TEST(Trajectories, DotsAndRingsAreCircles) {
  const ConvexPolygon region({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  Trajectories tr;
  tr.times = {0.0};
  tr.positions = {{Vec2(0.3, 0.3), Vec2(0.71, 0.62)}};
  FigureStyle style;
  style.trajectory_width = 0.0;  // no curve mark at the centre
  const Image im = render_trajectories(region, tr, style);
  const WorldFrame f = world_frame(region, style);
  const double dot = style.start_radius, r0 = style.final_radius - style.final_ring_width / 2,
               r1 = style.final_radius + style.final_ring_width / 2;
  int checked = 0;
  for (const Vec2& p : tr.positions.front()) {
    const Vec2 c = f.to_pixel(p);
    for (int y = static_cast<int>(c.y()) - 16; y <= static_cast<int>(c.y()) + 16; ++y) {
      for (int x = static_cast<int>(c.x()) - 16; x <= static_cast<int>(c.x()) + 16; ++x) {
        const double d = (Vec2(x + 0.5, y + 0.5) - c).norm();
        const Rgb got = im.at(x, y);
        const auto where = "pixel (" + std::to_string(x) + ", " + std::to_string(y) + ") at distance " +
                           std::to_string(d) + ": " + str(got);
        if (d <= dot - 1) {
          EXPECT_EQ(got, style.agent_colour) << where;
        } else if ((d >= dot + 1 && d <= r0 - 1) || d >= r1 + 1) {
          EXPECT_EQ(got, style.background) << where;
        } else if (d >= r0 + 1 && d <= r1 - 1) {
          EXPECT_EQ(got, style.final_colour) << where;
        } else {
          continue;
        }
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 1500);
}

CostSeries decaying_cost() {
  CostSeries c;
  for (int i = 0; i <= 500; ++i) {
    const double t = i * 0.1;
    c.t.push_back(t);
    c.H.push_back(0.05 + 0.4 * std::exp(-t / 8.0) + 0.02 * std::sin(t / 3.0));
  }
  return c;
}

class CostPlot : public ::testing::TestWithParam<bool> {};

TEST_P(CostPlot, CurvePixelsAreWhereHOfTMaps) {
  const CostSeries cost = decaying_cost();
  CostPlotOptions options;
  options.log_scale = GetParam();
  const FigureStyle style;
  const Image im = decode_png(encode_png(render_cost(cost, options, style)));
  const CostPlotLayout L = cost_plot_layout(cost, options, style);
  ASSERT_LT(L.left, L.right);
  ASSERT_LT(L.top, L.bottom);
  // Every sample's pixel is on the curve.
  Points curve;
  for (std::size_t i = 0; i < cost.t.size(); ++i) {
    const Vec2 p = L.to_pixel(cost.t[i], cost.H[i]);
    curve.push_back(p);
    ASSERT_GE(p.x(), L.left);
    ASSERT_LE(p.x(), L.right);
    ASSERT_GE(p.y(), L.top);
    ASSERT_LE(p.y(), L.bottom);
    EXPECT_EQ(pixel_at(im, p), style.curve_colour) << "sample " << i;
  }
  // And inside the box, pixels of the curve's colour are no farther from it than its width.
  int curve_pixels = 0;
  for (int y = static_cast<int>(L.top) + 20; y < static_cast<int>(L.bottom) - 20; ++y) {
    for (int x = static_cast<int>(L.left) + 20; x < static_cast<int>(L.right) - 20; ++x) {
      if (!(im.at(x, y) == style.curve_colour)) continue;
      ++curve_pixels;
      double d = 1e300;
      const Vec2 c(x + 0.5, y + 0.5);
      for (std::size_t i = 0; i + 1 < curve.size(); ++i) d = std::min(d, distance_to_segment(c, curve[i], curve[i + 1]));
      ASSERT_LT(d, style.curve_width / 2 + 1.0) << "pixel " << x << "," << y;
    }
  }
  EXPECT_GT(curve_pixels, 500);
  // The background elsewhere: well above the curve's start, inside the box.
  EXPECT_EQ(pixel_at(im, Vec2(L.right - 30, L.top + 30)), style.background);
  // The box: its left side is axis-coloured midway.
  EXPECT_EQ(im.at(static_cast<int>(L.left), static_cast<int>((L.top + L.bottom) / 2)), style.axis_colour);
  // Labels were drawn: some dark pixels under the box and left of it.
  int label_pixels = 0;
  for (int y = static_cast<int>(L.bottom) + 8; y < im.height(); ++y) {
    for (int x = 0; x < im.width(); ++x) label_pixels += im.at(x, y).r < 128;
  }
  EXPECT_GT(label_pixels, 200);
}

INSTANTIATE_TEST_SUITE_P(LinearAndLog, CostPlot, ::testing::Bool());

TEST(CostPlotInput, Rejected) {
  CostSeries c{{0, 1, 0.5}, {1, 2, 3}};
  EXPECT_THROW(render_cost(c), InvalidInput);
  c = {{0, 1}, {1}};
  EXPECT_THROW(render_cost(c), InvalidInput);
  c = {{0, 1}, {1, 0}};
  CostPlotOptions log;
  log.log_scale = true;
  EXPECT_THROW(render_cost(c, log), InvalidInput);
  EXPECT_NO_THROW(render_cost(c));
  EXPECT_THROW(render_cost(CostSeries{}), InvalidInput);
  c = {{0}, {2}};  // one sample: still a picture
  EXPECT_NO_THROW(render_cost(c));
  FigureStyle missing_font;
  missing_font.font_path = "/nonexistent/font.ttf";
  EXPECT_THROW(render_cost(decaying_cost(), {}, missing_font), std::runtime_error);
}

TEST(Determinism, SameInputSameBytesAcrossCallsAndThreads) {
  const ConvexPolygon region = hexagon();
  const OrderKDiagram diagram(random_sites(30, 9, region), region, 2);
  const std::string a = encode_png(render_partition(diagram));
  const std::string cost_a = encode_png(render_cost(decaying_cost()));
  std::string b, cost_b;
  std::thread other([&] {
    b = encode_png(render_partition(diagram));
    cost_b = encode_png(render_cost(decaying_cost()));
  });
  const std::string c = encode_png(render_partition(diagram));
  other.join();
  EXPECT_EQ(a, b);
  EXPECT_EQ(a, c);
  EXPECT_EQ(cost_a, cost_b);
}

class RunFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("hovcov_render_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(RunFiles, WritesTheFourFiguresAndFrames) {
  const ConvexPolygon region({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  const Points p0 = random_sites(8, 1, region);
  Points p1 = p0;
  for (Vec2& q : p1) q = 0.5 * q + Vec2(0.25, 0.25);
  const OrderKDiagram d0(p0, region, 2), d1(p1, region, 2);
  RunFigures run;
  run.initial = &d0;
  run.final = &d1;
  run.trajectories = {{0.0, 1.0}, {p0, p1}, {}};
  run.cost = {{0.0, 1.0}, {2.0, 1.0}};
  FigureStyle style;
  style.width = style.height = 256;
  write_run_figures(dir_.string(), run, style);
  for (const char* name : {"partition_initial.png", "trajectories.png", "partition_final.png", "cost.png"}) {
    std::ifstream in(dir_ / name, std::ios::binary);
    ASSERT_TRUE(in) << name;
    std::stringstream ss;
    ss << in.rdbuf();
    const Image im = decode_png(ss.str());
    EXPECT_EQ(im.width(), 256) << name;
    EXPECT_EQ(im.height(), 256) << name;
  }
  EXPECT_EQ(frame_file_name(7), "frame_00007.png");
  EXPECT_EQ(frame_file_name(123456), "frame_123456.png");
  write_frame(dir_.string(), 0, d0, style);
  write_frame(dir_.string(), 1, d1, style);
  EXPECT_TRUE(fs::exists(dir_ / "frames" / "frame_00000.png"));
  EXPECT_TRUE(fs::exists(dir_ / "frames" / "frame_00001.png"));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), {}), 5);
  EXPECT_THROW(write_run_figures((dir_ / "missing").string(), run, style), io::IoError);
  EXPECT_FALSE(fs::exists(dir_ / "missing"));
  RunFigures incomplete = run;
  incomplete.final = nullptr;
  EXPECT_THROW(write_run_figures(dir_.string(), incomplete, style), InvalidInput);
}

}  // namespace
}  // namespace hovcov::render
