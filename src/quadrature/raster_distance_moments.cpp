// SPDX-License-Identifier: GPL-3.0-or-later
#include "hovcov/quadrature/raster_distance_moments.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "distance_edge_term.hpp"
#include "hovcov/quadrature/raster_clipping.hpp"

namespace hovcov {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Polylines one after the other, a weight per segment: point i -> i + 1 has weight w[i], NaN
// between two polylines (no segment).
struct Polyline {
  Points points;
  std::vector<double> w;
  std::vector<double> scratch;
  void end_line() { w.push_back(std::numeric_limits<double>::quiet_NaN()); }
};

// The grid's lines: x_edge(j), j = 0..width, y_edge(i), i = 0..height (decreasing).
struct Lines {
  const RasterGrid& g;
  double dx, dy;
  int col_of(double x) const { return std::clamp(static_cast<int>(std::floor((x - g.lower.x()) / dx)), 0, g.width - 1); }
  int row_of(double y) const { return std::clamp(static_cast<int>(std::floor((g.upper.y() - y) / dy)), 0, g.height - 1); }
  // The pixel of a boundary part a -> b around `mid`. On a grid line the polygon's inside is on
  // its left: going up the column left of the line, going down the one right of it (and going
  // right the row above, left the row below).
  int col_of_left(const Vec2& a, const Vec2& b, const Vec2& mid) const {
    if (a.x() == b.x()) {
      const int j = static_cast<int>(std::lround((a.x() - g.lower.x()) / dx));
      if (j >= 0 && j <= g.width && g.x_edge(j) == a.x()) return std::clamp(b.y() > a.y() ? j - 1 : j, 0, g.width - 1);
    }
    return col_of(mid.x());
  }
  int row_of_left(const Vec2& a, const Vec2& b, const Vec2& mid) const {
    if (a.y() == b.y()) {
      const int i = static_cast<int>(std::lround((g.upper.y() - a.y()) / dy));
      if (i >= 0 && i <= g.height && g.y_edge(i) == a.y()) return std::clamp(b.x() > a.x() ? i - 1 : i, 0, g.height - 1);
    }
    return row_of(mid.y());
  }
  // Lines strictly between lo and hi: [first, last] of x_edge (cols) or y_edge (rows).
  void x_between(double lo, double hi, int& first, int& last) const {
    first = std::max(1, col_of(lo));
    last = std::min(g.width - 1, col_of(hi) + 1);
    while (first <= last && !(g.x_edge(first) > lo)) ++first;
    while (last >= first && !(g.x_edge(last) < hi)) --last;
  }
  void y_between(double lo, double hi, int& first, int& last) const {  // rows: y decreasing
    first = std::max(1, row_of(hi));
    last = std::min(g.height - 1, row_of(lo) + 1);
    while (first <= last && !(g.y_edge(first) < hi)) ++first;
    while (last >= first && !(g.y_edge(last) > lo)) --last;
  }
};

// The boundary of the ccw polygon split at the grid lines, each part weighted by the value of
// the pixel on its left (the polygon's inside).
void boundary_parts(const Lines& L, const Points& poly, Polyline& out) {
  std::vector<double>& ts = out.scratch;
  const std::size_t m = poly.size();
  for (std::size_t i = 0; i < m; ++i) {
    const Vec2 a = poly[i], b = poly[(i + 1) % m];
    ts.assign({0.0});
    int f, l;
    L.x_between(std::min(a.x(), b.x()), std::max(a.x(), b.x()), f, l);
    for (int j = f; j <= l; ++j) ts.push_back((L.g.x_edge(j) - a.x()) / (b.x() - a.x()));
    L.y_between(std::min(a.y(), b.y()), std::max(a.y(), b.y()), f, l);
    for (int r = f; r <= l; ++r) ts.push_back((L.g.y_edge(r) - a.y()) / (b.y() - a.y()));
    std::sort(ts.begin(), ts.end());
    for (std::size_t k = 0; k < ts.size(); ++k) {
      const double t0 = ts[k], t1 = k + 1 < ts.size() ? ts[k + 1] : 1.0;
      out.points.push_back(k == 0 ? a : Vec2(a + t0 * (b - a)));
      const Vec2 mid = a + (0.5 * (t0 + t1)) * (b - a);
      out.w.push_back(L.g.at(L.row_of_left(a, b, mid), L.col_of_left(a, b, mid)));
    }
  }
  out.points.push_back(poly[0]);
}

// [lo, hi] of the convex polygon's section by the line coordinate[axis] = value (inside it).
void chord(const Points& poly, int axis, double value, double& lo, double& hi) {
  lo = kInf;
  hi = -kInf;
  const int other = 1 - axis;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2 a = poly[i], b = poly[(i + 1) % poly.size()];
    if ((a[axis] - value) * (b[axis] - value) > 0 || a[axis] == b[axis]) continue;
    const double c = a[other] + (value - a[axis]) / (b[axis] - a[axis]) * (b[other] - a[other]);
    lo = std::min(lo, c);
    hi = std::max(hi, c);
  }
}

