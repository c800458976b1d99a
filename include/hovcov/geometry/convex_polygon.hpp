// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// ConvexPolygon: the region Q, validated once and stored counter-clockwise.
///
/// Thread-safety: immutable after construction; const calls may run concurrently.
#include "hovcov/geometry/vec2.hpp"

namespace hovcov {

/// A convex polygon with positive area, vertices counter-clockwise, no repeated or collinear
/// consecutive vertices.
///
/// Construction validates exactly (CGAL's exact predicates on the given doubles) and throws
/// `InvalidInput` naming the offending vertex for: fewer than 3 distinct vertices, NaN or
/// infinite coordinates, a non-convex or self-intersecting outline, zero area. Either orientation
/// is accepted. Consecutive duplicate vertices (e.g. a repeated closing vertex) and vertices in
/// the middle of a straight edge are dropped; `vertices()` returns the cleaned outline.
class ConvexPolygon {
 public:
  /// @param[in] vertices  m by 2 outline (m corners), clockwise or counter-clockwise, m >= 3.
  /// @throws InvalidInput  as described above.
  explicit ConvexPolygon(const Points& vertices);

  /// Counter-clockwise corners, without a closing repeat.
  const Points& vertices() const { return vertices_; }
  /// Number of corners of the cleaned outline (>= 3).
  std::size_t size() const { return vertices_.size(); }
  /// Area |Q| (> 0), in squared units of the coordinates.
  double area() const { return area_; }
  /// Centroid of the uniform area density.
  const Vec2& centroid() const { return centroid_; }
  /// True if `q` lies in the closed polygon (exact predicate on the doubles).
  bool contains(const Vec2& q) const;

 private:
  Points vertices_;
  double area_ = 0.0;
  Vec2 centroid_ = Vec2::Zero();
};

/// The result of `polygon_area_centroid`.
struct AreaCentroid {
  double area;    ///< signed area (> 0 for a counter-clockwise polygon)
  Vec2 centroid;  ///< centroid of the uniform area density
};
/// Area and centroid of a simple polygon (shoelace, about the first vertex for accuracy).
/// @param[in] ccw  m by 2 corners, counter-clockwise, no closing repeat
/// @return {0, vertex average} for a degenerate polygon (fewer than 3 corners or zero area).
/// No validation and no exceptions; pure function.
AreaCentroid polygon_area_centroid(const Points& ccw);

/// Perimeter of a closed polygon (the edge from the last corner back to the first included).
/// @param[in] polygon  m by 2 corners, either orientation, no closing repeat; 0 for m < 2.
/// No validation and no exceptions; pure function.
double polygon_perimeter(const Points& polygon);

/// The largest |coordinate| of the points (0 for none): the scale that rounding to double is
/// relative to. No validation and no exceptions; pure function.
double largest_abs_coordinate(const Points& points);

}  // namespace hovcov
