// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Exact pixel-by-pixel clipping of a convex polygon against a raster grid.
///
/// In: a convex polygon (\#m by 2, either orientation) and a `RasterGrid`.
/// Out: for every pixel that meets the polygon in positive area, the convex polygon
/// pixel ∩ polygon (counter-clockwise), handed to a callback with the pixel's row and column.
/// Clipping is Sutherland-Hodgman against the axis-aligned pixel edges; a vertex created on an
/// edge gets that edge's coordinate exactly, so neighbouring pieces share their boundary and the
/// pieces tile polygon ∩ bounds up to rounding of the intersections. Parts of the polygon
/// outside the grid's bounds produce no pieces.
///
/// `raster_moments` integrates phi = the pixel values times 1, x, y, x^2, xy, y^2 exactly
/// (polygon moments of each piece), which is all that uniform-per-pixel mass, centroid and the
/// `sum_sq` cost need.
///
/// Thread-safety: pure functions; they may be called concurrently (the callback runs on the
/// calling thread).
#include <functional>
#include <algorithm>
#include <optional>
#include <utility>

#include "hovcov/density/raster_grid.hpp"
#include "hovcov/geometry/clip_convex.hpp"
#include "hovcov/geometry/vec2.hpp"
#include "hovcov/quadrature/polygon_moments.hpp"

namespace hovcov {

/// Clips a convex polygon to the half-plane coordinate[axis] <= value (keep_below) or >= value.
/// @param[in] polygon     \#m by 2 convex outline, either orientation
/// @param[in] axis        0 for x, 1 for y
/// @param[in] value       the line coordinate[axis] = value
/// @param[in] keep_below  keep coordinate[axis] <= value (true) or >= value (false)
/// @return the clipped convex polygon (vertices on the line get `value` exactly), maybe empty
Points clip_axis_halfplane(const Points& polygon, int axis, double value, bool keep_below);

/// clip_axis_halfplane into `out`, for any polygon type clip_convex takes (fixed buffers too).
template <class Poly>
void clip_axis_halfplane(const Poly& polygon, int axis, double value, bool keep_below, Poly& out) {
  const auto side = [&](const Vec2& p) { return keep_below ? value - p[axis] : p[axis] - value; };
  // Exactly on the line (shared with the neighbouring piece), the other coordinate between the ends.
  const auto cross = [&](const Vec2& a, const Vec2& b, double, double) -> std::optional<Vec2> {
    const double t = (value - a[axis]) / (b[axis] - a[axis]);
    Vec2 x = a + t * (b - a);
    x[axis] = value;
    x[1 - axis] = std::clamp(x[1 - axis], std::min(a[1 - axis], b[1 - axis]), std::max(a[1 - axis], b[1 - axis]));
    return x;
  };
  clip_convex(polygon, side, out, cross);
  merge_repeats(out);
}

/// Calls `piece(row, col, polygon)` for every pixel meeting `polygon` in positive area, rows from
/// top to bottom, columns left to right.
void for_each_raster_piece(const RasterGrid& grid, const Points& polygon,
                           const std::function<void(int row, int col, const Points& piece)>& piece);

/// Sum over pixels of value(row, col) * moments(pixel ∩ polygon): exact integrals of phi, phi x,
/// phi y, phi x^2, phi xy, phi y^2 over the polygon for the piecewise-constant phi of `grid`.
PolygonMoments raster_moments(const RasterGrid& grid, const Points& polygon);

namespace detail {
/// Signed area of a polygon (positive counter-clockwise).
double signed_area(const Points& p);
/// Index range [first, last] of the `count` equal cells on [lo, hi] (cell 0 at lo, or at hi when
/// `flipped`) that meet [a, b], with one cell of slack each side; first > last if none.
std::pair<int, int> cell_range(double lo, double hi, int count, double a, double b, bool flipped);
}  // namespace detail

}  // namespace hovcov
