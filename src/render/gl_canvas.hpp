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
/// with alpha blending. Shapes are tessellated here, not by OpenGL's line and point modes, so
/// wide lines and dots look the same on every driver.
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
  void disc(const Vec2& centre, double radius, Rgba8 colour);
  void ring(const Vec2& centre, double radius, double width, Rgba8 colour);

  /// Room for `triangles` more triangles without reallocating.
  void reserve(std::size_t triangles) {
    xy_.reserve(xy_.size() + 6 * triangles);
    rgba_.reserve(rgba_.size() + 12 * triangles);
  }
  std::size_t vertex_count() const { return rgba_.size() / 4; }
  const std::vector<float>& xy() const { return xy_; }
  const std::vector<std::uint8_t>& rgba() const { return rgba_; }

 private:
  int circle_segments(double radius) const;
  void vertex(const Vec2& p, Rgba8 c);

  std::vector<float> xy_;
  std::vector<std::uint8_t> rgba_;
};

/// Draws the scene on a `supersample`-times larger canvas cleared to `background` and
/// box-filters it down to width x height. Serialised on one process-wide OSMesa context.
/// @throws std::runtime_error  if OSMesa cannot create a context or bind the canvas.
Image rasterize(const Scene& scene, int width, int height, int supersample, Rgb background);

}  // namespace hovcov::render::detail
