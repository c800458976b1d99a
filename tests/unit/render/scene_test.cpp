// SPDX-License-Identifier: GPL-3.0-or-later
// Tests of hovcov/render/scene.hpp and backends.hpp, and of the figures' layout (issue 22):
// rings with holes and obstacles filled, the aspect ratio of a corridor, axes where they belong;
// the SVG parses as XML with one path per cell; SVG and PDF rendered back to pixels by
// rsvg-convert and pdftoppm (librsvg2-bin, poppler-utils) match the PNG back end's picture;
// every format gives the same bytes for the same scene.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include <unistd.h>

#include "hovcov/density/gaussian_mixture.hpp"
#include "hovcov/error.hpp"
#include "hovcov/cost/sum_sq.hpp"
#include "hovcov/render/backends.hpp"
#include "hovcov/render/figures.hpp"
#include "hovcov/render/run_animation.hpp"
#include "hovcov/render/scene.hpp"

namespace hovcov::render {
namespace {

namespace fs = std::filesystem;

Points random_sites(int n, unsigned seed, const ConvexPolygon& region) {
  std::mt19937 rng(seed);
  Vec2 lo = region.vertices()[0], hi = lo;
  for (const Vec2& v : region.vertices()) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
  std::uniform_real_distribution<double> ux(lo.x(), hi.x()), uy(lo.y(), hi.y());
  Points p;
  while (static_cast<int>(p.size()) < n) {
    const Vec2 q(ux(rng), uy(rng));
    if (region.contains(q)) p.push_back(q);
  }
  return p;
}

Rgb pixel_at(const Image& im, const Vec2& px) {
  return im.at(static_cast<int>(std::floor(px.x())), static_cast<int>(std::floor(px.y())));
}

// A directory of its own per test, removed at the end.
struct TempDir {
  fs::path path;
  TempDir() {
    path = fs::temp_directory_path() / ("hovcov_scene_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
};

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs a shell command; its standard output.
std::string run(const std::string& command) {
  std::string out;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return out;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, pipe)) > 0;) out.append(buf, n);
  EXPECT_EQ(::pclose(pipe), 0) << command;
  return out;
}

TEST(SceneFill, RingsWithHolesAreFilledByTheEvenOddRule) {
  Scene scene(200, 100);
  // An L-shaped (non-convex) outer ring with a square hole, and a second disjoint ring.
  const Points outer{{10, 10}, {120, 10}, {120, 40}, {60, 40}, {60, 90}, {10, 90}};
  const Points hole{{20, 20}, {40, 20}, {40, 40}, {20, 40}};
  const Points other{{150, 20}, {190, 20}, {190, 80}, {150, 80}};
  const Rgb fill{200, 30, 40};
  scene.add(Shape{{outer, hole, other}, with_alpha(fill), {0, 0, 0}, 0.0, false});
  const Image im = draw_png(scene);
  EXPECT_EQ(im.at(30, 30), scene.background()) << "the hole";
  EXPECT_EQ(im.at(15, 15), fill);
  EXPECT_EQ(im.at(100, 25), fill);
  EXPECT_EQ(im.at(100, 60), scene.background()) << "the notch of the L";
  EXPECT_EQ(im.at(30, 80), fill);
  EXPECT_EQ(im.at(170, 50), fill);
  // Every pixel: inside by even-odd (pixel centres, away from the edges) has the fill.
  auto inside = [](const Points& ring, const Vec2& p) {
    bool in = false;
    for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
      if ((ring[i].y() > p.y()) != (ring[j].y() > p.y()) &&
          p.x() < ring[j].x() + (p.y() - ring[j].y()) * (ring[i].x() - ring[j].x()) / (ring[i].y() - ring[j].y())) {
        in = !in;
      }
    }
    return in;
  };
  for (int y = 0; y < im.height(); ++y) {
    for (int x = 0; x < im.width(); ++x) {
      const Vec2 c(x + 0.5, y + 0.5);
      bool near_edge = false;
      for (const Points* r : {&outer, &hole, &other}) {
        for (std::size_t i = 0; i < r->size(); ++i) {
          const Vec2 a = (*r)[i], b = (*r)[(i + 1) % r->size()];
          const Vec2 d = b - a;
          const double t = std::clamp((c - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
          near_edge = near_edge || (c - (a + t * d)).norm() < 1.0;
        }
      }
      if (near_edge) continue;
      const bool in = (inside(outer, c) != inside(hole, c)) != inside(other, c);
      ASSERT_EQ(im.at(x, y), in ? fill : scene.background()) << x << "," << y;
    }
  }
}

TEST(PartitionFigure, ObstaclesAreFilled) {
  const ConvexPolygon region({{0, 0}, {4, 0}, {4, 3}, {0, 3}});
  const OrderKDiagram diagram(random_sites(12, 3, region), region, 1);
  PartitionPicture picture;
  picture.obstacles = {{{0.5, 0.5}, {1.5, 0.5}, {1.5, 1.5}, {0.5, 1.5}},
                       {{2.5, 1.0}, {3.5, 1.0}, {3.5, 2.5}, {3.0, 2.5}, {3.0, 1.5}, {2.5, 1.5}}};  // an L
  FigureStyle style;
  style.layers.agents = false;
  const Image im = render_partition(diagram, style, picture);
  const WorldFrame f = world_frame(region, style);
  for (const Vec2& q : {Vec2(1.0, 1.0), Vec2(0.7, 1.3), Vec2(2.75, 1.25), Vec2(3.25, 2.25)}) {
    EXPECT_EQ(pixel_at(im, f.to_pixel(q)), style.obstacle_colour) << q.transpose();
  }
  EXPECT_NE(pixel_at(im, f.to_pixel({2.75, 2.25})), style.obstacle_colour) << "the notch of the L";
}

TEST(PartitionFigure, ACorridorKeepsItsAspectRatio) {
  const ConvexPolygon corridor({{0, 0}, {10, 0}, {10, 0.5}, {0, 0.5}});
  const OrderKDiagram diagram(random_sites(20, 4, corridor), corridor, 2);
  const FigureStyle style;
  const Image im = render_partition(diagram, style);
  const RegionLayout L = region_layout(corridor, style);
  EXPECT_EQ(im.width(), 1024);
  EXPECT_EQ(im.height(), L.height);
  EXPECT_LT(im.height(), 250) << "a 10 x 0.5 corridor is not drawn on a square canvas";
  // The axes' box is the padded bounding box (3% of 10 on each side) at one scale.
  const double box_w = L.right - L.left, box_h = L.bottom - L.top;
  EXPECT_NEAR(box_w / box_h, 10.6 / 1.1, 0.05);
  EXPECT_GT(box_w, 0.8 * im.width());
  // The cells fill the corridor: the centre of each cell has a pastel colour, not the background.
  const std::vector<int> colour = cell_colouring(diagram);
  int seen = 0;
  for (std::size_t c = 0; c < diagram.cells().size(); ++c) {
    const Rgb got = pixel_at(im, L.frame.to_pixel(diagram.cells()[c].centroid));
    seen += got == pastel_colour(colour[c]);
  }
  EXPECT_GE(seen, static_cast<int>(diagram.cells().size()) / 2);
}

// Axes: the box's lines and ticks in the axis colour at the tick values, tick labels (dark
// pixels) left of and under the box, and nothing right of it without a colour bar; none of it
// with the axes layer off.
TEST(PartitionFigure, AxesWithTicksInTheRegionsUnits) {
  const ConvexPolygon region({{-2, 1}, {3, 1}, {3, 5}, {-2, 5}});
  const OrderKDiagram diagram(random_sites(8, 5, region), region, 1);
  FigureStyle style;
  const Image im = render_partition(diagram, style);
  const RegionLayout L = region_layout(region, style);
  ASSERT_FALSE(L.x_ticks.empty());
  EXPECT_EQ(L.x_ticks.front(), -2.0);
  EXPECT_EQ(L.x_ticks.back(), 3.0);
  for (double v : L.x_ticks) {  // a tick below the box at x = v
    const Vec2 p = L.frame.to_pixel({v, 1.0});
    EXPECT_EQ(im.at(static_cast<int>(std::floor(p.x())), static_cast<int>(L.bottom) + 6), style.axis_colour) << v;
  }
  auto dark_in = [&](int x0, int x1, int y0, int y1) {
    int n = 0;
    for (int y = std::max(0, y0); y < std::min(im.height(), y1); ++y) {
      for (int x = std::max(0, x0); x < std::min(im.width(), x1); ++x) n += im.at(x, y).r < 100;
    }
    return n;
  };
  EXPECT_GT(dark_in(0, static_cast<int>(L.left) - 14, 0, im.height()), 200) << "y tick labels";
  EXPECT_GT(dark_in(0, im.width(), static_cast<int>(L.bottom) + 14, im.height()), 200) << "x tick labels";
  EXPECT_EQ(dark_in(static_cast<int>(L.right) + 4, im.width(), static_cast<int>(L.top) + 30, static_cast<int>(L.bottom) - 30), 0);
  style.layers.axes = false;
  const Image bare = render_partition(diagram, style);
  const RegionLayout B = region_layout(region, style);
  EXPECT_TRUE(B.x_ticks.empty());
  int dark = 0;
  for (int y = 0; y < bare.height(); ++y) {
    for (int x = 0; x < 30; ++x) dark += bare.at(x, y).r < 100;
  }
  EXPECT_EQ(dark, 0) << "no labels without axes";
}

TEST(FigureFormat, FollowsTheFileName) {
  EXPECT_EQ(figure_format("a/b.png"), FigureFormat::png);
  EXPECT_EQ(figure_format("b.SVG"), FigureFormat::svg);
  EXPECT_EQ(figure_format("x.y/b.pdf"), FigureFormat::pdf);
  EXPECT_THROW(figure_format("b.jpg"), InvalidInput);
  EXPECT_THROW(figure_format("x.png/b"), InvalidInput);
  EXPECT_THROW(parse_figure_format("eps"), InvalidInput);
  EXPECT_THROW(draw_svg(Scene(10, 10), 0.0), InvalidInput);
  EXPECT_THROW(Scene(0, 10), InvalidInput);
}

// The picture compared across back ends: a partition with a density heat map, a colour bar, axes,
// title and agent numbers, at 100 dpi.
struct VectorCase {
  ConvexPolygon region{Points{{0, 0}, {2, 0}, {2, 1}, {0, 1}}};
  OrderKDiagram diagram{random_sites(15, 8, region), region, 2};
  GaussianMixture phi{{{1.0, Vec2(0.6, 0.4), Eigen::Matrix2d::Identity() * 0.05}}};
  FigureStyle style;
  Scene scene{1, 1};
  VectorCase() {
    style.width = 640;
    style.layers.numbers = true;
    PartitionPicture picture;
    picture.density = &phi;
    picture.title = title_line(1.5, 0.0123);
    scene = partition_scene(diagram, style, picture);
  }
};

TEST(VectorBackEnds, SvgParsesWithOnePathPerCellAndTextAsText) {
  VectorCase c;
  c.style.layers.heat_map = false;  // cells filled: Shapes are the cells only
  const Scene scene = partition_scene(c.diagram, c.style);
  TempDir dir;
  const fs::path svg = dir.path / "p.svg";
  write_scene(svg.string(), scene);
  const std::string count = run("python3 -c \"import sys, xml.etree.ElementTree as E; r = E.parse(sys.argv[1]).getroot(); "
                                "ns = '{http://www.w3.org/2000/svg}'; "
                                "print(sum(1 for p in r.iter(ns + 'path') if p.get('fill-rule') == 'evenodd'), "
                                "len(list(r.iter(ns + 'text'))))\" " + svg.string());
  std::istringstream in(count);
  std::size_t cells = 0, texts = 0;
  in >> cells >> texts;
  EXPECT_EQ(cells, c.diagram.cells().size());
  const RegionLayout L = region_layout(c.region, c.style);
  EXPECT_EQ(texts, L.x_ticks.size() + L.y_ticks.size() + c.diagram.sites().size()) << "tick labels and numbers as <text>";
  EXPECT_EQ(draw_svg(scene), read_file(svg)) << "the same bytes";
}

// Mean absolute difference per channel, and the fraction of pixels whose largest channel
// difference exceeds 64 (edges and glyphs are antialiased differently by each renderer).
void compare(const Image& a, const Image& b, double& mean, double& far) {
  ASSERT_EQ(a.width(), b.width());
  ASSERT_EQ(a.height(), b.height());
  double sum = 0;
  std::size_t n_far = 0;
  for (int y = 0; y < a.height(); ++y) {
    for (int x = 0; x < a.width(); ++x) {
      const Rgb p = a.at(x, y), q = b.at(x, y);
      const int d = std::max({std::abs(p.r - q.r), std::abs(p.g - q.g), std::abs(p.b - q.b)});
      sum += std::abs(p.r - q.r) + std::abs(p.g - q.g) + std::abs(p.b - q.b);
      n_far += d > 64;
    }
  }
  const double pixels = 1.0 * a.width() * a.height();
  mean = sum / (3 * pixels);
  far = n_far / pixels;
}

// Tolerance: mean difference under 4.5 levels of 255 and under 3% of the pixels far apart (measured:
// 2.3 and 0.8% for rsvg-convert, 3.4 and 2.1% for pdftoppm; the differences are the glyphs, which
// FreeType hints for the PNG, and the antialiasing of the thin lines, which the PNG back end
// takes from 2x2 supersampling and the others from exact coverage).
TEST(VectorBackEnds, SvgAndPdfRenderedBackMatchThePng) {
  VectorCase c;
  const Image png = draw_png(c.scene);
  Scene without(c.scene.width(), c.scene.height());
  for (const Item& item : c.scene.items()) {
    if (!std::holds_alternative<Raster>(item)) without.add(item);
  }
  const Image no_heat = draw_png(without);
  TempDir dir;
  const fs::path svg = dir.path / "p.svg", pdf = dir.path / "p.pdf";
  write_scene(svg.string(), c.scene);
  write_scene(pdf.string(), c.scene);
  const std::string w = std::to_string(c.scene.width()), h = std::to_string(c.scene.height());
  run("rsvg-convert -w " + w + " -h " + h + " -b white -o " + (dir.path / "svg.png").string() + " " + svg.string());
  run("pdftoppm -r 100 -png -singlefile " + pdf.string() + " " + (dir.path / "pdf").string());
  for (const char* name : {"svg.png", "pdf.png"}) {
    const Image back = decode_png(read_file(dir.path / name));
    double mean = 0, far = 0;
    compare(png, back, mean, far);
    EXPECT_LT(mean, 4.5) << name;
    EXPECT_LT(far, 0.03) << name;
    // The control: the picture without its heat map is far outside the tolerance.
    compare(no_heat, back, mean, far);
    EXPECT_GT(mean, 15.0) << name;
  }
  // Text is text in the PDF: the title and a tick label come back out.
  const std::string text = run("pdftotext " + pdf.string() + " -");
  EXPECT_NE(text.find("H = 0.0123"), std::string::npos) << text;
  EXPECT_NE(text.find("1.5"), std::string::npos) << text;
  EXPECT_EQ(draw_pdf(c.scene), read_file(pdf)) << "the same bytes";
}

}  // namespace
}  // namespace hovcov::render

