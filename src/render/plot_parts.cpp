// SPDX-License-Identifier: GPL-3.0-or-later
#include "plot_parts.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>

namespace hovcov::render::detail {

std::vector<double> nice_ticks(double lo, double hi, int target) {
  const double raw = (hi - lo) / std::max(1, target);
  if (!(raw > 0.0) || !std::isfinite(raw)) return {lo};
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

std::string tick_label(double v, double step) {
  const int decimals = std::clamp(static_cast<int>(-std::floor(std::log10(step) + 1e-9)), 0, 12);
  char buf[64];
  const bool scientific = std::abs(v) >= 1e6 || decimals > 6;
  const auto r = scientific ? std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 4)
                            : std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
  std::string s(buf, r.ptr);
  if (!s.empty() && s[0] == '-') s = "\u2212" + s.substr(1);
  return s;
}

std::string exponent_label(int e) {
  std::string s = std::to_string(std::abs(e));
  return e < 0 ? "\u2212" + s : s;
}

double tick_step(const std::vector<double>& ticks, double fallback) {
  return ticks.size() >= 2 ? ticks[1] - ticks[0] : fallback;
}

int log_label_width(Font& font, int e, int size) {
  return font.width("10", size) + font.width(exponent_label(e), static_cast<int>(std::lround(0.7 * size)));
}

void add_axes(Scene& scene, const Box& b, double x_lo, double x_hi, double y_lo, double y_hi,
              const std::vector<double>& x_ticks, const std::vector<double>& y_ticks, const Sizes& z, Rgb colour) {
  scene.add(Path{{{b.left, b.top}, {b.right, b.top}, {b.right, b.bottom}, {b.left, b.bottom}}, z.line, colour, true});
  const double x_step = tick_step(x_ticks, x_hi - x_lo), y_step = tick_step(y_ticks, y_hi - y_lo);
  for (double v : x_ticks) {
    const double x = b.left + (v - x_lo) / (x_hi - x_lo) * (b.right - b.left);
    scene.add(Path{{{x, b.bottom}, {x, b.bottom + z.tick}}, z.line, colour, false});
    scene.add(Text{tick_label(v, x_step), {x, b.bottom + z.tick + z.pad / 2 + z.font}, double(z.font), Align::centre,
                   colour, {}});
  }
  for (double v : y_ticks) {
    const double y = b.bottom - (v - y_lo) / (y_hi - y_lo) * (b.bottom - b.top);
    scene.add(Path{{{b.left, y}, {b.left - z.tick, y}}, z.line, colour, false});
    scene.add(Text{tick_label(v, y_step), {b.left - z.tick - z.pad / 2, y + 0.36 * z.font}, double(z.font),
                   Align::right, colour, {}});
  }
}

ColourRange colour_range(const std::vector<double>& values, bool log) {
  ColourRange r;
  r.log = log;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (double v : values) {
    if (!std::isfinite(v) || (log && !(v > 0.0))) continue;
    const double u = log ? std::log10(v) : v;
    lo = std::min(lo, u);
    hi = std::max(hi, u);
  }
  if (!(lo <= hi)) lo = 0, hi = 1;
  if (log) {
    lo = std::floor(lo + 1e-9);
    hi = std::ceil(hi - 1e-9);
  }
  if (!(hi > lo)) hi = lo + 1.0;
  r.lo = lo, r.hi = hi;
  if (log) {
    const int decades = static_cast<int>(hi - lo), every = std::max(1, (decades + 5) / 6);
    for (int e = static_cast<int>(lo); e <= static_cast<int>(hi); e += every) r.ticks.push_back(e);
  } else {
    r.ticks = nice_ticks(lo, hi, 5);
  }
  return r;
}

int colour_bar_label_width(Font& font, const ColourRange& range, int size) {
  int widest = 0;
  const double step = tick_step(range.ticks, range.hi - range.lo);
  for (double v : range.ticks) {
    widest = std::max(widest, range.log ? log_label_width(font, static_cast<int>(v), size)
                                        : font.width(tick_label(v, step), size));
  }
  return widest;
}

Rgb range_colour(ColourMap map, const ColourRange& range, double v) {
  if (!std::isfinite(v) || (range.log && !(v > 0.0))) return colour_at(map, 0.0);
  const double u = range.log ? std::log10(v) : v;
  return colour_at(map, (u - range.lo) / (range.hi - range.lo));
}

void add_colour_bar(Scene& scene, Font&, const Box& b, ColourMap map, const ColourRange& range,
                    const std::string& label, const Sizes& z, Rgb colour) {
  Image ramp(1, 256);
  for (int i = 0; i < 256; ++i) ramp.set(0, i, colour_at(map, (255 - i) / 255.0));
  scene.add(Raster{ramp, b.left, b.top, b.right, b.bottom, {}});
  scene.add(Path{{{b.left, b.top}, {b.right, b.top}, {b.right, b.bottom}, {b.left, b.bottom}}, z.line, colour, true});
  const double step = tick_step(range.ticks, range.hi - range.lo);
  for (double v : range.ticks) {
    const double y = b.bottom - (v - range.lo) / (range.hi - range.lo) * (b.bottom - b.top);
    scene.add(Path{{{b.right, y}, {b.right + z.tick, y}}, z.line, colour, false});
    const Vec2 at(b.right + z.tick + z.pad / 2, y + 0.36 * z.font);
    if (range.log) {
      scene.add(Text{"10", at, double(z.font), Align::left, colour, exponent_label(static_cast<int>(v))});
    } else {
      scene.add(Text{tick_label(v, step), at, double(z.font), Align::left, colour, {}});
    }
  }
  if (!label.empty()) {
    scene.add(Text{label, {(b.left + b.right) / 2, b.top - z.pad - 0.5 * z.font}, double(z.font), Align::centre, colour, {}});
  }
}

}  // namespace hovcov::render::detail
