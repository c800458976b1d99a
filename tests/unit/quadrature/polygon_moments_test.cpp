// SPDX-License-Identifier: GPL-3.0-or-later
#include "hovcov/quadrature/polygon_moments.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace hovcov {
namespace {

void expect_moments(const PolygonMoments& m, double area, Vec2 first, double xx, double xy,
                    double yy, double tol) {
  EXPECT_NEAR(m.area, area, tol);
  EXPECT_NEAR(m.first.x(), first.x(), tol);
  EXPECT_NEAR(m.first.y(), first.y(), tol);
  EXPECT_NEAR(m.xx, xx, tol);
  EXPECT_NEAR(m.xy, xy, tol);
  EXPECT_NEAR(m.yy, yy, tol);
}

TEST(PolygonMoments, UnitSquare) {
  const Points sq{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  expect_moments(polygon_moments(sq), 1.0, {0.5, 0.5}, 1.0 / 3, 0.25, 1.0 / 3, 1e-15);
  Points cw(sq.rbegin(), sq.rend());
  expect_moments(polygon_moments(cw), 1.0, {0.5, 0.5}, 1.0 / 3, 0.25, 1.0 / 3, 1e-15);
}

TEST(PolygonMoments, RightTriangle) {
  // integral over x,y >= 0, x + y <= 1 of x^a y^b = a! b! / (a+b+2)!
  const Points t{{0, 0}, {1, 0}, {0, 1}};
  expect_moments(polygon_moments(t), 0.5, {1.0 / 6, 1.0 / 6}, 1.0 / 12, 1.0 / 24, 1.0 / 12, 1e-15);
}

TEST(PolygonMoments, TranslatedSquare) {
  // x = x' + c: integral of x = 1/2 + c, of x^2 = 1/3 + c + c^2, of xy = (1/2 + cx)(1/2 + cy).
  for (const Vec2& c : {Vec2(2.5, -1.25), Vec2(1e6, 3e6)}) {
    Points sq{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    for (auto& v : sq) v += c;
    const double tol = 1e-15 * std::max(1.0, c.squaredNorm()) * 4;
    expect_moments(polygon_moments(sq), 1.0, {0.5 + c.x(), 0.5 + c.y()},
                   1.0 / 3 + c.x() + c.x() * c.x(), (0.5 + c.x()) * (0.5 + c.y()),
                   1.0 / 3 + c.y() + c.y() * c.y(), tol);
    // About its own centroid, the polar moment of the unit square is 1/6.
    EXPECT_NEAR(polygon_moments(sq).polar_about(c + Vec2(0.5, 0.5)), 1.0 / 6, 1e-15 * c.squaredNorm() * 8 + 1e-15);
  }
}

TEST(PolygonMoments, RotatedRectangle) {
  // Rectangle [-a,a] x [-b,b] rotated by theta about the origin, then shifted by s.
  const double a = 1.5, b = 0.5, th = 0.7, c = std::cos(th), s = std::sin(th);
  const Vec2 shift(0.3, -0.2);
  Points r;
  for (const Vec2& v : {Vec2(-a, -b), Vec2(a, -b), Vec2(a, b), Vec2(-a, b)})
    r.push_back(Vec2(c * v.x() - s * v.y(), s * v.x() + c * v.y()) + shift);
  const double A = 4 * a * b, Ixx = A * a * a / 3, Iyy = A * b * b / 3;
  // Centred moments: x^2 -> c^2 Ixx + s^2 Iyy, y^2 -> s^2 Ixx + c^2 Iyy, xy -> cs (Ixx - Iyy);
  // the shift adds A s_x^2 etc. (first moments about the centre vanish).
  const double xx = c * c * Ixx + s * s * Iyy + A * shift.x() * shift.x();
  const double yy = s * s * Ixx + c * c * Iyy + A * shift.y() * shift.y();
  const double xy = c * s * (Ixx - Iyy) + A * shift.x() * shift.y();
  expect_moments(polygon_moments(r), A, A * shift, xx, xy, yy, 1e-14);
}

TEST(PolygonMoments, RegularPolygonPolarMoment) {
  // Regular m-gon of circumradius R: area m R^2 sin(2pi/m)/2, polar moment about the centre
  // A R^2 (2 + cos(2pi/m)) / 6.
  const int m = 7;
  const double R = 2.0, t = 2 * std::numbers::pi / m;
  Points p;
  for (int i = 0; i < m; ++i) p.emplace_back(R * std::cos(i * t), R * std::sin(i * t));
  const auto mo = polygon_moments(p);
  const double A = m * R * R * std::sin(t) / 2;
  EXPECT_NEAR(mo.area, A, 1e-14);
  EXPECT_NEAR(mo.polar_about(Vec2::Zero()), A * R * R * (2 + std::cos(t)) / 6, 1e-13);
  EXPECT_NEAR(mo.centroid().norm(), 0.0, 1e-15);
}

TEST(PolygonMoments, DegenerateIsZero) {
  const auto m = polygon_moments({{0, 0}, {1, 1}});
  EXPECT_EQ(m.area, 0.0);
  EXPECT_EQ(polygon_moments({{0, 0}, {1, 1}, {2, 2}}).area, 0.0);
}

// The rotated, shifted form must be the moments of the rotated, shifted copy bit for bit (the
// coverage closed forms rely on it to be independent of where an outline starts), and the
// moments of the shifted polygon (checked against the translation formulas).
TEST(PolygonMoments, RotatedShiftedFormEqualsTheCopy) {
  const Points p{{0.31, 0.12}, {0.92, 0.27}, {0.81, 0.77}, {0.4, 0.95}, {0.07, 0.55}};
  const Vec2 shift(0.43, 0.51);
  for (std::size_t first = 0; first < p.size(); ++first) {
    Points copy(p);
    std::rotate(copy.begin(), copy.begin() + static_cast<std::ptrdiff_t>(first), copy.end());
    for (Vec2& v : copy) v -= shift;
    const PolygonMoments a = polygon_moments(copy), b = polygon_moments(p, first, shift);
    EXPECT_EQ(a.area, b.area) << first;
    EXPECT_EQ(a.first, b.first) << first;
    EXPECT_EQ(a.xx, b.xx) << first;
    EXPECT_EQ(a.xy, b.xy) << first;
    EXPECT_EQ(a.yy, b.yy) << first;
    // Translation: integral of (x - s)^2 = Ixx - 2 s_x Ix + s_x^2 A, etc.
    const PolygonMoments m = polygon_moments(p);
    EXPECT_NEAR(b.area, m.area, 1e-15);
    EXPECT_NEAR(b.first.x(), m.first.x() - shift.x() * m.area, 1e-15);
    EXPECT_NEAR(b.xx, m.xx - 2 * shift.x() * m.first.x() + shift.x() * shift.x() * m.area, 1e-15);
    EXPECT_NEAR(b.xy, m.xy - shift.x() * m.first.y() - shift.y() * m.first.x() +
                          shift.x() * shift.y() * m.area, 1e-15);
  }
  EXPECT_EQ(polygon_moments(p, 0, Vec2::Zero()).xy, polygon_moments(p).xy);
  EXPECT_EQ(polygon_moments({{0, 0}, {1, 1}}, 1, shift).area, 0.0);
}

}  // namespace
}  // namespace hovcov
