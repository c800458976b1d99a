// SPDX-License-Identifier: GPL-3.0-or-later
// The figures: scenes built from the plain data, rasterised by gl_canvas, labelled by text.
#include "hovcov/render/figures.hpp"

#include "hovcov/geometry/clip_convex.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <string>
#include <system_error>

#include <tbb/parallel_for.h>

#include "gl_canvas.hpp"
#include "hovcov/error.hpp"
#include "hovcov/io/error.hpp"
#include "hovcov/render/render_config.hpp"
#include "text.hpp"

namespace hovcov::render {
namespace {

using detail::opaque;
using detail::Rgba8;
using detail::Scene;

void check_style(const FigureStyle& style) {
  if (style.width < 1 || style.height < 1 || style.width > config::max_image_side ||
      style.height > config::max_image_side) {
    throw InvalidInput("figure size " + std::to_string(style.width) + "x" +
                       std::to_string(style.height) + " is out of range 1.." +
                       std::to_string(config::max_image_side));
  }
  if (style.supersample < 1 || style.supersample > config::max_supersample) {
    throw InvalidInput("supersample = " + std::to_string(style.supersample) + " is out of range 1.." +
                       std::to_string(config::max_supersample));
  }
  if (!(style.margin >= 0.0 && style.margin < 0.5)) {
    throw InvalidInput("margin = " + std::to_string(style.margin) + " is out of range [0, 0.5)");
  }
}

// Lengths of the style are for a 1024-pixel picture.
double length_scale(const FigureStyle& style) {
  return std::min(style.width, style.height) / config::reference_side;
}

int effective_supersample(const FigureStyle& style) {
  const int side = std::max(style.width, style.height);
  return std::max(1, std::min(style.supersample, config::max_image_side / side));
}

Image rasterize(const Scene& scene, const FigureStyle& style) {
  return detail::rasterize(scene, style.width, style.height, effective_supersample(style),
                           style.background);
}
Image rasterize(const Scene& scene, const FigureStyle& style, Rgb clear) {
  return detail::rasterize(scene, style.width, style.height, effective_supersample(style), clear);
}

Points to_pixels(const Points& world, const WorldFrame& frame) {
  Points out;
  out.reserve(world.size());
  for (const Vec2& q : world) out.push_back(frame.to_pixel(q));
  return out;
}

// `out` becomes `poly` clipped to the convex ccw `region`; `scratch` is working space.
void clip_to(const Points& poly, const Points& region, Points& out, Points& scratch) {
  out = poly;
  for (std::size_t e = 0; e < region.size() && !out.empty(); ++e) {
    const Vec2& a = region[e];
    const Vec2 d = region[(e + 1) % region.size()] - a;
    clip_convex(out, [&](const Vec2& p) { return d.x() * (p.y() - a.y()) - d.y() * (p.x() - a.x()); },
                    scratch);
    out.swap(scratch);
  }
}

// `out` becomes the convex ccw `poly` shrunk by distance d: clipped by each edge's line moved
// inwards by d. `scratch` is working space.
void inset(const Points& poly, double d, Points& out, Points& scratch) {
  out = poly;
  const std::size_t m = poly.size();
  for (std::size_t e = 0; e < m && out.size() >= 3; ++e) {
    const Vec2 a = poly[e], dir = poly[(e + 1) % m] - a;
    const double len = dir.norm();
    if (!(len > 0.0)) continue;
    const Vec2 n(-dir.y() / len, dir.x() / len);  // inward for ccw
    clip_convex(out, [&](const Vec2& p) { return n.dot(p - a) - d; }, scratch);
    out.swap(scratch);
  }
}

// The canvas outside the convex ccw `region` in `colour`: for each edge, the part of the canvas
// (one pixel larger all round) beyond the edge's line. A point outside a convex polygon is
// beyond one of its edge lines, so the pieces (which overlap at the corners) leave no gap.
void outside_region(Scene& scene, const ConvexPolygon& region, const WorldFrame& frame,
                    const FigureStyle& style, Rgba8 colour, bool painted) {
  const Points canvas{{-1.0, -1.0}, {style.width + 1.0, -1.0},
                      {style.width + 1.0, style.height + 1.0}, {-1.0, style.height + 1.0}};
  const Points r = to_pixels(region.vertices(), frame);  // clockwise: pixel y points down
  Points piece;
  for (std::size_t e = 0; e < r.size(); ++e) {
    const Vec2& a = r[e];
    const Vec2 d = r[(e + 1) % r.size()] - a;
    // > 0 beyond the edge: the world's ccw order is clockwise in y-down pixel coordinates.
    clip_convex(canvas, [&](const Vec2& p) { return d.x() * (p.y() - a.y()) - d.y() * (p.x() - a.x()); },
                    piece);
    if (piece.size() < 3) continue;
    if (painted) {
      scene.paint_convex(piece, colour);
    } else {
      scene.convex_fill(piece, colour);
    }
  }
}

// phi under the region, darker where larger: Gouraud-shaded grid clipped to the region.
void shade_density(Scene& scene, const Density& density, const ConvexPolygon& region,
                   const WorldFrame& frame, Rgb background) {
  Vec2 lo = region.vertices()[0], hi = lo;
  for (const Vec2& v : region.vertices()) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const int n = config::density_samples;
  const Vec2 step = (hi - lo) / n;
  double phi_max = 0.0;
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) {
      phi_max = std::max(phi_max, density.value(lo + Vec2(i * step.x(), j * step.y())));
    }
  }
  if (!(phi_max > 0.0) || !std::isfinite(phi_max)) return;
  const Rgb dark{70, 75, 95};
  auto colour = [&](const Vec2& q) {
    const double v = std::clamp(density.value(q) / phi_max, 0.0, 1.0) * 0.8;
    auto mix = [v](std::uint8_t b, std::uint8_t d) {
      return static_cast<std::uint8_t>(std::lround(b + (d - b) * v));
    };
    return Rgba8{mix(background.r, dark.r), mix(background.g, dark.g), mix(background.b, dark.b), 255};
  };
  Points quad, piece, scratch;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const Vec2 a = lo + Vec2(i * step.x(), j * step.y());
      quad = {a, a + Vec2(step.x(), 0), a + step, a + Vec2(0, step.y())};
      clip_to(quad, region.vertices(), piece, scratch);
      if (piece.size() < 3) continue;
      for (std::size_t k = 1; k + 1 < piece.size(); ++k) {
        scene.triangle(frame.to_pixel(piece[0]), frame.to_pixel(piece[k]), frame.to_pixel(piece[k + 1]),
                       colour(piece[0]), colour(piece[k]), colour(piece[k + 1]));
      }
    }
  }
}

