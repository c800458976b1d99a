// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Fan triangulation of a convex polygon from a point, for quadrature.
///
/// In: a convex polygon (\#m by 2, either orientation, m >= 3) and a fan point c.
/// Out: triangles (c, v_i, v_{i+1}), counter-clockwise, each with c first, i.e. at the collapsed
/// vertex of `TriangleRule`; triangles of (near) zero area are dropped (c on an edge or at a
/// vertex). If c is outside the polygon by more than `config::fan_point_inside_rel_tol` times
/// its diameter, the fan is taken from the vertex average instead (still a valid cover).
///
/// Thread-safety: pure functions; they may be called concurrently.
#include <array>
#include <vector>

#include "hovcov/geometry/vec2.hpp"

namespace hovcov {

/// A triangle (a, b, c); in a fan, a is the fan point.
using Triangle = std::array<Vec2, 3>;

/// @param[in] polygon    \#m by 2 convex outline, either orientation
/// @param[in] fan_point  the apex; pass a site lying in the polygon to tame its cone singularity
/// @returns the triangles (empty for a degenerate polygon)
std::vector<Triangle> fan_triangulation(const Points& polygon, const Vec2& fan_point);

/// True if `point` lies in the closed convex polygon, up to `config::fan_point_inside_rel_tol`
/// times the diameter.
bool convex_polygon_contains(const Points& polygon, const Vec2& point);

}  // namespace hovcov
