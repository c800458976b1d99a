// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Signed fan of a convex polygon from any point (the site-centred integration of distance
/// terms).
///
/// In: a convex polygon (\#m by 2, either orientation, m >= 3) and an apex p anywhere (inside,
/// on an edge, at a corner, or outside).
/// Out: the triangles (p, v_i, v_{i+1}) over the counter-clockwise outline, each with its signed
/// area (positive where the edge is seen counter-clockwise from p). For every integrable g,
///   integral over the polygon of g = sum_i sign_i * integral over triangle i of g,
/// since the triangles' signed indicator functions add up to the polygon's (the winding number
/// of its outline about q). With p inside every sign is +1 and this is the ordinary fan;
/// triangles of (near) zero area (p on an edge's line) are dropped, their integral being 0.
///
/// Why: a term singular at p only, as |q - p| and (p - q)/|q - p| (the distance costs), is
/// smooth in the collapsed (Duffy) coordinates of a triangle with apex p: q = p + s w(v),
/// w(v) = (1-v)(v_i - p) + v (v_{i+1} - p), whose Jacobian |w x w'| s cancels the 1/r of the unit
/// vector; along each ray s the term is s |w| or -w/|w|, constant in s. A term of another site
/// is fanned from that site, so each integrand is smooth in its own coordinates.
///
/// Thread-safety: a pure function; it may be called concurrently.
#include <vector>

#include "hovcov/geometry/vec2.hpp"
#include "hovcov/quadrature/fan_triangulation.hpp"

namespace hovcov {

/// A fan triangle (apex first) and its signed area.
struct SignedTriangle {
  Triangle t;              ///< (p, v_i, v_{i+1})
  double signed_area = 0;  ///< 1/2 (v_i - p) x (v_{i+1} - p)
};

/// @param[in] polygon  \#m by 2 convex outline, either orientation
/// @param[in] apex     the fan's apex, anywhere
/// @returns the signed triangles (empty for a degenerate polygon); see the file comment
std::vector<SignedTriangle> site_fan(const Points& polygon, const Vec2& apex);

}  // namespace hovcov