void draw_trails(Scene& scene, const Trajectories& trajectories, const WorldFrame& frame,
                 double width, Rgba8 colour) {
  if (trajectories.positions.empty()) return;
  const std::size_t agents = trajectories.positions.front().size();
  Points path;
  for (std::size_t i = 0; i < agents; ++i) {
    path.clear();
    for (const Points& step : trajectories.positions) path.push_back(frame.to_pixel(step[i]));
    scene.polyline(path, width, colour, false);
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

// ---- cost plot --------------------------------------------------------------------------------

std::vector<double> nice_ticks(double lo, double hi, int target) {
  const double raw = (hi - lo) / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    step = m * mag;
    if (step >= raw) break;
  }
  std::vector<double> ticks;
  const double first = std::ceil(lo / step - 1e-9);
  for (double k = first;; k += 1.0) {
    const double v = k * step;
    if (v > hi + 1e-9 * step) break;
    ticks.push_back(std::abs(v) < 1e-12 * step ? 0.0 : v);
  }
  return ticks;
}

// Fixed-point label with as many decimals as the tick step needs; U+2212 for minus.
std::string tick_label(double v, double step) {
  const int decimals = std::clamp(static_cast<int>(-std::floor(std::log10(step) + 1e-9)), 0, 12);
  char buf[64];
  const bool scientific = std::abs(v) >= 1e6 || decimals > 6;
  const auto r = scientific
                     ? std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 4)
                     : std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
  std::string s(buf, r.ptr);
  if (!s.empty() && s[0] == '-') s = "\u2212" + s.substr(1);
  return s;
}

