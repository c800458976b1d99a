// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Internal: a list of coloured triangles in pixel coordinates (the scene), the shapes the figures
// are built from (convex fills, thick segments, discs, rings), and its rasterisation by OSMesa.
#include <cstdint>
#include <vector>

#include "hovcov/geometry/vec2.hpp"
#include "hovcov/render/image.hpp"

namespace hovcov::render::detail {

struct Rgba8 {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
};
inline Rgba8 opaque(Rgb c, std::uint8_t alpha = 255) { return {c.r, c.g, c.b, alpha}; }

/// Triangles in the final image's pixel coordinates (x right, y down), drawn in insertion order
/// (with alpha blending if some colour is translucent), then the painted ops on top of all
/// triangles, in their insertion order: fills (convex polygons, or rings by the even-odd rule,
/// of one colour), rounds (discs and rings) and pictures (images over a rectangle, clipped). Lines are tessellated here, not drawn
/// by OpenGL's line mode, so wide lines look the same on every driver. Fills and rounds are not
/// triangles: rasterize paints the canvas pixels whose centres lie in the shape straight into the
/// canvas after OpenGL, one row span per row (an exact circle; on llvmpipe a square cut by a
/// discarding shader cost a quarter of a 10^4-cell picture, its fragments a third of the canvas
/// again; a small polygon costs llvmpipe ~5000 instructions per fan triangle whatever its size,
/// some 200M for the 4*10^4 triangles of a 10^4-cell partition, a painted one ~2000 in all).
class Scene {
 public:
  void triangle(const Vec2& a, const Vec2& b, const Vec2& c, Rgba8 ca, Rgba8 cb, Rgba8 cc);
  void triangle(const Vec2& a, const Vec2& b, const Vec2& c, Rgba8 colour) {
    triangle(a, b, c, colour, colour, colour);
  }
  /// A convex polygon (either orientation) as a fan.
  void convex_fill(const Points& polygon, Rgba8 colour);
  /// A segment `width` wide with square caps (extended by width/2 at both ends), which closes
  /// the joints of polylines with turns of up to 90 degrees.
  void segment(const Vec2& a, const Vec2& b, double width, Rgba8 colour);
  void polyline(const Points& points, double width, Rgba8 colour, bool closed);
  /// A convex polygon (either orientation, at least 3 points) painted after the triangles: the
  /// canvas pixels whose centres lie in it (half-open, see paint_fill) take `colour`.
  void paint_convex(const Points& polygon, Rgba8 colour);
  /// As polyline, of painted fills (the same quads as segment's two triangles).
  void paint_polyline(const Points& points, double width, Rgba8 colour, bool closed);
  /// Rings (each at least 3 points) painted by the even-odd rule, in scene order with the other
  /// painted fills and the rounds; the pixel rule of paint_fill.
  void paint_rings(const std::vector<Points>& rings, Rgba8 colour);
  /// The image over [x0, x1] x [y0, y1] (scene pixels), each canvas pixel whose centre lies in
  /// the rectangle (and in `clip` by the even-odd rule, if not empty) taking the colour of the
  /// image pixel under it; painted in scene order. `image` must outlive the rasterisation.
  void paint_image(const Image& image, double x0, double y0, double x1, double y1,
                   const std::vector<Points>& clip);
  /// The points within `radius` of `centre` (painted after all triangles, in order with the
  /// painted fills).
  void disc(const Vec2& centre, double radius, Rgba8 colour);
  /// The points within width/2 of the circle of `radius` about `centre` (as disc).
  void ring(const Vec2& centre, double radius, double width, Rgba8 colour);

