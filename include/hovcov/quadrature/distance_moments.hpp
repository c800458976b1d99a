// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Exact integrals of the distance to a point over a polygon, and of its gradient.
///
/// In: a simple polygon (\#m by 2 vertices, either orientation, m >= 3; fewer or a degenerate
/// outline gives zeros) and a point p anywhere (inside, outside, on an edge or a vertex).
/// Out, with r = q - p:
///   distance = integral over the polygon of |r| dq
///   towards  = integral over the polygon of (p - q)/|p - q| dq   (= d distance / d p)
///
/// Method (the divergence and gradient theorems, edge by edge): div(r |r|) = 3 |r| and
/// grad_q |r| = r/|r|, so distance = 1/3 sum_e h_e I_e and towards = - sum_e n_e I_e, where n_e is
/// the outward unit normal of edge e, h_e = (a - p).n_e the signed distance of its line from p,
/// and I_e = integral along e of |r| = 1/2 [t rho + h^2 ln(t + rho)] between the edge's ends
/// (t the coordinate along the edge from the foot of p, rho = |r| at the end). ln(t + rho) is
/// taken as 2 ln|h| - ln(rho - t) for t < 0, so no cancellation; an edge on a line through p
/// (h = 0) has no log term. One sqrt per vertex, one or two logs per edge.
///
/// Accuracy: the edge terms are about R / diameter times the result (R = distance of p from the
/// polygon; they sum to it by cancellation), so the relative error is about 1e-15 R / diameter
/// (1e-14 for a pixel of a 64 x 64 raster seen from across the region). Beyond
/// R > config::distance_moments_far_ratio diameters the integrals are taken at the centroid
/// instead (|r_c| area and its unit vector times the area; relative error below
/// (diameter / R)^2), so no result is worse than about 2e-10 relative.
///
/// Thread-safety: pure functions; they may be called concurrently.
#include <span>

#include "hovcov/geometry/vec2.hpp"

namespace hovcov {

/// Integrals of |q - p| and of (p - q)/|p - q| over a polygon (see the file comment).
struct DistanceMoments {
  double distance = 0.0;          ///< integral of |q - p|
  Vec2 towards = Vec2::Zero();    ///< integral of the unit vector from q to p (0 at q = p)
};

/// @param[in] polygon  \#m by 2 vertices, either orientation
/// @param[in] p        the point
/// @returns the integrals; a clockwise polygon gives the same as its counter-clockwise copy
DistanceMoments distance_moments(std::span<const Vec2> polygon, const Vec2& p);

}  // namespace hovcov
