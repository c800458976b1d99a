// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Raster moments at the cost of a polygon's boundary: per-row prefix sums of the pixels'
/// moments for the pixels a convex polygon covers whole, exact clipping for the pixels its
/// boundary crosses.
///
/// In: a `RasterGrid`, its `RasterRowSums` (built once per grid: for every row, the prefix sums
/// over the columns of phi, phi j and phi j^2, j = col - width/2), a convex polygon (\#m by 2,
/// either orientation) and a point o. Out: the integrals of phi times 1, x', y', x'^2, x'y',
/// y'^2 over the polygon, x' = x - o.x, y' = y - o.y (the `PolygonMoments` of the shifted
/// polygon), for the piecewise-constant phi of the grid (0 outside its bounds).
/// Method: the polygon is cut into its row strips (two axis clips, as `for_each_raster_piece`).
/// A pixel lies inside a convex polygon when its row strip spans the whole pixel row and its
/// columns lie between the larger of the strip's left ends on the row's two edges and the
/// smaller of its right ends (a convex outline's left side is convex in y, its right side
/// concave, so the extremes are at the row's edges). Those runs are summed from the prefix sums
/// (the pixel rectangle's moments about o in closed form); the few pixels on either side of a
/// run are clipped exactly. Work: O(rows the polygon spans + pixels its boundary crosses)
/// instead of O(pixels it covers). Results equal those of `raster_moments` (pixel by pixel) up
/// to rounding: the prefix differences cancel ~log10((width / run)^2) digits, ~1e-13 relative at
/// 1024 columns (tests compare at 1e-11).
/// Thread-safety: pure functions over immutable inputs.
#include <vector>

#include "hovcov/density/raster_grid.hpp"
#include "hovcov/geometry/vec2.hpp"
#include "hovcov/quadrature/polygon_moments.hpp"

namespace hovcov {

/// Per-row prefix sums of a grid's pixel values (see the file comment).
struct RasterRowSums {
  int width = 0, height = 0;
  /// (width + 1) entries per row: s0[row (width+1) + c] = sum over col < c of phi(row, col);
  /// s1, s2 the same of phi j and phi j^2, j = col - width / 2.
  std::vector<double> s0, s1, s2;
};

/// The prefix sums of `grid` (3 (width+1) height doubles).
RasterRowSums raster_row_sums(const RasterGrid& grid);

/// Moments of phi over `polygon` about `o` (see the file comment).
/// @param[in] grid     the pixels
/// @param[in] sums     raster_row_sums(grid)
/// @param[in] polygon  \#m by 2 convex outline, either orientation
/// @param[in] o        the moments are taken about it
/// @param[out] pieces  if not null, incremented by the pixels clipped exactly plus the runs
PolygonMoments raster_moments_about(const RasterGrid& grid, const RasterRowSums& sums,
                                    const Points& polygon, const Vec2& o, long* pieces = nullptr);

}  // namespace hovcov