// The grid segments inside the polygon, each weighted by the difference of its two pixels:
// vertical lines upwards with left - right, horizontal lines rightwards with above - below.
void interior_lines(const Lines& L, const Points& poly, const Vec2& lo, const Vec2& hi,
                    Polyline& p) {
  int f, l;
  L.x_between(lo.x(), hi.x(), f, l);
  for (int j = f; j <= l; ++j) {
    const double x = L.g.x_edge(j);
    double y0, y1;
    chord(poly, 0, x, y0, y1);
    if (!(y1 > y0)) continue;
    p.end_line();
    const std::size_t first = p.points.size();
    p.points.emplace_back(x, y0);
    int rf, rl;
    L.y_between(y0, y1, rf, rl);
    for (int r = rl; r >= rf; --r) p.points.emplace_back(x, L.g.y_edge(r));
    p.points.emplace_back(x, y1);
    for (std::size_t k = first; k + 1 < p.points.size(); ++k) {
      const int row = L.row_of(0.5 * (p.points[k].y() + p.points[k + 1].y()));
      p.w.push_back(L.g.at(row, j - 1) - L.g.at(row, j));
    }
  }
  L.y_between(lo.y(), hi.y(), f, l);
  for (int r = f; r <= l; ++r) {
    const double y = L.g.y_edge(r);
    double x0, x1;
    chord(poly, 1, y, x0, x1);
    if (!(x1 > x0)) continue;
    p.end_line();
    const std::size_t first = p.points.size();
    p.points.emplace_back(x0, y);
    int cf, cl;
    L.x_between(x0, x1, cf, cl);
    for (int c = cf; c <= cl; ++c) p.points.emplace_back(L.g.x_edge(c), y);
    p.points.emplace_back(x1, y);
    for (std::size_t k = first; k + 1 < p.points.size(); ++k) {
      const int col = L.col_of(0.5 * (p.points[k].x() + p.points[k + 1].x()));
      p.w.push_back(L.g.at(r - 1, col) - L.g.at(r, col));
    }
  }
}

}  // namespace

void raster_distance_moments(const RasterGrid& grid, const Points& polygon,
                             std::span<const Vec2> points, std::span<DistanceMoments> out) {
  for (auto& o : out) o = DistanceMoments{};
  if (grid.width < 1 || grid.height < 1) return;
  // Inside the grid's bounds (phi = 0 beyond), counter-clockwise.
  Points poly = polygon;
  for (int axis = 0; axis < 2 && poly.size() >= 3; ++axis) {
    double lo = kInf, hi = -kInf;
    for (const Vec2& v : poly) {
      lo = std::min(lo, v[axis]);
      hi = std::max(hi, v[axis]);
    }
    if (lo < grid.lower[axis]) poly = clip_axis_halfplane(poly, axis, grid.lower[axis], false);
    if (hi > grid.upper[axis] && poly.size() >= 3) poly = clip_axis_halfplane(poly, axis, grid.upper[axis], true);
  }
  if (poly.size() < 3) return;
  if (detail::signed_area(poly) < 0) std::reverse(poly.begin(), poly.end());
  const Lines L{grid, (grid.upper.x() - grid.lower.x()) / grid.width,
                (grid.upper.y() - grid.lower.y()) / grid.height};
  Vec2 lo = poly[0], hi = poly[0];
  for (const Vec2& v : poly) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  // One buffer per thread, reused (only its capacity outlives a call).
  thread_local Polyline lines;
  lines.points.clear();
  lines.w.clear();
  boundary_parts(L, poly, lines);
  interior_lines(L, poly, lo, hi, lines);
  for (std::size_t t = 0; t < points.size(); ++t) {
    double distance3 = 0;
    Vec2 towards = Vec2::Zero();
    Vec2 a = lines.points[0] - points[t];
    double ra = a.norm();
    for (std::size_t k = 0; k < lines.w.size(); ++k) {
      const Vec2 b = lines.points[k + 1] - points[t];
      const double rb = b.norm();
      const double w = lines.w[k];
      if (w != 0 && !std::isnan(w)) detail::add_distance_edge_term(a, ra, b, rb, w, distance3, towards);
      a = b;
      ra = rb;
    }
    out[t].distance = distance3 / 3.0;
    out[t].towards = towards;
  }
}

}  // namespace hovcov
