// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Exact distance integrals against a raster density, at the cost of the grid segments a
/// polygon covers instead of its pixel pieces.
///
/// In: a `RasterGrid`, a convex polygon (\#m by 2, either orientation), points p_t. Out: for
/// each p_t the sum over pixels of value(pixel) times `distance_moments(pixel ∩ polygon, p_t)`
/// (phi = 0 outside the grid's bounds): the integrals of phi |q - p_t| and of phi times the unit
/// vector from q to p_t.
/// Method: `distance_moments` is a sum of terms of the boundary segments of each piece; summed
/// over the pixel pieces with their values, a grid segment inside the polygon appears twice, in
/// opposite directions, once for each pixel beside it. So the sum is, exactly, the polygon's
/// boundary split at the grid lines (each part with its pixel's value) plus every grid segment
/// inside it with the difference of the values on its two sides: no clipping per pixel, one
/// square root per grid point and one logarithm per segment, shared by the pixels around them.
/// Results equal the pixel-by-pixel sums up to rounding (tests compare at 1e-12).
/// Thread-safety: a pure function.
#include <span>

#include "hovcov/density/raster_grid.hpp"
#include "hovcov/geometry/vec2.hpp"
#include "hovcov/quadrature/distance_moments.hpp"

namespace hovcov {

/// The raster-weighted distance integrals of `polygon` for every point of `points` (see the
/// file comment); out[t] for points[t], out.size() == points.size().
void raster_distance_moments(const RasterGrid& grid, const Points& polygon,
                             std::span<const Vec2> points, std::span<DistanceMoments> out);

}  // namespace hovcov