  /// Room for `triangles` more triangles and `rounds` more rounds without reallocating.
  void reserve(std::size_t triangles, std::size_t rounds = 0) {
    xy_.reserve(xy_.size() + 6 * triangles);
    rgba_.reserve(rgba_.size() + 12 * triangles);
    rounds_.reserve(rounds_.size() + rounds);
  }
  /// Room for `fills` more painted fills of `points` points in all.
  void reserve_fills(std::size_t fills, std::size_t points) {
    fills_.reserve(fills_.size() + fills);
    fill_points_.reserve(fill_points_.size() + points);
  }
  /// Appends `other`'s triangles, fills and rounds after these.
  void append(const Scene& other);
  std::size_t vertex_count() const { return rgba_.size() / 4; }
  /// Whether some triangle vertex has alpha < 255; if none has, the triangles are drawn without
  /// blending.
  bool translucent() const { return translucent_; }
  /// Whether some triangle has vertices of different colours (Gouraud shading); if none has,
  /// the scene is drawn with flat shading.
  bool shaded() const { return shaded_; }
  /// Per vertex: x, y (pixels).
  const std::vector<float>& xy() const { return xy_; }
  /// Per vertex: r, g, b, a.
  const std::vector<std::uint8_t>& rgba() const { return rgba_; }
  /// An annulus: the points p with inner <= |p - centre| <= outer (pixels; inner 0 for a disc).
  struct Round {
    Vec2 centre;
    double outer = 0, inner = 0;
    Rgba8 colour;
  };
  const std::vector<Round>& rounds() const { return rounds_; }
  /// A painted fill: fill_points()[first, first + count), in pixels; a convex polygon if
  /// `rings` is 0, else `rings` rings whose point counts are ring_sizes()[ring, ring + rings).
  struct Fill {
    std::uint32_t first = 0, count = 0;
    Rgba8 colour;
    std::uint32_t ring = 0, rings = 0;
  };
  const std::vector<Fill>& fills() const { return fills_; }
  const std::vector<Vec2>& fill_points() const { return fill_points_; }
  const std::vector<std::uint32_t>& ring_sizes() const { return ring_sizes_; }
  /// A painted image; `clip` indexes fills() (a ring fill) or is -1.
  struct Picture {
    const Image* image = nullptr;
    double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    std::int64_t clip = -1;
  };
  const std::vector<Picture>& pictures() const { return pictures_; }
  /// What is painted after OpenGL, in order: kind (0 fill, 1 round, 2 picture) and index.
  struct Op {
    std::uint8_t kind = 0;
    std::uint32_t index = 0;
  };
  const std::vector<Op>& ops() const { return ops_; }

 private:
  void vertex(const Vec2& p, Rgba8 c);
  void paint_segment(const Vec2& a, const Vec2& b, double width, Rgba8 colour);

  std::vector<float> xy_;
  std::vector<std::uint8_t> rgba_;
  std::vector<Round> rounds_;
  std::vector<Fill> fills_;
  std::vector<Vec2> fill_points_;
  std::vector<std::uint32_t> ring_sizes_;
  std::vector<Picture> pictures_;
  std::vector<Op> ops_;
  bool translucent_ = false;
  bool shaded_ = false;
};

/// Paints the rings fill `fill` (Fill::rings > 0) of `scene` as paint_fill would each of its
/// row spans, by the even-odd rule. Exposed for the tests.
void paint_ring_fill(const Scene& scene, const Scene::Fill& fill, int scale, std::uint8_t* canvas, int cw, int ch,
                     int row0 = 0, int row1 = 1 << 30);

/// Paints `round` into an RGBA canvas of cw x ch pixels (row 0 at the top) that is `scale` times
/// the scene's pixel size, in canvas rows [row0, row1) only: every canvas pixel whose centre, in
/// scene pixels, lies in the annulus takes the round's colour (alpha-blended if translucent:
/// (src a + dst (255 - a)) / 255, rounded). Exposed for the tests.
void paint_round(const Scene::Round& round, int scale, std::uint8_t* canvas, int cw, int ch, int row0 = 0,
                 int row1 = 1 << 30);

/// Paints the convex polygon `points[0, count)` (scene pixels; either orientation) into the
/// canvas as paint_round does: in canvas coordinates (scene pixels times `scale`), the pixels
/// whose centres (x, y) satisfy, for the row's crossings of the boundary, left <= x < right, on
/// the rows whose centres satisfy top <= y < bottom (each edge counts its lower-y end, not its
/// upper: polygons that share an edge paint each pixel once). Exposed for the tests.
void paint_fill(const Vec2* points, std::size_t count, Rgba8 colour, int scale, std::uint8_t* canvas, int cw,
                int ch, int row0 = 0, int row1 = 1 << 30);

/// The box filter of the default supersampling 2: canvas rows r0 and r1 (RGBA, 2 * width pixels
/// each) to `width` RGB image pixels at dst, each channel (sum of its four bytes + 2) >> 2;
/// `sum` is working space. Exposed for the tests.
void downsample_2x2(const std::uint8_t* r0, const std::uint8_t* r1, std::uint8_t* dst, int width,
                    std::vector<std::uint16_t>& sum);

/// Draws the scene on a `supersample`-times larger canvas cleared to `clear` and box-filters it
/// down to width x height. Serialised on one process-wide OSMesa context, created on first use;
/// a scene without triangles (only fills and rounds) is painted without OpenGL (the same pixels).
/// @throws std::runtime_error  if OSMesa cannot create a context or bind the canvas.
Image rasterize(const Scene& scene, int width, int height, int supersample, Rgb clear);

}  // namespace hovcov::render::detail
