// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Region: the area Q to cover when it need not be convex: an outer simple polygon and any
/// number of holes (obstacles), validated exactly once.
///
/// In: the outer ring (m >= 3 corners, either orientation) and the hole rings (each >= 3
/// corners, either orientation). Out: the cleaned rings (outer counter-clockwise, holes
/// clockwise; no closing repeat, no repeated or collinear consecutive corners), |Q|, its
/// centroid, an exact point-in-Q test, and the convex hull of the outer ring, in which the
/// order-k diagram is built before it is cut to Q (docs/construction.md, "Regions with holes").
///
/// Validation is exact (CGAL's exact predicates on the given doubles). `InvalidInput` names the
/// ring ("outer boundary" or "hole h", h 0-based as given) and the corner (its index as given):
/// fewer than 3 distinct corners, a NaN or infinite coordinate, a ring that is not simple (two
/// edges that cross or touch, a spike that folds back on itself), a hole not strictly inside
/// the outer boundary (touching it is an error), two holes that touch, cross or nest.
///
/// Thread-safety: immutable after construction; const calls may run concurrently.
#include <string>
#include <vector>

#include "hovcov/error.hpp"
#include "hovcov/geometry/convex_polygon.hpp"
#include "hovcov/geometry/vec2.hpp"

namespace hovcov {

/// Region's error: InvalidInput with the place, for callers that point into their own input
/// (the scenario loader names the YAML line of the ring or vertex).
class InvalidRegion : public InvalidInput {
 public:
  InvalidRegion(const std::string& message, int ring, int vertex)
      : InvalidInput(message), ring_(ring), vertex_(vertex) {}
  /// -1: the outer boundary; h >= 0: hole h (as given)
  int ring() const { return ring_; }
  /// the vertex's index as given in its ring, or -1 when the error is about the whole ring
  int vertex() const { return vertex_; }

 private:
  int ring_, vertex_;
};

/// A simple polygon with holes (see the file comment).
class Region {
 public:
  /// @param[in] outer  the outer ring, m by 2, either orientation, m >= 3
  /// @param[in] holes  the obstacles, each a ring of >= 3 corners, either orientation
  /// @throws InvalidInput  as described in the file comment
  explicit Region(const Points& outer, const std::vector<Points>& holes = {});
  /// The convex region as a Region (no validation needed: a ConvexPolygon is valid).
  explicit Region(const ConvexPolygon& convex);

  /// Counter-clockwise corners of the outer ring, without a closing repeat.
  const Points& outer() const { return outer_; }
  /// The holes' rings, clockwise, without closing repeats (as plain rings: e.g. to draw them).
  const std::vector<Points>& holes() const { return holes_; }
  /// True when Q is convex and has no hole: the diagram is then built in Q itself, exactly as
  /// for a ConvexPolygon.
  bool is_convex() const { return convex_; }
  /// The convex hull of the outer ring (= Q when is_convex()).
  const ConvexPolygon& hull() const { return hull_; }
  /// |Q| = |outer| - sum of |hole|, > 0.
  double area() const { return area_; }
  /// Centroid of the uniform density on Q.
  const Vec2& centroid() const { return centroid_; }
  /// True if q lies in the closed region (exact predicate on the doubles): inside or on the
  /// outer ring, and not strictly inside a hole.
  bool contains(const Vec2& q) const;

 private:
  Points outer_;
  std::vector<Points> holes_;
  ConvexPolygon hull_;
  bool convex_ = false;
  double area_ = 0.0;
  Vec2 centroid_ = Vec2::Zero();
};

/// The point of the closed region nearest to q (q itself when Q contains it): the nearest point
/// of Q's boundary otherwise (Euclidean; ties: the first ring, then the first edge, outer ring
/// first). No exceptions; pure function.
Vec2 nearest_point_in(const Region& region, const Vec2& q);

}  // namespace hovcov
