// SPDX-License-Identifier: GPL-3.0-or-later
#include "hovcov/quadrature/raster_row_sums.hpp"

#include <algorithm>
#include <array>
#include <span>
#include <cmath>
#include <limits>

#include "hovcov/quadrature/raster_clipping.hpp"

namespace hovcov {
namespace {

// Smallest and largest x of the strip's vertices lying on y = edge (clipping puts them there
// exactly); lo > hi when there is none.
std::pair<double, double> x_span_on(const Points& strip, double edge) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Vec2& v : strip)
    if (v.y() == edge) {
      lo = std::min(lo, v.x());
      hi = std::max(hi, v.x());
    }
  return {lo, hi};
}

// Adds phi times the moments, about o, of pixels [c0, c1) of `row` (whole pixels) from the sums.
void add_run(const RasterGrid& grid, const RasterRowSums& sums, int row, int c0, int c1,
             const Vec2& o, PolygonMoments& m) {
  const std::size_t base = static_cast<std::size_t>(row) * static_cast<std::size_t>(sums.width + 1);
  const double t0 = sums.s0[base + c1] - sums.s0[base + c0];
  if (t0 == 0) return;
  const double t1 = sums.s1[base + c1] - sums.s1[base + c0];
  const double t2 = sums.s2[base + c1] - sums.s2[base + c0];
  const double x0 = grid.lower.x(), w = (grid.upper.x() - x0) / grid.width;
  const double top = grid.y_edge(row), bottom = grid.y_edge(row + 1);
  const double h = top - bottom, area = w * h;
  // Pixel centre x = a + j w about o, j = col - width/2; the row's centre y' = b.
  const double a = x0 + (grid.width / 2 + 0.5) * w - o.x();
  const double b = 0.5 * (top + bottom) - o.y();
  const double sx = a * t0 + w * t1;  // sum phi x'_centre
  m.area += area * t0;
  m.first += area * Vec2(sx, b * t0);
  m.xx += area * (a * a * t0 + 2.0 * a * w * t1 + w * w * t2 + w * w / 12.0 * t0);
  m.yy += area * (b * b + h * h / 12.0) * t0;
  m.xy += area * b * sx;
}

// A convex polygon in a fixed buffer: a strip of an m-gon has at most m + 2 corners, a pixel
// piece of it m + 4, so pixel clipping allocates nothing.
struct SmallPolygon {
  static constexpr std::size_t capacity = 64;
  std::array<Vec2, capacity> v;
  std::size_t n = 0;
  // What clip_convex and merge_repeats use (vertices past the capacity are dropped).
  std::size_t size() const { return n; }
  const Vec2& operator[](std::size_t i) const { return v[i]; }
  void clear() { n = 0; }
  void push_back(const Vec2& p) {
    if (n < capacity) v[n++] = p;
  }
  void pop_back() { --n; }
};

// out = the part of `in` with coordinate[axis] <= value (keep_below) or >= value, by
// clip_axis_halfplane (a created vertex gets `value` exactly).
void clip_small(const SmallPolygon& in, int axis, double value, bool keep_below, SmallPolygon& out) {
  clip_axis_halfplane(in, axis, value, keep_below, out);
}

// Adds the exact moments about o of pixel (row, col) ∩ strip.
void add_clipped(const RasterGrid& grid, const SmallPolygon& strip, int row, int col, const Vec2& o,
                 PolygonMoments& m, long& pieces) {
  const double phi = grid.at(row, col);
  if (phi == 0) return;
  SmallPolygon right, cell;
  clip_small(strip, 0, grid.x_edge(col), false, right);
  clip_small(right, 0, grid.x_edge(col + 1), true, cell);
  if (cell.n < 3) return;
  const PolygonMoments piece = polygon_moments(std::span<const Vec2>(cell.v.data(), cell.n), 0, o);
  if (!(piece.area > 0)) return;
  m += piece.scaled(phi);
  ++pieces;
}

// The column edge index nearest x (rounded up or down), clamped to [0, width] before the
// conversion (a cell may reach far beyond the grid).
int column_guess(const RasterGrid& g, double x, bool up) {
  const double t = (x - g.lower.x()) / (g.upper.x() - g.lower.x()) * g.width;
  const double c = std::clamp(up ? std::ceil(t) : std::floor(t), 0.0, static_cast<double>(g.width));
  return std::isnan(c) ? 0 : static_cast<int>(c);
}

