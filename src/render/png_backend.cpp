// SPDX-License-Identifier: GPL-3.0-or-later
// The PNG back end: a Scene lowered to gl_canvas's triangles and painted fills, then the text.
//
// Order. gl_canvas draws its triangles (OpenGL) first and then its painted ops (fills, rounds,
// pictures) in their order, so a Path goes to OpenGL only while nothing has been painted yet (the
// leading curves of a trajectory or cost picture); every later item is painted, which keeps the
// scene's order exactly. Text is composited last on the box-filtered image.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <tbb/parallel_for.h>

#include "gl_canvas.hpp"
#include "hovcov/error.hpp"
#include "hovcov/geometry/clip_convex.hpp"
#include "hovcov/render/backends.hpp"
#include "hovcov/render/render_config.hpp"
#include "text.hpp"

namespace hovcov::render {
namespace {

using detail::Rgba8;

Rgba8 rgba8(Rgba c) { return {c.r, c.g, c.b, c.a}; }

double signed_area(const Points& p) {
  double a = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec2& u = p[i];
    const Vec2& v = p[(i + 1) % p.size()];
    a += u.x() * v.y() - v.x() * u.y();
  }
  return a / 2;
}

bool is_convex(const Points& p) {
  int sign = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec2 a = p[(i + 1) % p.size()] - p[i], b = p[(i + 2) % p.size()] - p[(i + 1) % p.size()];
    const double c = a.x() * b.y() - a.y() * b.x();
    if (c == 0.0) continue;
    const int s = c > 0 ? 1 : -1;
    if (sign != 0 && s != sign) return false;
    sign = s;
  }
  return true;
}

// `out` becomes the convex `poly` (either orientation) shrunk by distance d: clipped by each
// edge's line moved inwards by d.
void inset(const Points& poly, double d, Points& out, Points& scratch) {
  out = poly;
  const double orient = signed_area(poly) > 0 ? 1.0 : -1.0;
  const std::size_t m = poly.size();
  for (std::size_t e = 0; e < m && out.size() >= 3; ++e) {
    const Vec2 a = poly[e], dir = poly[(e + 1) % m] - a;
    const double len = dir.norm();
    if (!(len > 0.0)) continue;
    const Vec2 n = orient * Vec2(-dir.y() / len, dir.x() / len);  // inward
    clip_convex(out, [&](const Vec2& p) { return n.dot(p - a) - d; }, scratch);
    out.swap(scratch);
  }
}

// A tiling cell (one convex ring, opaque fill): the ring in the stroke colour, then the ring
// inset by half the stroke width in the fill colour. What stays of the first is the inner half
// of a band centred on the boundary, mitred; the neighbour paints the other half.
bool paint_tile(detail::Scene& out, const Shape& s) {
  if (!s.tiles || s.rings.size() != 1 || s.fill.a != 255 || !(s.stroke_width > 0.0) || s.rings[0].size() < 3 ||
      !is_convex(s.rings[0])) {
    return false;
  }
  thread_local Points inner, scratch;
  out.paint_convex(s.rings[0], detail::opaque(s.stroke));
  inset(s.rings[0], s.stroke_width / 2, inner, scratch);
  if (inner.size() >= 3) out.paint_convex(inner, rgba8(s.fill));
  return true;
}

void paint_shape(detail::Scene& out, const Shape& s) {
  if (paint_tile(out, s)) return;
  if (s.fill.a > 0) {
    if (s.rings.size() == 1 && s.rings[0].size() >= 3 && is_convex(s.rings[0])) {
      out.paint_convex(s.rings[0], rgba8(s.fill));
    } else {
      out.paint_rings(s.rings, rgba8(s.fill));
    }
  }
  if (s.stroke_width > 0.0) {
    for (const Points& r : s.rings) out.paint_polyline(r, s.stroke_width, detail::opaque(s.stroke), true);
  }
}

