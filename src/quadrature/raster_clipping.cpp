// SPDX-License-Identifier: GPL-3.0-or-later
#include "hovcov/quadrature/raster_clipping.hpp"

#include <algorithm>
#include <cmath>

namespace hovcov {
namespace detail {

double signed_area(const Points& p) {
  double s = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec2 a = p[i] - p[0], b = p[(i + 1) % p.size()] - p[0];
    s += a.x() * b.y() - a.y() * b.x();
  }
  return 0.5 * s;
}

// Index range [first, last] of the cells of `count` equal cells on [lo, hi] (cell 0 at lo when
// !flipped, at hi when flipped) that meet [a, b]; empty (first > last) if none.
std::pair<int, int> cell_range(double lo, double hi, int count, double a, double b, bool flipped) {
  const double size = (hi - lo) / count;
  double u = flipped ? (hi - b) / size : (a - lo) / size;
  double v = flipped ? (hi - a) / size : (b - lo) / size;
  if (v < 0 || u > count) return {1, 0};
  // Clamped as doubles before the conversion: a polygon may reach far beyond the grid.
  const double top = count - 1;
  const int first = static_cast<int>(std::clamp(std::floor(u) - 1, 0.0, top));
  const int last = static_cast<int>(std::clamp(std::floor(v) + 1, 0.0, top));
  return {first, last};  // one cell of slack each side; empty pieces are skipped by area
}

}  // namespace detail

using detail::cell_range;
using detail::signed_area;

Points clip_axis_halfplane(const Points& polygon, int axis, double value, bool keep_below) {
  Points out;
  out.reserve(polygon.size() + 2);
  clip_axis_halfplane(polygon, axis, value, keep_below, out);
  return out;
}

void for_each_raster_piece(const RasterGrid& grid, const Points& polygon,
                           const std::function<void(int, int, const Points&)>& piece) {
  if (polygon.size() < 3 || grid.width <= 0 || grid.height <= 0) return;
  Points ccw = polygon;
  if (signed_area(ccw) < 0) std::reverse(ccw.begin(), ccw.end());
  Vec2 lo = ccw[0], hi = ccw[0];
  for (const auto& v : ccw) { lo = lo.cwiseMin(v); hi = hi.cwiseMax(v); }
  const auto [row0, row1] =
      cell_range(grid.lower.y(), grid.upper.y(), grid.height, lo.y(), hi.y(), true);
  for (int row = row0; row <= row1; ++row) {
    const Points strip = clip_axis_halfplane(
        clip_axis_halfplane(ccw, 1, grid.y_edge(row), true), 1, grid.y_edge(row + 1), false);
    if (strip.size() < 3 || !(signed_area(strip) > 0)) continue;
    double sx0 = strip[0].x(), sx1 = strip[0].x();
    for (const auto& v : strip) { sx0 = std::min(sx0, v.x()); sx1 = std::max(sx1, v.x()); }
    const auto [col0, col1] =
        cell_range(grid.lower.x(), grid.upper.x(), grid.width, sx0, sx1, false);
    for (int col = col0; col <= col1; ++col) {
      const Points cell = clip_axis_halfplane(
          clip_axis_halfplane(strip, 0, grid.x_edge(col), false), 0, grid.x_edge(col + 1), true);
      if (cell.size() >= 3 && signed_area(cell) > 0) piece(row, col, cell);
    }
  }
}

PolygonMoments raster_moments(const RasterGrid& grid, const Points& polygon) {
  PolygonMoments total;
  for_each_raster_piece(grid, polygon, [&](int row, int col, const Points& cell) {
    const double phi = grid.at(row, col);
    if (phi != 0) total += polygon_moments(cell).scaled(phi);
  });
  return total;
}

}  // namespace hovcov
