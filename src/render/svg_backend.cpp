// SPDX-License-Identifier: GPL-3.0-or-later
// The SVG back end, written directly (backends.hpp says why not Cairo's): one element per item,
// in order, text last; numbers with at most three decimals, so the same scene gives the same bytes.
#include <charconv>
#include <cmath>
#include <string>

#include "hovcov/error.hpp"
#include "hovcov/render/backends.hpp"

namespace hovcov::render {
namespace {

void number(std::string& out, double v) {
  if (!std::isfinite(v)) v = 0.0;
  v = std::round(v * 1000.0) / 1000.0;
  if (v == 0.0) v = 0.0;  // no "-0"
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

void colour(std::string& out, Rgb c) {
  static const char* hex = "0123456789abcdef";
  out += '#';
  for (std::uint8_t v : {c.r, c.g, c.b}) {
    out += hex[v >> 4];
    out += hex[v & 15];
  }
}

void escaped(std::string& out, const std::string& text) {
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
}

void path_data(std::string& out, const Points& points, bool closed) {
  for (std::size_t i = 0; i < points.size(); ++i) {
    out += i == 0 ? 'M' : 'L';
    number(out, points[i].x());
    out += ' ';
    number(out, points[i].y());
  }
  if (closed) out += 'Z';
}

void rings_data(std::string& out, const std::vector<Points>& rings) {
  for (const Points& r : rings) {
    if (r.size() >= 3) path_data(out, r, true);
  }
}

void attribute(std::string& out, const char* name, double v) {
  out += ' ';
  out += name;
  out += "=\"";
  number(out, v);
  out += '"';
}

void shape(std::string& out, const Shape& s) {
  out += "<path d=\"";
  rings_data(out, s.rings);
  out += "\" fill-rule=\"evenodd\" fill=\"";
  if (s.fill.a > 0) {
    colour(out, {s.fill.r, s.fill.g, s.fill.b});
    out += '"';
    if (s.fill.a < 255) attribute(out, "fill-opacity", s.fill.a / 255.0);
  } else {
    out += "none\"";
  }
  if (s.stroke_width > 0.0) {
    out += " stroke=\"";
    colour(out, s.stroke);
    out += "\" stroke-linejoin=\"miter\"";
    attribute(out, "stroke-width", s.stroke_width);
  }
  out += "/>\n";
}

void path(std::string& out, const Path& p) {
  if (p.points.empty() || !(p.width > 0.0)) return;
  out += "<path d=\"";
  path_data(out, p.points.size() == 1 ? Points{p.points[0], p.points[0]} : p.points, p.closed);
  out += "\" fill=\"none\" stroke=\"";
  colour(out, p.colour);
  out += "\" stroke-linecap=\"square\" stroke-linejoin=\"miter\"";
  attribute(out, "stroke-width", p.width);
  out += "/>\n";
}

void marker(std::string& out, const Marker& m) {
  out += "<circle";
  attribute(out, "cx", m.centre.x());
  attribute(out, "cy", m.centre.y());
  attribute(out, "r", m.radius);
  if (m.ring_width > 0.0) {
    out += " fill=\"none\" stroke=\"";
    colour(out, m.colour);
    out += '"';
    attribute(out, "stroke-width", m.ring_width);
  } else {
    out += " fill=\"";
    colour(out, m.colour);
    out += '"';
  }
  out += "/>\n";
}

std::string base64(const std::string& bytes) {
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const auto b = [&](std::size_t k) { return k < bytes.size() ? static_cast<unsigned char>(bytes[k]) : 0u; };
    const unsigned v = (b(i) << 16) | (b(i + 1) << 8) | b(i + 2);
    out += table[(v >> 18) & 63];
    out += table[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? table[(v >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? table[v & 63] : '=';
  }
  return out;
}

void raster(std::string& out, const Raster& r, int& clips) {
  std::string clip_ref;
  if (!r.clip.empty()) {
    const std::string id = "clip" + std::to_string(clips++);
    out += "<clipPath id=\"" + id + "\"><path clip-rule=\"evenodd\" d=\"";
    rings_data(out, r.clip);
    out += "\"/></clipPath>\n";
    clip_ref = " clip-path=\"url(#" + id + ")\"";
  }
  out += "<image";
  attribute(out, "x", r.x0);
  attribute(out, "y", r.y0);
  attribute(out, "width", r.x1 - r.x0);
  attribute(out, "height", r.y1 - r.y0);
  out += " preserveAspectRatio=\"none\" image-rendering=\"optimizeSpeed\" style=\"image-rendering:pixelated\"" + clip_ref +
         " xlink:href=\"data:image/png;base64," + base64(encode_png(r.image)) + "\"/>\n";
}

void text(std::string& out, const Text& t) {
  out += "<text";
  attribute(out, "x", t.anchor.x());
  attribute(out, "y", t.anchor.y());
  attribute(out, "font-size", t.size);
  out += " xml:space=\"preserve\" font-family=\"DejaVu Sans\" fill=\"";
  colour(out, t.colour);
  out += "\" text-anchor=\"";
  out += t.align == Align::left ? "start" : t.align == Align::centre ? "middle" : "end";
  out += "\">";
  escaped(out, t.text);
  if (!t.superscript.empty()) {
    out += "<tspan";
    attribute(out, "dy", -0.45 * t.size);
    attribute(out, "font-size", 0.7 * t.size);
    out += '>';
    escaped(out, t.superscript);
    out += "</tspan>";
  }
  out += "</text>\n";
}

}  // namespace

std::string draw_svg(const Scene& scene, double dpi) {
  if (!(dpi > 0.0) || !std::isfinite(dpi)) throw InvalidInput("dpi = " + std::to_string(dpi) + " must be > 0");
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" "
                    "xmlns:xlink=\"http://www.w3.org/1999/xlink\" version=\"1.1\"";
  const double pt = 72.0 / dpi;
  out += " width=\"";
  number(out, scene.width() * pt);
  out += "pt\" height=\"";
  number(out, scene.height() * pt);
  out += "pt\" viewBox=\"0 0 " + std::to_string(scene.width()) + ' ' + std::to_string(scene.height()) + "\">\n";
  out += "<rect width=\"" + std::to_string(scene.width()) + "\" height=\"" + std::to_string(scene.height()) +
         "\" fill=\"";
  colour(out, scene.background());
  out += "\"/>\n";
  int clips = 0;
  for (const Item& item : scene.items()) {
    if (const auto* s = std::get_if<Shape>(&item)) shape(out, *s);
    if (const auto* p = std::get_if<Path>(&item)) path(out, *p);
    if (const auto* m = std::get_if<Marker>(&item)) marker(out, *m);
    if (const auto* r = std::get_if<Raster>(&item)) raster(out, *r, clips);
  }
  for (const Item& item : scene.items()) {
    if (const auto* t = std::get_if<Text>(&item)) text(out, *t);
  }
  out += "</svg>\n";
  return out;
}

}  // namespace hovcov::render