// Consecutive shapes are lowered in fixed chunks in parallel, each into a scene of its own,
// appended in order: the same scene for any thread count.
std::size_t lower_shapes(detail::Scene& out, const std::vector<Item>& items, std::size_t first) {
  std::size_t last = first;
  while (last < items.size() && std::holds_alternative<Shape>(items[last])) ++last;
  constexpr std::size_t chunk = 1024;
  std::vector<detail::Scene> parts((last - first + chunk - 1) / chunk);
  tbb::parallel_for(std::size_t{0}, parts.size(), [&](std::size_t k) {
    parts[k].reserve_fills(2 * chunk, 16 * chunk);
    for (std::size_t i = first + k * chunk; i < std::min(last, first + (k + 1) * chunk); ++i) {
      paint_shape(parts[k], std::get<Shape>(items[i]));
    }
  });
  for (const detail::Scene& part : parts) out.append(part);
  return last;
}

// The scene's items other than text, in order: paths to OpenGL until the first painted item.
void lower(detail::Scene& out, const Scene& scene) {
  bool painting = false;
  const std::vector<Item>& items = scene.items();
  for (std::size_t i = 0; i < items.size();) {
    const Item& item = items[i];
    if (std::holds_alternative<Shape>(item)) {
      i = lower_shapes(out, items, i);
      painting = true;
      continue;
    }
    if (const auto* p = std::get_if<Path>(&item)) {
      if (!p->points.empty() && p->width > 0.0) {
        if (painting) {
          out.paint_polyline(p->points, p->width, detail::opaque(p->colour), p->closed);
        } else {
          out.polyline(p->points, p->width, detail::opaque(p->colour), p->closed);
        }
      }
    } else if (const auto* m = std::get_if<Marker>(&item)) {
      if (m->ring_width > 0.0) {
        out.ring(m->centre, m->radius, m->ring_width, detail::opaque(m->colour));
      } else {
        out.disc(m->centre, m->radius, detail::opaque(m->colour));
      }
      painting = true;
    } else if (const auto* r = std::get_if<Raster>(&item)) {
      out.paint_image(r->image, r->x0, r->y0, r->x1, r->y1, r->clip);
      painting = true;
    }
    ++i;
  }
}

void draw_text(Image& image, detail::Font& font, const Text& t) {
  const int size = std::max(1, static_cast<int>(std::lround(t.size)));
  const int small = std::max(1, static_cast<int>(std::lround(0.7 * t.size)));
  const int w = font.width(t.text, size) + (t.superscript.empty() ? 0 : font.width(t.superscript, small));
  double x = t.anchor.x();
  if (t.align == Align::centre) x -= w / 2.0;
  if (t.align == Align::right) x -= w;
  const int left = static_cast<int>(std::lround(x)), baseline = static_cast<int>(std::lround(t.anchor.y()));
  font.draw(image, t.text, left, baseline, size, t.colour);
  if (!t.superscript.empty()) {
    font.draw(image, t.superscript, left + font.width(t.text, size),
              baseline - static_cast<int>(std::lround(0.45 * t.size)), small, t.colour);
  }
}

}  // namespace

Image draw_png(const Scene& scene, int supersample) {
  if (supersample < 1 || supersample > config::max_supersample) {
    throw InvalidInput("supersample = " + std::to_string(supersample) + " is out of range 1.." +
                       std::to_string(config::max_supersample));
  }
  const int ss = std::max(1, std::min(supersample, config::max_image_side / std::max(scene.width(), scene.height())));
  detail::Scene canvas;
  lower(canvas, scene);
  Image image = detail::rasterize(canvas, scene.width(), scene.height(), ss, scene.background());
  const auto has_text = std::any_of(scene.items().begin(), scene.items().end(),
                                    [](const Item& it) { return std::holds_alternative<Text>(it); });
  if (!has_text) return image;
  detail::Font& font = detail::thread_font(scene.font_path());
  for (const Item& item : scene.items()) {
    if (const auto* t = std::get_if<Text>(&item)) draw_text(image, font, *t);
  }
  return image;
}

}  // namespace hovcov::render
