// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Internal: the parts figures are made of: tick values and labels, an axes box with ticks, a
// colour bar, a heat map raster; all as Scene items.
#include <string>
#include <vector>

#include "hovcov/render/colour_map.hpp"
#include "hovcov/render/scene.hpp"
#include "text.hpp"

namespace hovcov::render::detail {

/// About `target` round values (1, 2, 5 times a power of 10) within [lo, hi].
std::vector<double> nice_ticks(double lo, double hi, int target);
/// Fixed-point label with as many decimals as the tick step needs; U+2212 for minus.
std::string tick_label(double v, double step);
/// The exponent of a 10^e label, U+2212 for minus.
std::string exponent_label(int e);
double tick_step(const std::vector<double>& ticks, double fallback);
/// Width of the log-axis label 10^e at `size`.
int log_label_width(Font& font, int e, int size);

/// Pixel sizes of a figure's text and ticks.
struct Sizes {
  int font = 0;      // tick labels
  int label = 0;     // axis labels, title
  double tick = 0;   // tick length
  double pad = 0;
  double line = 0;   // axes lines
};

/// A box [left, right] x [top, bottom] in pixels.
struct Box {
  double left = 0, top = 0, right = 0, bottom = 0;
};

/// The box's four sides, ticks outward on the left and bottom at the given values (mapped
/// linearly from [x_lo, x_hi] and [y_lo, y_hi]), and their labels.
void add_axes(Scene& scene, const Box& box, double x_lo, double x_hi, double y_lo, double y_hi,
              const std::vector<double>& x_ticks, const std::vector<double>& y_ticks, const Sizes& z, Rgb colour);

/// The colour range of a colour bar: [lo, hi] (exponents of 10 if log).
struct ColourRange {
  double lo = 0, hi = 1;
  bool log = false;
  std::vector<double> ticks;
};
/// The range of finite values (of log10 of the positive ones if log), widened if empty.
ColourRange colour_range(const std::vector<double>& values, bool log);
/// The widest tick label of the colour bar, in pixels.
int colour_bar_label_width(Font& font, const ColourRange& range, int size);
/// The colour bar in `box`: the map bottom (lo) to top (hi), outlined, ticks and labels on the
/// right, `label` centred above.
void add_colour_bar(Scene& scene, Font& font, const Box& box, ColourMap map, const ColourRange& range,
                    const std::string& label, const Sizes& z, Rgb colour);
/// The value's colour in the range (NaN and, on a log range, v <= 0: the lowest).
Rgb range_colour(ColourMap map, const ColourRange& range, double v);

}  // namespace hovcov::render::detail