namespace hovcov::render {
namespace {

// The field view: at every grid cell centre, f of the k nearest agents equals the least f over
// all k-subsets (Lemma 1, for a cost non-decreasing in every distance), computed here by brute
// force; `negate` flips the sign; the heat map's colour at the largest sample is the map's top.
TEST(FieldView, CostFieldIsTheLeastCostOverAllKSubsets) {
  const ConvexPolygon region({{0, 0}, {3, 0}, {3, 2}, {0, 2}});
  const Points sites = random_sites(7, 21, region);
  const SumSqCost cost;
  const ScalarField f = sample_cost_field(region, sites, 2, cost, 24, false, "f");
  ASSERT_EQ(f.nx, 24);
  ASSERT_EQ(f.ny, 16);
  for (int j = 0; j < f.ny; ++j) {
    for (int i = 0; i < f.nx; ++i) {
      const Vec2 q = f.lo + Vec2((i + 0.5) * 3.0 / f.nx, (j + 0.5) * 2.0 / f.ny);
      double least = 1e300;
      for (std::size_t a = 0; a < sites.size(); ++a) {
        for (std::size_t b = a + 1; b < sites.size(); ++b) {
          least = std::min(least, 0.5 * ((sites[a] - q).squaredNorm() + (sites[b] - q).squaredNorm()));
        }
      }
      EXPECT_NEAR(f.values[static_cast<std::size_t>(j) * f.nx + i], least, 1e-12 * (1 + least)) << i << "," << j;
    }
  }
  const ScalarField g = sample_cost_field(region, sites, 2, cost, 24, true, "-f");
  EXPECT_EQ(g.values[5], -f.values[5]);
  EXPECT_THROW(sample_cost_field(region, sites, 8, cost, 24, false, ""), InvalidInput);

  PartitionPicture picture;
  picture.field = &g;
  FigureStyle style;
  style.layers.cells = style.layers.agents = false;
  const Image im = render_partition(OrderKDiagram(sites, region, 2), style, picture);
  const RegionLayout L = region_layout(region, style, true);
  const auto top = std::max_element(g.values.begin(), g.values.end()) - g.values.begin();
  const int i = static_cast<int>(top) % g.nx, j = static_cast<int>(top) / g.nx;
  const Vec2 q = g.lo + Vec2((i + 0.5) * 3.0 / g.nx, (j + 0.5) * 2.0 / g.ny);
  EXPECT_EQ(pixel_at(im, L.frame.to_pixel(q)), colour_at(ColourMap::viridis, 1.0));
  ScalarField bad = g;
  bad.values.pop_back();
  picture.field = &bad;
  EXPECT_THROW(render_partition(OrderKDiagram(sites, region, 2), style, picture), InvalidInput);
}

}  // namespace
}  // namespace hovcov::render
