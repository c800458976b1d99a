// SPDX-License-Identifier: GPL-3.0-or-later
#include "hovcov/quadrature/polygon_moments.hpp"

namespace hovcov {

PolygonMoments polygon_moments(const Points& polygon) {
  return polygon_moments(polygon, 0, Vec2::Zero());
}

PolygonMoments polygon_moments(const Points& polygon, std::size_t first, const Vec2& shift) {
  return polygon_moments(std::span<const Vec2>(polygon.data(), polygon.size()), first, shift);
}

PolygonMoments polygon_moments(std::span<const Vec2> polygon, std::size_t first, const Vec2& shift) {
  PolygonMoments m;
  const std::size_t n = polygon.size();
  if (n < 3) return m;
  // Vertex i of the rotated, shifted outline (v - 0 == v bit for bit, so shift 0 is the plain form).
  auto vertex = [&](std::size_t i) -> Vec2 { return polygon[(first + i) % n] - shift; };
  // Shoelace sums for the polygon translated by -o, with c_i = x_i y_{i+1} - x_{i+1} y_i:
  //   A = 1/2 sum c_i, Ix = 1/6 sum (x_i + x_{i+1}) c_i, Ixx = 1/12 sum (x_i^2 + x_i x_{i+1} + x_{i+1}^2) c_i,
  //   Ixy = 1/24 sum (x_i y_{i+1} + 2 x_i y_i + 2 x_{i+1} y_{i+1} + x_{i+1} y_i) c_i.
  const Vec2 o = vertex(0);
  double a = 0, fx = 0, fy = 0, xx = 0, xy = 0, yy = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 p = vertex(i) - o, q = vertex(i + 1) - o;
    const double c = p.x() * q.y() - q.x() * p.y();
    a += c;
    fx += (p.x() + q.x()) * c;
    fy += (p.y() + q.y()) * c;
    xx += (p.x() * p.x() + p.x() * q.x() + q.x() * q.x()) * c;
    yy += (p.y() * p.y() + p.y() * q.y() + q.y() * q.y()) * c;
    xy += (p.x() * q.y() + 2.0 * p.x() * p.y() + 2.0 * q.x() * q.y() + q.x() * p.y()) * c;
  }
  const double sign = a < 0 ? -1.0 : 1.0;
  a *= sign / 2.0; fx *= sign / 6.0; fy *= sign / 6.0;
  xx *= sign / 12.0; yy *= sign / 12.0; xy *= sign / 24.0;
  // Shift back: x = x' + o_x.
  m.area = a;
  m.first = Vec2(fx + o.x() * a, fy + o.y() * a);
  m.xx = xx + 2.0 * o.x() * fx + o.x() * o.x() * a;
  m.yy = yy + 2.0 * o.y() * fy + o.y() * o.y() * a;
  m.xy = xy + o.x() * fy + o.y() * fx + o.x() * o.y() * a;
  return m;
}

}  // namespace hovcov