std::string exponent_label(int e) {
  std::string s = std::to_string(std::abs(e));
  return e < 0 ? "\u2212" + s : s;
}

struct Sizes {
  int font = 0;      // tick labels
  int label = 0;     // axis labels
  double tick = 0;   // tick length
  double pad = 0;
};
Sizes sizes_of(const FigureStyle& style) {
  const double s = length_scale(style);
  return {std::max(6, static_cast<int>(std::lround(style.font_size * s))),
          std::max(7, static_cast<int>(std::lround(1.25 * style.font_size * s))), 12.0 * s, 12.0 * s};
}

double tick_step(const std::vector<double>& ticks, double fallback) {
  return ticks.size() >= 2 ? ticks[1] - ticks[0] : fallback;
}

// Width of a log-axis label 10^e: "10" and the exponent at 0.7 size.
int log_label_width(detail::Font& font, int e, int size) {
  return font.width("10", size) + font.width(exponent_label(e), static_cast<int>(std::lround(0.7 * size)));
}

CostPlotLayout layout_with(detail::Font& font, const CostSeries& cost, const CostPlotOptions& options,
                           const FigureStyle& style) {
  check_style(style);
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

WorldFrame world_frame(const ConvexPolygon& region, const FigureStyle& style) {
  check_style(style);
  Vec2 lo = region.vertices()[0], hi = lo;
  for (const Vec2& v : region.vertices()) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const double m = style.margin * std::min(style.width, style.height);
  const double avail_w = style.width - 2 * m, avail_h = style.height - 2 * m;
  const Vec2 ext = hi - lo;
  WorldFrame f;
  f.scale = std::min(ext.x() > 0 ? avail_w / ext.x() : avail_h / ext.y(),
                     ext.y() > 0 ? avail_h / ext.y() : avail_w / ext.x());
  const Vec2 mid = (lo + hi) / 2;
  f.origin = Vec2(style.width / 2.0 - f.scale * mid.x(), style.height / 2.0 + f.scale * mid.y());
  return f;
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

Image render_partition(const OrderKDiagram& diagram, const FigureStyle& style,
                       const PartitionPicture& picture) {
  const WorldFrame frame = world_frame(diagram.region(), style);
  if (picture.trail) check_trajectories(*picture.trail, "partition trail");
  const double s = length_scale(style);
  Scene scene;
  scene.reserve(picture.density || picture.trail ? 16 * diagram.cells().size() + 64 : 64, diagram.sites().size());
  if (picture.density) shade_density(scene, *picture.density, diagram.region(), frame, style.background);
  const std::uint8_t alpha = picture.density
      ? static_cast<std::uint8_t>(std::lround(255 * std::clamp(style.density_cell_opacity, 0.0, 1.0)))
      : 255;
  const std::vector<int> colour = cell_colouring(diagram);
  const auto& cells = diagram.cells();
  if (picture.density || picture.trail) {
    // Translucent fills (or trails between fills and edges): edges as segments on top.
    std::vector<Points> polygons(cells.size());
    for (std::size_t c = 0; c < cells.size(); ++c) {
      polygons[c] = to_pixels(cells[c].polygon, frame);
      scene.convex_fill(polygons[c], opaque(pastel_colour(colour[c]), alpha));
    }
    if (picture.trail) draw_trails(scene, *picture.trail, frame, style.trajectory_width * s,
                                   opaque(style.trajectory_colour));
    for (const Points& poly : polygons) scene.polyline(poly, style.edge_width * s, opaque(style.edge_colour), true);
  } else {
    // Opaque fills: a canvas of the edge colour, the background outside the region, then each
    // cell inset by half the edge width. What stays uncovered is a band of the edge width
    // centred on every cell boundary, with mitred corners and no cracks, at a third of the
    // triangles of drawing edges as segments; and the canvas is covered about once, not twice.
    // The outside and the cells are painted fills (straight into the canvas: see gl_canvas.hpp;
    // with the outline and the dots painted too, OpenGL has nothing to draw), the cells built in
    // fixed chunks, each into a scene of its own, in parallel, appended in order: the
    // same scene for any thread count.
    outside_region(scene, diagram.region(), frame, style, opaque(style.background), true);
    const double half = style.edge_width * s / 2 / frame.scale;
    constexpr std::size_t chunk = 1024;
    std::vector<Scene> parts((cells.size() + chunk - 1) / chunk);
    tbb::parallel_for(std::size_t{0}, parts.size(), [&](std::size_t k) {
      Points inner, scratch;
      parts[k].reserve_fills(chunk, 8 * chunk);
      for (std::size_t c = k * chunk; c < std::min(cells.size(), (k + 1) * chunk); ++c) {
        inset(cells[c].polygon, half, inner, scratch);
        if (inner.size() < 3) continue;
        for (Vec2& q : inner) q = frame.to_pixel(q);
        parts[k].paint_convex(inner, opaque(pastel_colour(colour[c])));
      }
    });
    for (const Scene& part : parts) scene.append(part);
  }
  // The outline on top of the fills: painted too where they are.
  const Points outline = to_pixels(diagram.region().vertices(), frame);
  if (picture.density || picture.trail) {
    scene.polyline(outline, style.outline_width * s, opaque(style.outline_colour), true);
  } else {
    scene.paint_polyline(outline, style.outline_width * s, opaque(style.outline_colour), true);
  }
  for (const Vec2& p : diagram.sites()) scene.disc(frame.to_pixel(p), style.agent_radius * s, opaque(style.agent_colour));
  const bool edge_canvas = !(picture.density || picture.trail);
  return rasterize(scene, style, edge_canvas ? style.edge_colour : style.background);
}

Image render_trajectories(const ConvexPolygon& region, const Trajectories& trajectories,
                          const FigureStyle& style) {
  const WorldFrame frame = world_frame(region, style);
  check_trajectories(trajectories, "trajectories");
  const double s = length_scale(style);
  Scene scene;
  scene.polyline(to_pixels(region.vertices(), frame), style.outline_width * s, opaque(style.outline_colour), true);
  draw_trails(scene, trajectories, frame, style.trajectory_width * s, opaque(style.trajectory_colour));
  for (const Vec2& p : trajectories.positions.front()) {
    scene.disc(frame.to_pixel(p), style.start_radius * s, opaque(style.agent_colour));
  }
  for (const Vec2& p : trajectories.positions.back()) {
    scene.ring(frame.to_pixel(p), style.final_radius * s, style.final_ring_width * s, opaque(style.final_colour));
  }
  return rasterize(scene, style);
}

Vec2 CostPlotLayout::to_pixel(double t, double H) const {
  const double v = log_scale ? std::log10(H) : H;
  return {left + (t - t_min) / (t_max - t_min) * (right - left),
          bottom - (v - h_min) / (h_max - h_min) * (bottom - top)};
}

CostPlotLayout cost_plot_layout(const CostSeries& cost, const CostPlotOptions& options,
                                const FigureStyle& style) {
  detail::Font font(style.font_path);
  return layout_with(font, cost, options, style);
}

Image render_cost(const CostSeries& cost, const CostPlotOptions& options, const FigureStyle& style) {
  detail::Font font(style.font_path);
  const CostPlotLayout L = layout_with(font, cost, options, style);
  const Sizes z = sizes_of(style);
  const double s = length_scale(style);
  const Rgba8 axis = opaque(style.axis_colour);
  const double aw = style.axis_width * s;

  Scene scene;
  // Ticks inward on all four sides (as the paper's plot), the box, then the curve on top.
  for (double t : L.t_ticks) {
    const double x = L.left + (t - L.t_min) / (L.t_max - L.t_min) * (L.right - L.left);
    scene.segment({x, L.bottom}, {x, L.bottom - z.tick}, aw, axis);
    scene.segment({x, L.top}, {x, L.top + z.tick}, aw, axis);
  }
  for (double h : L.h_ticks) {
    const double y = L.bottom - (h - L.h_min) / (L.h_max - L.h_min) * (L.bottom - L.top);
    scene.segment({L.left, y}, {L.left + z.tick, y}, aw, axis);
    scene.segment({L.right, y}, {L.right - z.tick, y}, aw, axis);
  }
  scene.polyline({{L.left, L.top}, {L.right, L.top}, {L.right, L.bottom}, {L.left, L.bottom}}, aw, axis, true);
  Points curve;
  curve.reserve(cost.t.size());
  for (std::size_t i = 0; i < cost.t.size(); ++i) curve.push_back(L.to_pixel(cost.t[i], cost.H[i]));
  scene.polyline(curve, style.curve_width * s, opaque(style.curve_colour), false);
  Image image = rasterize(scene, style);

  // Labels.
  const int tick_baseline = static_cast<int>(std::lround(L.bottom + z.pad + z.font));
  const double t_step = tick_step(L.t_ticks, L.t_max - L.t_min);
  for (double t : L.t_ticks) {
    const std::string text = tick_label(t, t_step);
    const double x = L.left + (t - L.t_min) / (L.t_max - L.t_min) * (L.right - L.left);
    font.draw(image, text, static_cast<int>(std::lround(x - font.width(text, z.font) / 2.0)), tick_baseline,
              z.font, style.axis_colour);
  }
  const double h_step = tick_step(L.h_ticks, L.h_max - L.h_min);
  const int small = static_cast<int>(std::lround(0.7 * z.font));
  for (double h : L.h_ticks) {
    const int y = static_cast<int>(std::lround(L.bottom - (h - L.h_min) / (L.h_max - L.h_min) * (L.bottom - L.top) +
                                               0.36 * z.font));
    const int right = static_cast<int>(std::lround(L.left - z.pad));
    if (options.log_scale) {
      const int e = static_cast<int>(h);
      const int x = right - log_label_width(font, e, z.font);
      font.draw(image, "10", x, y, z.font, style.axis_colour);
      font.draw(image, exponent_label(e), x + font.width("10", z.font),
                y - static_cast<int>(std::lround(0.45 * z.font)), small, style.axis_colour);
    } else {
      const std::string text = tick_label(h, h_step);
      font.draw(image, text, right - font.width(text, z.font), y, z.font, style.axis_colour);
    }
  }
  const int xl_width = font.width(options.x_label, z.label);
  font.draw(image, options.x_label, static_cast<int>(std::lround((L.left + L.right) / 2 - xl_width / 2.0)),
            static_cast<int>(std::lround(tick_baseline + 12 * s + 1.2 * z.label)), z.label, style.axis_colour);
  font.draw(image, options.y_label, static_cast<int>(std::lround(20 * s)),
            static_cast<int>(std::lround((L.top + L.bottom) / 2 + 0.36 * z.label)), z.label, style.axis_colour);
  return image;
}

void write_run_figures(const std::string& dir, const RunFigures& figures, const FigureStyle& style,
                       const CostPlotOptions& cost_options) {
  if (!figures.initial || !figures.final) throw InvalidInput("write_run_figures: a partition is missing");
  const std::filesystem::path d(dir);
  PartitionPicture picture;
  picture.density = figures.density;
  write_png((d / "partition_initial.png").string(), render_partition(*figures.initial, style, picture));
  write_png((d / "trajectories.png").string(),
            render_trajectories(figures.initial->region(), figures.trajectories, style));
  write_png((d / "partition_final.png").string(), render_partition(*figures.final, style, picture));
  write_png((d / "cost.png").string(), render_cost(figures.cost, cost_options, style));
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
