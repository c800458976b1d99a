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
/// (with alpha blending if some colour is translucent). Lines are tessellated here, not drawn
/// by OpenGL's line mode, so wide lines look the same on every driver. Discs and rings are
/// "rounds": one square (two triangles) each, whose fragments outside the annulus a fragment
/// shader discards: an exact circle at the cost of two triangles, where a polygon of the same
/// accuracy takes a dozen and more (llvmpipe's cost is mostly per triangle).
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
  /// The points within `radius` of `centre`.
  void disc(const Vec2& centre, double radius, Rgba8 colour);
  /// The points within width/2 of the circle of `radius` about `centre`.
  void ring(const Vec2& centre, double radius, double width, Rgba8 colour);

  /// Room for `triangles` more triangles without reallocating.
  void reserve(std::size_t triangles) {
    xy_.reserve(xy_.size() + 6 * triangles);
    rgba_.reserve(rgba_.size() + 12 * triangles);
    round_.reserve(round_.size() + 9 * triangles);
  }
  /// Consecutive vertices drawn alike: plain triangles, or rounds (through the round shader).
  struct Run {
    bool round = false;
    std::size_t first = 0, count = 0;  ///< vertices
  };
  const std::vector<Run>& runs() const { return runs_; }
  std::size_t vertex_count() const { return rgba_.size() / 4; }
  /// Whether some vertex has alpha < 255; if none has, the scene is drawn without blending.
  bool translucent() const { return translucent_; }
  /// Whether some triangle has vertices of different colours (Gouraud shading); if none has,
  /// the scene is drawn with flat shading.
  bool shaded() const { return shaded_; }
  /// Per vertex: x, y (pixels).
  const std::vector<float>& xy() const { return xy_; }
  /// Per vertex: r, g, b, a.
  const std::vector<std::uint8_t>& rgba() const { return rgba_; }
  /// Per vertex, for rounds: u, v (the offset from the centre over the outer radius) and the
  /// squared ratio of inner to outer radius; fragments with u^2 + v^2 outside [that, 1] are
  /// discarded. Zeros for plain triangles.
  const std::vector<float>& round() const { return round_; }

 private:
  void vertex(const Vec2& p, Rgba8 c, bool round, float u = 0, float v = 0, float inner2 = 0);
  void round_shape(const Vec2& centre, double outer, double inner, Rgba8 colour);

  std::vector<float> xy_;
  std::vector<std::uint8_t> rgba_;
  std::vector<float> round_;
  std::vector<Run> runs_;
  bool translucent_ = false;
  bool shaded_ = false;
};

/// Draws the scene on a `supersample`-times larger canvas cleared to `clear` and box-filters it
/// down to width x height. Serialised on one process-wide OSMesa context, created on first use.
/// @throws std::runtime_error  if OSMesa cannot create a context or bind the canvas.
Image rasterize(const Scene& scene, int width, int height, int supersample, Rgb clear);

}  // namespace hovcov::render::detail
