// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Scene: a figure described once, as plain data, and drawn by every back end
/// (hovcov/render/backends.hpp: PNG through OSMesa, PDF through Cairo, SVG).
///
/// A scene is a canvas `width` x `height` in scene units (one unit is one pixel of the PNG and
/// 1/dpi inch in the vector files), x to the right, y down, and a list of items drawn in the
/// order they were added, except text, which every back end draws last, on top of everything
/// (labels are placed where they cover nothing that matters). Items:
/// - Shape: rings filled by the even-odd rule (an outer ring and its holes: cells, regions,
///   obstacles), optionally outlined; one `<path>` in SVG.
/// - Path: a polyline of a given width (square caps, mitred joins), open or closed.
/// - Marker: a disc, or a ring of a given line width.
/// - Raster: an image stretched over a rectangle, each pixel a constant colour (no smoothing),
///   optionally clipped to rings (a heat map inside a region).
/// - Text: one line of UTF-8 at a baseline point, aligned left, centre or right, with an optional
///   superscript (the exponent of 10^e); DejaVu Sans (or FigureStyle::font_path) in every back end.
/// Colour bars, axes and the figures themselves are built from these (hovcov/render/figures.hpp).
///
/// Thread-safety: a plain value.
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "hovcov/geometry/vec2.hpp"
#include "hovcov/render/image.hpp"

namespace hovcov::render {

/// An sRGB colour with opacity (255 opaque).
struct Rgba {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;  ///< channels, 0..255
  friend bool operator==(const Rgba&, const Rgba&) = default;
};
/// @return c, opaque or with opacity `alpha`.
inline Rgba with_alpha(Rgb c, std::uint8_t alpha = 255) { return {c.r, c.g, c.b, alpha}; }

/// Rings filled by the even-odd rule; `fill.a == 0` and `stroke_width == 0` draw nothing.
struct Shape {
  std::vector<Points> rings;    ///< each at least 3 points, either orientation, not closed
  Rgba fill{0, 0, 0, 0};        ///< fill colour (alpha 0: not filled)
  Rgb stroke{0, 0, 0};          ///< outline colour
  double stroke_width = 0.0;    ///< outline width, centred on the rings (0: none)
  /// For the cells of a tiling, whose neighbours draw the other half of every shared edge: the
  /// PNG back end may then paint only the half of the outline inside the rings (each cell
  /// painted once, mitred corners); the vector back ends stroke centred, later cells over earlier.
  bool tiles = false;
};
/// A polyline `width` wide.
struct Path {
  Points points;       ///< at least 1 point (one point: a square of side `width`)
  double width = 1.0;  ///< > 0
  Rgb colour{0, 0, 0};
  bool closed = false;  ///< join the last point to the first
};
/// A disc (ring_width 0) or a ring of centre-line radius `radius`.
struct Marker {
  Vec2 centre = Vec2::Zero();
  double radius = 1.0;       ///< > 0
  Rgb colour{0, 0, 0};
  double ring_width = 0.0;   ///< 0: a filled disc
};
/// An image over the rectangle [x0, x1] x [y0, y1] (image row 0 at y0).
struct Raster {
  Image image;
  double x0 = 0, y0 = 0, x1 = 1, y1 = 1;  ///< x0 < x1, y0 < y1
  std::vector<Points> clip;                ///< rings (even-odd); empty: the whole rectangle
};
/// Horizontal alignment of a text about its anchor.
enum class Align { left, centre, right };
/// One line of text; its baseline passes through `anchor`.
struct Text {
  std::string text;          ///< UTF-8
  Vec2 anchor = Vec2::Zero();
  double size = 12.0;        ///< pixels per em, > 0
  Align align = Align::left;
  Rgb colour{0, 0, 0};
  std::string superscript;   ///< drawn after `text`, raised, at 0.7 times the size
};
using Item = std::variant<Shape, Path, Marker, Raster, Text>;

/// The figure as data: size, background, font and the items in drawing order.
class Scene {
 public:
  /// @param width, height  the canvas in scene units (pixels), 1..16384 each.
  /// @param background     the colour under everything.
  /// @throws InvalidInput  for a size out of range.
  Scene(int width, int height, Rgb background = {255, 255, 255});
  int width() const { return width_; }
  int height() const { return height_; }
  Rgb background() const { return background_; }
  /// TrueType font for every Text; empty: the one found at configure time (DejaVu Sans).
  const std::string& font_path() const { return font_path_; }
  void set_font_path(std::string path) { font_path_ = std::move(path); }
  /// Appends an item (drawn after those already there; text after every other item).
  void add(Item item) { items_.push_back(std::move(item)); }
  const std::vector<Item>& items() const { return items_; }

 private:
  int width_, height_;
  Rgb background_;
  std::string font_path_;
  std::vector<Item> items_;
};

}  // namespace hovcov::render
