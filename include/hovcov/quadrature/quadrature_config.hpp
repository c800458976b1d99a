// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Tolerances and defaults of the quadrature module (kept beside the module, in the same
/// `hovcov::config` namespace as hovcov/config.hpp, so that no literal hides in an algorithm).
namespace hovcov::config {

/// Highest polynomial degree for which `triangle_rule(degree)` exists.
inline constexpr int max_triangle_rule_degree = 39;

/// A fan point counts as inside a convex polygon when no edge has it further outside than this
/// fraction of the polygon's diameter; farther out, the fan is taken from the vertex average.
inline constexpr double fan_point_inside_rel_tol = 1e-12;

/// Fan triangles whose area is below this fraction of the polygon's area are dropped (the fan
/// point lies on that edge).
inline constexpr double fan_triangle_min_rel_area = 1e-14;

/// `distance_moments` takes a polygon farther from the point than this many diameters from its
/// centroid: there the edge terms cancel by about this ratio (~1e-15 x ratio relative), while
/// the centroid's relative error is below the ratio's inverse squared; both <= ~2e-10 here.
inline constexpr double distance_moments_far_ratio = 1e5;

/// Defaults of the adaptive integrator (`AdaptiveOptions`).
inline constexpr double adaptive_default_rel_tol = 1e-10;
inline constexpr int adaptive_default_low_degree = 7;         ///< the error estimate's rule
inline constexpr int adaptive_default_high_degree = 11;       ///< the rule whose result is kept
inline constexpr int adaptive_default_max_triangles = 20000;  ///< work cap per integration

}  // namespace hovcov::config
