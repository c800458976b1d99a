// SPDX-License-Identifier: GPL-3.0-or-later
// The figures as scenes: layout (axes, colour bar, title, aspect), then items in drawing order.
#include "hovcov/render/figures.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <string>
#include <system_error>

#include "hovcov/error.hpp"
#include "hovcov/io/error.hpp"
#include "hovcov/render/render_config.hpp"
#include "plot_parts.hpp"
#include "text.hpp"

namespace hovcov::render {
namespace {

using detail::Box;
using detail::ColourRange;
using detail::Sizes;
using detail::exponent_label;
using detail::log_label_width;
using detail::nice_ticks;
using detail::tick_label;
using detail::tick_step;

void check_style(const FigureStyle& style) {
  if (style.width < 1 || style.height < 0 || style.width > config::max_image_side ||
      style.height > config::max_image_side) {
    throw InvalidInput("figure size " + std::to_string(style.width) + "x" + std::to_string(style.height) +
                       " is out of range 1.." + std::to_string(config::max_image_side) + " (height 0: from the aspect)");
  }
  if (style.supersample < 1 || style.supersample > config::max_supersample) {
    throw InvalidInput("supersample = " + std::to_string(style.supersample) + " is out of range 1.." +
                       std::to_string(config::max_supersample));
  }
  if (!(style.margin >= 0.0 && style.margin < 0.5)) {
    throw InvalidInput("margin = " + std::to_string(style.margin) + " is out of range [0, 0.5)");
  }
  if (!(style.dpi > 0.0) || !std::isfinite(style.dpi)) {
    throw InvalidInput("dpi = " + std::to_string(style.dpi) + " must be > 0");
  }
}

// Lengths of the style are for a 1024-pixel picture.
double length_scale(const FigureStyle& style) {
  return (style.height > 0 ? std::max(style.width, style.height) : style.width) / config::reference_side;
}

Sizes sizes_of(const FigureStyle& style) {
  const double s = length_scale(style);
  return {std::max(6, static_cast<int>(std::lround(style.font_size * s))),
          std::max(7, static_cast<int>(std::lround(1.25 * style.font_size * s))), 12.0 * s, 12.0 * s,
          style.axis_width * s};
}

Points to_pixels(const Points& world, const WorldFrame& frame) {
  Points out;
  out.reserve(world.size());
  for (const Vec2& q : world) out.push_back(frame.to_pixel(q));
  return out;
}

void bounding_box(const Points& v, Vec2& lo, Vec2& hi) {
  lo = v[0], hi = lo;
  for (const Vec2& p : v) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
}

void check_trajectories(const Trajectories& trajectories, const char* what) {
  if (trajectories.positions.empty()) throw InvalidInput(std::string(what) + ": no steps");
  const std::size_t agents = trajectories.positions.front().size();
  for (std::size_t s = 0; s < trajectories.positions.size(); ++s) {
    if (trajectories.positions[s].size() != agents) {
      throw InvalidInput(std::string(what) + ": step " + std::to_string(s) + " has " +
                         std::to_string(trajectories.positions[s].size()) + " agents, step 0 has " +
                         std::to_string(agents));
    }
  }
}

}  // namespace

Points present_positions(const Trajectories& trajectories, std::size_t s) {
  if (s >= trajectories.positions.size()) {
    throw InvalidInput("trajectories: step " + std::to_string(s) + " of " +
                       std::to_string(trajectories.positions.size()));
  }
  const Points& all = trajectories.positions[s];
  if (trajectories.present.empty()) return all;
  if (trajectories.present.size() != trajectories.positions.size()) {
    throw InvalidInput("trajectories: " + std::to_string(trajectories.present.size()) + " present lists for " +
                       std::to_string(trajectories.positions.size()) + " steps");
  }
  Points out;
  int last = -1;
  for (int i : trajectories.present[s]) {
    if (i <= last || i >= static_cast<int>(all.size())) {
      throw InvalidInput("trajectories: step " + std::to_string(s) + ": agent " + std::to_string(i) +
                         (i <= last ? " is not after the one before" : " does not exist"));
    }
    out.push_back(all[static_cast<std::size_t>(i)]);
    last = i;
  }
  return out;
}

namespace {

void add_trails(Scene& scene, const Trajectories& trajectories, const WorldFrame& frame, double width, Rgb colour) {
  const std::size_t agents = trajectories.positions.front().size();
  for (std::size_t i = 0; i < agents; ++i) {
    Path path{{}, width, colour, false};
    path.points.reserve(trajectories.positions.size());
    for (const Points& step : trajectories.positions) path.points.push_back(frame.to_pixel(step[i]));
    scene.add(std::move(path));
  }
}

// The colour bar's place right of the axes' box, and the room its labels take.
Box colour_bar_box(const RegionLayout& L, const Sizes& z) {
  const double left = L.right + 1.2 * z.font;
  return {left, L.top, left + z.font, L.bottom};
}
int colour_bar_room(detail::Font& font, const Sizes& z) {
  return static_cast<int>(std::lround(1.2 * z.font + z.font + z.tick + z.pad / 2)) + font.width("\u22120.000", z.font);
}

// The data limits of a region picture: the bounding box, padded when there are axes.
void limits(const ConvexPolygon& region, const FigureStyle& style, Vec2& lo, Vec2& hi) {
  bounding_box(region.vertices(), lo, hi);
  if (style.layers.axes) {
    const double pad = 0.03 * (hi - lo).maxCoeff();
    lo -= Vec2(pad, pad);
    hi += Vec2(pad, pad);
  }
}

RegionLayout layout(const ConvexPolygon& region, const FigureStyle& style, bool colour_bar, bool title) {
  check_style(style);
  Vec2 lo, hi;
  limits(region, style, lo, hi);
  const Vec2 ext = hi - lo;
  const Sizes z = sizes_of(style);
  RegionLayout L;
  L.width = style.width;
  const double base = style.layers.axes ? z.pad : style.margin * (style.height > 0 ? std::min(style.width, style.height) : style.width);
  double left = base, right = base, top = base, bottom = base;
  if (style.layers.axes || colour_bar || title) {
    detail::Font& font = detail::thread_font(style.font_path);
    if (style.layers.axes) {
      L.x_ticks = nice_ticks(lo.x(), hi.x(), 6);
      L.y_ticks = nice_ticks(lo.y(), hi.y(), ext.y() < 0.3 * ext.x() ? 3 : 6);
      int widest = 0;
      for (double v : L.y_ticks) widest = std::max(widest, font.width(tick_label(v, tick_step(L.y_ticks, ext.y())), z.font));
      const int last = L.x_ticks.empty() ? 0 : font.width(tick_label(L.x_ticks.back(), tick_step(L.x_ticks, ext.x())), z.font);
      left += widest + z.tick + z.pad / 2;
      bottom += z.tick + z.pad / 2 + 1.25 * z.font;
      right += last / 2.0;
      top += 0.5 * z.font;
    }
    if (colour_bar) {
      right = std::max(right, base + colour_bar_room(font, z));
      top = std::max(top, base + 2.0 * z.font);
    }
    if (title) top += 1.5 * z.label;
  }
  const double pw = style.width - left - right;
  if (style.height > 0) {
    L.height = style.height;
  } else {
    const double h = top + bottom + (ext.x() > 0 ? pw * ext.y() / ext.x() : pw);
    L.height = static_cast<int>(std::clamp(std::round(h), 1.0, 1.0 * config::max_image_side));
  }
  const double ph = L.height - top - bottom;
  if (!(pw >= 2) || !(ph >= 2)) {
    throw InvalidInput("figure: the picture " + std::to_string(L.width) + "x" + std::to_string(L.height) +
                       " is too small for its labels");
  }
  WorldFrame& f = L.frame;
  f.scale = std::min(ext.x() > 0 ? pw / ext.x() : ph / ext.y(), ext.y() > 0 ? ph / ext.y() : pw / ext.x());
  const Vec2 mid = (lo + hi) / 2;
  f.origin = Vec2(left + pw / 2 - f.scale * mid.x(), top + ph / 2 + f.scale * mid.y());
  const Vec2 a = f.to_pixel(lo), b = f.to_pixel(hi);
  L.left = a.x(), L.bottom = a.y(), L.right = b.x(), L.top = b.y();
  return L;
}

// The scene of a region picture with its axes (added last, over everything but the text).
Scene region_scene(const RegionLayout& L, const FigureStyle& style) {
  Scene scene(L.width, L.height, style.background);
  scene.set_font_path(style.font_path);
  return scene;
}
void finish_region(Scene& scene, const RegionLayout& L, const ConvexPolygon& region, const FigureStyle& style) {
  if (!style.layers.axes) return;
  Vec2 lo, hi;
  limits(region, style, lo, hi);
  detail::add_axes(scene, {L.left, L.top, L.right, L.bottom}, lo.x(), hi.x(), lo.y(), hi.y(), L.x_ticks, L.y_ticks,
                   sizes_of(style), style.axis_colour);
}

void check_field(const ScalarField& f) {
  if (f.nx < 1 || f.ny < 1 || f.values.size() != static_cast<std::size_t>(f.nx) * static_cast<std::size_t>(f.ny) ||
      !(f.lo.x() < f.hi.x() && f.lo.y() < f.hi.y())) {
    throw InvalidInput("field: " + std::to_string(f.values.size()) + " values for a " + std::to_string(f.nx) + "x" +
                       std::to_string(f.ny) + " grid, or an empty rectangle");
  }
}

// The heat map of a field, row 0 of the image at the top (largest y).
Raster heat_map(const ScalarField& f, const ColourRange& range, ColourMap map, const WorldFrame& frame,
                const Points& clip_px) {
  Image im(f.nx, f.ny);
  for (int j = 0; j < f.ny; ++j) {
    for (int i = 0; i < f.nx; ++i) {
      im.set(i, f.ny - 1 - j, detail::range_colour(map, range, f.values[static_cast<std::size_t>(j) * f.nx + i]));
    }
  }
  const Vec2 a = frame.to_pixel(Vec2(f.lo.x(), f.hi.y())), b = frame.to_pixel(Vec2(f.hi.x(), f.lo.y()));
  return Raster{std::move(im), a.x(), a.y(), b.x(), b.y(), {clip_px}};
}

void add_agents(Scene& scene, const Points& sites, const WorldFrame& frame, const FigureStyle& style) {
  const double s = length_scale(style), r = style.agent_radius * s;
  if (style.layers.agents) {
    for (const Vec2& p : sites) scene.add(Marker{frame.to_pixel(p), r, style.agent_colour, 0.0});
  }
  if (style.layers.numbers) {
    const double size = std::max(6.0, std::round(0.6 * style.font_size * s));
    for (std::size_t i = 0; i < sites.size(); ++i) {
      const Vec2 at = frame.to_pixel(sites[i]) + Vec2(r + 1, -(r + 1));
      scene.add(Text{std::to_string(i), at, size, Align::left, style.axis_colour, {}});
    }
  }
}

// The density as a field sampled at grid cell centres over the region's bounding box.
ScalarField density_field(const Density& density, const ConvexPolygon& region) {
  return sample_field(region, config::density_samples, [&](const Vec2& q) { return density.value(q); },
                      "\u03c6");
}

// The cost plot's style with its height resolved (3/4 of the width if 0).
FigureStyle cost_style(const FigureStyle& style) {
  check_style(style);
  FigureStyle s = style;
  if (s.height == 0) s.height = std::max(1, static_cast<int>(std::lround(0.75 * s.width)));
  return s;
}

CostPlotLayout layout_with(detail::Font& font, const CostSeries& cost, const CostPlotOptions& options,
                           const FigureStyle& style) {
  if (cost.t.empty()) throw InvalidInput("cost plot: no samples");
  if (cost.t.size() != cost.H.size()) {
    throw InvalidInput("cost plot: " + std::to_string(cost.t.size()) + " times but " +
                       std::to_string(cost.H.size()) + " values");
  }
  for (std::size_t i = 0; i < cost.t.size(); ++i) {
    if (!std::isfinite(cost.t[i]) || !std::isfinite(cost.H[i])) {
      throw InvalidInput("cost plot: sample " + std::to_string(i) + " is not finite");
    }
    if (i > 0 && cost.t[i] < cost.t[i - 1]) {
      throw InvalidInput("cost plot: t decreases at sample " + std::to_string(i));
    }
    if (options.log_scale && !(cost.H[i] > 0.0)) {
      throw InvalidInput("cost plot: log scale needs H > 0, sample " + std::to_string(i) + " has H = " +
                         std::to_string(cost.H[i]));
    }
  }
  CostPlotLayout L;
  L.log_scale = options.log_scale;
  L.t_min = cost.t.front();
  L.t_max = cost.t.back();
  if (!(L.t_max > L.t_min)) L.t_max = L.t_min + 1.0;
  auto [hmin_it, hmax_it] = std::minmax_element(cost.H.begin(), cost.H.end());
  double lo = *hmin_it, hi = *hmax_it;
  if (options.log_scale) {
    lo = std::floor(std::log10(lo));
    hi = std::ceil(std::log10(hi));
    if (!(hi > lo)) {
      lo -= 1;
      hi += 1;
    }
    L.h_min = lo;
    L.h_max = hi;
    const int decades = static_cast<int>(hi - lo);
    const int every = std::max(1, (decades + 7) / 8);
    for (int e = static_cast<int>(lo); e <= static_cast<int>(hi); e += every) L.h_ticks.push_back(e);
  } else {
    if (hi > lo) {
      const double pad = 0.05 * (hi - lo);
      lo -= pad;
      hi += pad;
    } else {
      const double pad = lo != 0.0 ? 0.05 * std::abs(lo) : 1.0;
      lo -= pad;
      hi += pad;
    }
    L.h_min = lo;
    L.h_max = hi;
    L.h_ticks = nice_ticks(lo, hi, 6);
  }
  L.t_ticks = nice_ticks(L.t_min, L.t_max, 6);

  const Sizes z = sizes_of(style);
  int widest = 0;
  for (double h : L.h_ticks) {
    widest = std::max(widest, options.log_scale
                                  ? log_label_width(font, static_cast<int>(h), z.font)
                                  : font.width(tick_label(h, tick_step(L.h_ticks, hi - lo)), z.font));
  }
  const int ylabel_width = font.width(options.y_label, z.label);
  const double s = length_scale(style);
  L.left = std::round(20 * s + ylabel_width + 16 * s + widest + z.pad);
  L.right = std::round(style.width - 40 * s);
  L.top = std::round(30 * s);
  L.bottom = std::round(style.height - (z.pad + 1.3 * z.font + 12 * s + 1.3 * z.label + 10 * s));
  if (!(L.right - L.left >= 2) || !(L.bottom - L.top >= 2)) {
    throw InvalidInput("cost plot: the picture " + std::to_string(style.width) + "x" +
                       std::to_string(style.height) + " is too small for its labels");
  }
  return L;
}

}  // namespace

RegionLayout region_layout(const ConvexPolygon& region, const FigureStyle& style, bool colour_bar, bool title) {
  return layout(region, style, colour_bar, title);
}

WorldFrame world_frame(const ConvexPolygon& region, const FigureStyle& style, bool colour_bar, bool title) {
  return layout(region, style, colour_bar, title).frame;
}

ScalarField sample_field(const ConvexPolygon& region, int n, const std::function<double(const Vec2&)>& f,
                         std::string label) {
  if (n < 1) throw InvalidInput("sample_field: n = " + std::to_string(n) + " must be >= 1");
  ScalarField out;
  bounding_box(region.vertices(), out.lo, out.hi);
  const Vec2 ext = out.hi - out.lo;
  const double longer = ext.maxCoeff();
  out.nx = std::max(1, static_cast<int>(std::lround(n * ext.x() / longer)));
  out.ny = std::max(1, static_cast<int>(std::lround(n * ext.y() / longer)));
  out.label = std::move(label);
  out.values.reserve(static_cast<std::size_t>(out.nx) * static_cast<std::size_t>(out.ny));
  for (int j = 0; j < out.ny; ++j) {
    for (int i = 0; i < out.nx; ++i) {
      out.values.push_back(f(out.lo + Vec2((i + 0.5) * ext.x() / out.nx, (j + 0.5) * ext.y() / out.ny)));
    }
  }
  return out;
}

std::string title_line(double t, double H) {
  char a[64], b[64];
  const auto ra = std::to_chars(a, a + sizeof a, t, std::chars_format::general, 4);
  const auto rb = std::to_chars(b, b + sizeof b, H, std::chars_format::general, 6);
  return "t = " + std::string(a, ra.ptr) + "    H = " + std::string(b, rb.ptr);
}

Scene partition_scene(const OrderKDiagram& diagram, const FigureStyle& style, const PartitionPicture& picture) {
  if (picture.trail) check_trajectories(*picture.trail, "partition trail");
  ScalarField sampled;
  const ScalarField* field = picture.field;
  if (!field && picture.density && style.layers.heat_map) {
    sampled = density_field(*picture.density, diagram.region());
    field = &sampled;
  }
  if (field) check_field(*field);
  const bool heat = field && style.layers.heat_map;
  const bool bar = heat && style.layers.colour_bar;
  const bool title = style.layers.title && !picture.title.empty();
  const RegionLayout L = layout(diagram.region(), style, bar, title);
  const WorldFrame& frame = L.frame;
  const double s = length_scale(style);
  const Sizes z = sizes_of(style);
  Scene scene = region_scene(L, style);
  // Q's outer ring (the diagram is built in its hull when Q is not convex).
  const Points outline = to_pixels(diagram.domain().outer(), frame);
  ColourRange range;
  if (heat) {
    range = field->range ? detail::colour_range({(*field->range)[0], (*field->range)[1]}, field->log_scale)
                         : detail::colour_range(field->values, field->log_scale);
    scene.add(heat_map(*field, range, style.colour_map, frame, outline));
  }
  if (style.layers.cells) {
    const std::vector<int> colour = cell_colouring(diagram);
    for (std::size_t c = 0; c < diagram.cells().size(); ++c) {
      const OrderKCell& oc = diagram.cells()[c];
      // A cell cut by a non-convex Q's boundary has no polygon: one shape per piece, its holes
      // as further rings (even-odd).
      std::vector<std::vector<Points>> shapes;
      if (!oc.polygon.empty() || oc.pieces.empty()) {
        shapes.push_back({to_pixels(oc.polygon, frame)});
      } else {
        for (const CellPiece& piece : oc.pieces) {
          std::vector<Points> rings{to_pixels(piece.outer, frame)};
          for (const Points& h : piece.holes) rings.push_back(to_pixels(h, frame));
          shapes.push_back(std::move(rings));
        }
      }
      for (auto& rings : shapes) {
        Shape cell{std::move(rings), {0, 0, 0, 0}, style.edge_colour, style.edge_width * s, !heat};
        if (!heat) cell.fill = with_alpha(pastel_colour(colour[c]));
        scene.add(std::move(cell));
      }
    }
  }
  if (style.layers.obstacles) {
    // The given obstacles and Q's own holes.
    std::vector<Points> obstacles = picture.obstacles;
    obstacles.insert(obstacles.end(), diagram.domain().holes().begin(), diagram.domain().holes().end());
    for (const Points& o : obstacles) {
      if (o.size() >= 3) {
        scene.add(Shape{{to_pixels(o, frame)}, with_alpha(style.obstacle_colour), style.outline_colour,
                        style.edge_width * s, false});
      }
    }
  }
  if (picture.trail) add_trails(scene, *picture.trail, frame, style.trajectory_width * s, style.trajectory_colour);
  scene.add(Path{outline, style.outline_width * s, style.outline_colour, true});
  add_agents(scene, diagram.sites(), frame, style);
  finish_region(scene, L, diagram.region(), style);
  if (bar) {
    detail::Font& font = detail::thread_font(style.font_path);
    detail::add_colour_bar(scene, font, colour_bar_box(L, z), style.colour_map, range, field->label, z,
                           style.axis_colour);
  }
  if (title) {
    scene.add(Text{picture.title, {(L.left + L.right) / 2, L.top - (bar ? 2.0 * z.font : 0.5 * z.font) - z.pad},
                   double(z.label), Align::centre, style.axis_colour, {}});
  }
  return scene;
}

Image render_partition(const OrderKDiagram& diagram, const FigureStyle& style, const PartitionPicture& picture) {
  return draw_png(partition_scene(diagram, style, picture), style.supersample);
}

Scene trajectories_scene(const ConvexPolygon& region, const Trajectories& trajectories, const FigureStyle& style,
                         const Region* domain) {
  check_trajectories(trajectories, "trajectories");
  const RegionLayout L = layout(region, style, false, false);
  const double s = length_scale(style);
  Scene scene = region_scene(L, style);
  if (domain != nullptr && style.layers.obstacles) {
    for (const Points& o : domain->holes()) {
      scene.add(Shape{{to_pixels(o, L.frame)}, with_alpha(style.obstacle_colour), style.outline_colour,
                      style.edge_width * s, false});
    }
  }
  const Points& outline = domain != nullptr ? domain->outer() : region.vertices();
  scene.add(Path{to_pixels(outline, L.frame), style.outline_width * s, style.outline_colour, true});
  add_trails(scene, trajectories, L.frame, style.trajectory_width * s, style.trajectory_colour);
  for (const Vec2& p : trajectories.positions.front()) {
    scene.add(Marker{L.frame.to_pixel(p), style.start_radius * s, style.agent_colour, 0.0});
  }
  for (const Vec2& p : trajectories.positions.back()) {
    scene.add(Marker{L.frame.to_pixel(p), style.final_radius * s, style.final_colour, style.final_ring_width * s});
  }
  finish_region(scene, L, region, style);
  return scene;
}

Image render_trajectories(const ConvexPolygon& region, const Trajectories& trajectories, const FigureStyle& style) {
  return draw_png(trajectories_scene(region, trajectories, style), style.supersample);
}

Rgb pastel_colour(int index) {
  // ColorBrewer Pastel1/Set3/Paired light tones, ordered so that the first few differ most.
  static constexpr Rgb base[] = {{166, 206, 227}, {251, 180, 174}, {204, 235, 197}, {254, 217, 166},
                                 {222, 203, 228}, {255, 255, 179}, {179, 226, 205}, {253, 205, 172},
                                 {203, 213, 232}, {244, 202, 228}, {230, 245, 201}, {229, 216, 189}};
  constexpr int n = static_cast<int>(std::size(base));
  if (index >= 0 && index < n) return base[index];
  // Further colours: golden-angle hues at pastel saturation.
  const double hue = std::fmod(0.1 + 0.61803398874989485 * index, 1.0) * 6.0;
  const double s = 0.28, v = 0.96;
  const int sector = static_cast<int>(hue) % 6;
  const double f = hue - std::floor(hue);
  const double p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  double r = v, g = t, b = p;
  switch (sector) {
    case 0: r = v, g = t, b = p; break;
    case 1: r = q, g = v, b = p; break;
    case 2: r = p, g = v, b = t; break;
    case 3: r = p, g = q, b = v; break;
    case 4: r = t, g = p, b = v; break;
    default: r = v, g = p, b = q; break;
  }
  auto byte = [](double x) { return static_cast<std::uint8_t>(std::lround(255 * x)); };
  return {byte(r), byte(g), byte(b)};
}

std::vector<int> cell_colouring(const OrderKDiagram& diagram) {
  const auto& adjacency = diagram.adjacency();
  std::vector<int> colour(diagram.cells().size(), -1);
  std::vector<char> taken;
  for (std::size_t c = 0; c < colour.size(); ++c) {
    taken.assign(adjacency[c].size() + 1, 0);
    for (int d : adjacency[c]) {
      const int k = colour[static_cast<std::size_t>(d)];
      if (k >= 0 && k < static_cast<int>(taken.size())) taken[static_cast<std::size_t>(k)] = 1;
    }
    colour[c] = static_cast<int>(std::find(taken.begin(), taken.end(), 0) - taken.begin());
  }
  return colour;
}

Vec2 CostPlotLayout::to_pixel(double t, double H) const {
  const double v = log_scale ? std::log10(H) : H;
  return {left + (t - t_min) / (t_max - t_min) * (right - left),
          bottom - (v - h_min) / (h_max - h_min) * (bottom - top)};
}


CostPlotLayout cost_plot_layout(const CostSeries& cost, const CostPlotOptions& options, const FigureStyle& style) {
  const FigureStyle st = cost_style(style);
  detail::Font& font = detail::thread_font(st.font_path);
  return layout_with(font, cost, options, st);
}

Scene cost_scene(const CostSeries& cost, const CostPlotOptions& options, const FigureStyle& style_in) {
  const FigureStyle style = cost_style(style_in);
  detail::Font& font = detail::thread_font(style.font_path);
  const CostPlotLayout L = layout_with(font, cost, options, style);
  const Sizes z = sizes_of(style);
  const double s = length_scale(style);
  const Rgb axis = style.axis_colour;
  const double aw = style.axis_width * s;
  Scene scene(style.width, style.height, style.background);
  scene.set_font_path(style.font_path);
  // Ticks inward on all four sides (as the paper's plot), the box, then the curve on top.
  for (double t : L.t_ticks) {
    const double x = L.left + (t - L.t_min) / (L.t_max - L.t_min) * (L.right - L.left);
    scene.add(Path{{{x, L.bottom}, {x, L.bottom - z.tick}}, aw, axis, false});
    scene.add(Path{{{x, L.top}, {x, L.top + z.tick}}, aw, axis, false});
  }
  for (double h : L.h_ticks) {
    const double y = L.bottom - (h - L.h_min) / (L.h_max - L.h_min) * (L.bottom - L.top);
    scene.add(Path{{{L.left, y}, {L.left + z.tick, y}}, aw, axis, false});
    scene.add(Path{{{L.right, y}, {L.right - z.tick, y}}, aw, axis, false});
  }
  scene.add(Path{{{L.left, L.top}, {L.right, L.top}, {L.right, L.bottom}, {L.left, L.bottom}}, aw, axis, true});
  Path curve{{}, style.curve_width * s, style.curve_colour, false};
  for (std::size_t i = 0; i < cost.t.size(); ++i) curve.points.push_back(L.to_pixel(cost.t[i], cost.H[i]));
  scene.add(std::move(curve));

  const double tick_baseline = std::round(L.bottom + z.pad + z.font);
  const double t_step = tick_step(L.t_ticks, L.t_max - L.t_min);
  for (double t : L.t_ticks) {
    const double x = L.left + (t - L.t_min) / (L.t_max - L.t_min) * (L.right - L.left);
    scene.add(Text{tick_label(t, t_step), {x, tick_baseline}, double(z.font), Align::centre, axis, {}});
  }
  const double h_step = tick_step(L.h_ticks, L.h_max - L.h_min);
  for (double h : L.h_ticks) {
    const double y = std::round(L.bottom - (h - L.h_min) / (L.h_max - L.h_min) * (L.bottom - L.top) + 0.36 * z.font);
    const Vec2 at(std::round(L.left - z.pad), y);
    if (options.log_scale) {
      scene.add(Text{"10", at, double(z.font), Align::right, axis, exponent_label(static_cast<int>(h))});
    } else {
      scene.add(Text{tick_label(h, h_step), at, double(z.font), Align::right, axis, {}});
    }
  }
  scene.add(Text{options.x_label, {(L.left + L.right) / 2, std::round(tick_baseline + 12 * s + 1.2 * z.label)},
                 double(z.label), Align::centre, axis, {}});
  scene.add(Text{options.y_label, {std::round(20 * s), std::round((L.top + L.bottom) / 2 + 0.36 * z.label)},
                 double(z.label), Align::left, axis, {}});
  return scene;
}

Image render_cost(const CostSeries& cost, const CostPlotOptions& options, const FigureStyle& style) {
  return draw_png(cost_scene(cost, options, style), style.supersample);
}

void write_run_figures(const std::string& dir, const RunFigures& figures, const FigureStyle& style,
                       const CostPlotOptions& cost_options) {
  if (!figures.initial || !figures.final) throw InvalidInput("write_run_figures: a partition is missing");
  const std::filesystem::path d(dir);
  PartitionPicture first, last;
  first.density = figures.density;
  last.density = figures.density_final != nullptr ? figures.density_final : figures.density;
  first.field = figures.field_initial;
  last.field = figures.field_final;
  first.obstacles = last.obstacles = figures.obstacles;
  if (!figures.cost.t.empty()) {
    first.title = title_line(figures.cost.t.front(), figures.cost.H.front());
    last.title = title_line(figures.cost.t.back(), figures.cost.H.back());
  }
  const Scene scenes[] = {partition_scene(*figures.initial, style, first),
                          trajectories_scene(figures.initial->region(), figures.trajectories, style,
                                             &figures.initial->domain()),
                          partition_scene(*figures.final, style, last), cost_scene(figures.cost, cost_options, style)};
  const char* names[] = {"partition_initial", "trajectories", "partition_final", "cost"};
  for (FigureFormat format : figures.formats) {
    for (int i = 0; i < 4; ++i) {
      write_scene((d / (std::string(names[i]) + "." + extension_of(format))).string(), scenes[i], style.supersample,
                  style.dpi);
    }
  }
}

std::string frame_file_name(int index) {
  if (index < 0) throw InvalidInput("frame index " + std::to_string(index) + " is negative");
  std::string digits = std::to_string(index);
  if (digits.size() < 5) digits.insert(0, 5 - digits.size(), '0');
  return "frame_" + digits + ".png";
}

void write_frame(const std::string& dir, int index, const OrderKDiagram& diagram, const FigureStyle& style,
                 const PartitionPicture& picture) {
  const std::filesystem::path frames = std::filesystem::path(dir) / "frames";
  std::error_code ec;
  std::filesystem::create_directories(frames, ec);
  if (ec) throw io::IoError(frames.string(), "cannot create the directory: " + ec.message());
  write_png((frames / frame_file_name(index)).string(), render_partition(diagram, style, picture));
}

}  // namespace hovcov::render
