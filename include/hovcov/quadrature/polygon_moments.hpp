// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Exact moments of a polygon of uniform density: area, first and second moments.
///
/// In: a simple polygon, \#m by 2 vertices in either orientation, no closing repeat (m >= 3;
/// fewer, or a degenerate outline, gives zero moments). Out: the integrals over the polygon of
/// 1, x, y, x^2, x y, y^2 (Green's theorem on the edges; the sums run about the first vertex
/// and are shifted back, which keeps them accurate far from the origin).
///
/// With these, the uniform-density quantities of coverage have closed forms: the mass is
/// `area`, the centroid `first / area`, and integral of |q - p|^2 = `polar_about(p)`.
///
/// Thread-safety: pure functions; they may be called concurrently.
#include <span>

#include "hovcov/geometry/vec2.hpp"

namespace hovcov {

/// Integrals of 1, x, y, x^2, xy, y^2 over a polygon (see the file comment).
struct PolygonMoments {
  double area = 0.0;           ///< integral of 1 (>= 0)
  Vec2 first = Vec2::Zero();   ///< (integral of x, integral of y)
  double xx = 0.0;  ///< integral of x^2
  double xy = 0.0;  ///< integral of x y
  double yy = 0.0;  ///< integral of y^2

  /// Centroid first/area; undefined (NaN) for zero area.
  Vec2 centroid() const { return first / area; }
  /// integral of |q - p|^2 dq.
  double polar_about(const Vec2& p) const {
    return xx + yy - 2.0 * p.dot(first) + p.squaredNorm() * area;
  }
  /// Adds the moments of a disjoint piece (moments are additive over a partition).
  PolygonMoments& operator+=(const PolygonMoments& o) {
    area += o.area; first += o.first; xx += o.xx; xy += o.xy; yy += o.yy;
    return *this;
  }
  /// Scales every moment (a constant density phi over the polygon).
  PolygonMoments scaled(double phi) const {
    PolygonMoments m = *this;
    m.area *= phi; m.first *= phi; m.xx *= phi; m.xy *= phi; m.yy *= phi;
    return m;
  }
};

/// @param[in] polygon  \#m by 2 vertices, either orientation.
/// @returns the moments; the sign is that of a counter-clockwise polygon whatever the input.
PolygonMoments polygon_moments(const Points& polygon);

/// The moments of the polygon translated by -shift, its vertices read cyclically from index
/// `first`: bit for bit polygon_moments of the rotated, shifted copy, without making the copy
/// (closed-form coverage cells call this once per cell in the hot loop).
/// @param[in] polygon  \#m by 2 vertices, either orientation
/// @param[in] first    index of the vertex the sums run about, 0 <= first < m (ignored for m < 3)
/// @param[in] shift    subtracted from every vertex
/// @returns the moments of {v - shift}; zero moments for m < 3
PolygonMoments polygon_moments(const Points& polygon, std::size_t first, const Vec2& shift);

/// The same over vertices held anywhere (a fixed buffer in the raster hot loop: no allocation).
PolygonMoments polygon_moments(std::span<const Vec2> polygon, std::size_t first, const Vec2& shift);

}  // namespace hovcov