// First column whose left edge is >= x, and last column whose right edge is <= x, in [0, width).
int first_col_from(const RasterGrid& g, double x) {
  int c = column_guess(g, x, true);
  while (c > 0 && g.x_edge(c - 1) >= x) --c;
  while (c < g.width && g.x_edge(c) < x) ++c;
  return c;
}
int end_col_to(const RasterGrid& g, double x) {  // one past the last column ending <= x
  int c = column_guess(g, x, false);
  while (c < g.width && g.x_edge(c + 1) <= x) ++c;
  while (c > 0 && g.x_edge(c) > x) --c;
  return c;
}

}  // namespace

RasterRowSums raster_row_sums(const RasterGrid& grid) {
  RasterRowSums s;
  s.width = grid.width;
  s.height = grid.height;
  const auto W = static_cast<std::size_t>(grid.width) + 1;
  const std::size_t size = W * static_cast<std::size_t>(std::max(grid.height, 0));
  s.s0.resize(size);
  s.s1.resize(size);
  s.s2.resize(size);
  for (int row = 0; row < grid.height; ++row) {
    const std::size_t base = static_cast<std::size_t>(row) * W;
    double a0 = 0, a1 = 0, a2 = 0;
    for (int col = 0; col <= grid.width; ++col) {
      s.s0[base + col] = a0;
      s.s1[base + col] = a1;
      s.s2[base + col] = a2;
      if (col == grid.width) break;
      const double phi = grid.at(row, col), j = col - grid.width / 2;
      a0 += phi;
      a1 += phi * j;
      a2 += phi * j * j;
    }
  }
  return s;
}

PolygonMoments raster_moments_about(const RasterGrid& grid, const RasterRowSums& sums,
                                    const Points& polygon, const Vec2& o, long* pieces) {
  PolygonMoments m;
  long count = 0;
  if (polygon.size() < 3 || grid.width <= 0 || grid.height <= 0) return m;
  Points ccw = polygon;
  if (detail::signed_area(ccw) < 0) std::reverse(ccw.begin(), ccw.end());
  Vec2 lo = ccw[0], hi = ccw[0];
  for (const auto& v : ccw) { lo = lo.cwiseMin(v); hi = hi.cwiseMax(v); }
  const auto [row0, row1] =
      detail::cell_range(grid.lower.y(), grid.upper.y(), grid.height, lo.y(), hi.y(), true);
  for (int row = row0; row <= row1; ++row) {
    const double top = grid.y_edge(row), bottom = grid.y_edge(row + 1);
    const Points strip_points =
        clip_axis_halfplane(clip_axis_halfplane(ccw, 1, top, true), 1, bottom, false);
    if (strip_points.size() < 3 || !(detail::signed_area(strip_points) > 0)) continue;
    if (strip_points.size() > SmallPolygon::capacity - 4) {  // a polygon of ~60 corners: clip all
      for_each_raster_piece(grid, strip_points, [&](int r, int col, const Points& cell) {
        if (r != row) return;
        const double phi = grid.at(r, col);
        if (phi == 0) return;
        m += polygon_moments(cell, 0, o).scaled(phi);
        ++count;
      });
      continue;
    }
    SmallPolygon strip;
    strip.n = strip_points.size();
    std::copy(strip_points.begin(), strip_points.end(), strip.v.begin());
    double sx0 = strip.v[0].x(), sx1 = strip.v[0].x();
    for (std::size_t i = 0; i < strip.n; ++i) { sx0 = std::min(sx0, strip.v[i].x()); sx1 = std::max(sx1, strip.v[i].x()); }
    const auto [col0, col1] =
        detail::cell_range(grid.lower.x(), grid.upper.x(), grid.width, sx0, sx1, false);
    if (col0 > col1) continue;
    // Whole pixels: columns [in0, in1) when the strip spans the row's full height.
    int in0 = col1 + 1, in1 = col1 + 1;
    if (lo.y() <= bottom && hi.y() >= top) {
      const auto [t_lo, t_hi] = x_span_on(strip_points, top);
      const auto [b_lo, b_hi] = x_span_on(strip_points, bottom);
      const double inner_lo = std::max(t_lo, b_lo), inner_hi = std::min(t_hi, b_hi);
      if (inner_lo < inner_hi) {
        in0 = std::max(first_col_from(grid, inner_lo), col0);
        in1 = std::min(end_col_to(grid, inner_hi), col1 + 1);
        if (in0 >= in1) in0 = in1 = col1 + 1;
      }
    }
    for (int col = col0; col < std::min(in0, col1 + 1); ++col) add_clipped(grid, strip, row, col, o, m, count);
    if (in0 < in1) {
      add_run(grid, sums, row, in0, in1, o, m);
      ++count;
    }
    for (int col = std::max(in1, col0); col <= col1; ++col) add_clipped(grid, strip, row, col, o, m, count);
  }
  if (pieces) *pieces += count;
  return m;
}

}  // namespace hovcov
