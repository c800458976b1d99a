// SPDX-License-Identifier: GPL-3.0-or-later
// Monomial exactness of every collapsed Gauss rule, against the exact integrals
//   over the reference triangle (0,0),(1,0),(0,1):  x^a y^b -> a! b! / (a+b+2)!
//   over any triangle: lambda_0^a lambda_1^b lambda_2^c -> 2 A a! b! c! / (a+b+c+2)!  (Dirichlet).
#include "hovcov/quadrature/triangle_rule.hpp"

#include <cmath>

#include <Eigen/LU>
#include <gtest/gtest.h>

#include "hovcov/error.hpp"

namespace hovcov {
namespace {

double factorial(int n) { return std::tgamma(n + 1.0); }

TEST(TriangleRule, WeightsPositiveSumOneNodesInside) {
  for (int d = 1; d <= config::max_triangle_rule_degree; ++d) {
    const TriangleRule& r = triangle_rule(d);
    EXPECT_GE(r.degree, d);
    double sum = 0;
    for (std::size_t j = 0; j < r.size(); ++j) {
      EXPECT_GT(r.weights[j], 0.0);
      sum += r.weights[j];
      for (int i = 0; i < 3; ++i) {
        EXPECT_GT(r.barycentric[j][i], 0.0);
        EXPECT_LT(r.barycentric[j][i], 1.0);
      }
      EXPECT_NEAR(r.barycentric[j].sum(), 1.0, 1e-15);
    }
    EXPECT_NEAR(sum, 1.0, 1e-14) << "degree " << d;
  }
}

TEST(TriangleRule, ExactForMonomialsOnReferenceTriangle) {
  const Vec2 a(0, 0), b(1, 0), c(0, 1);
  for (int d = 1; d <= config::max_triangle_rule_degree; ++d) {
    const TriangleRule& r = triangle_rule(d);
    for (int i = 0; i <= d; ++i)
      for (int j = 0; i + j <= d; ++j) {
        const double exact = factorial(i) * factorial(j) / factorial(i + j + 2);
        const double got = integrate_triangle(r, a, b, c, [&](const Vec2& q) {
          return std::pow(q.x(), i) * std::pow(q.y(), j);
        });
        EXPECT_NEAR(got, exact, 1e-13 * exact) << "degree " << d << " monomial x^" << i << " y^" << j;
      }
  }
}

TEST(TriangleRule, ExactForBarycentricMonomialsOnAnyTriangle) {
  // A skewed, clockwise triangle far from the origin: the rule must not care.
  const Vec2 a(3.0, -2.0), b(2.2, 1.7), c(5.1, 0.4);
  const double area = 0.5 * std::abs((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
  Eigen::Matrix3d T;
  T << a.x(), b.x(), c.x(), a.y(), b.y(), c.y(), 1, 1, 1;
  const Eigen::Matrix3d Tinv = T.inverse();
  for (int d : {1, 2, 3, 5, 8, 12, 13, 20}) {
    const TriangleRule& r = triangle_rule(d);
    for (int i = 0; i <= d; ++i)
      for (int j = 0; i + j <= d; ++j) {
        const int k = d - i - j;
        const double exact = 2 * area * factorial(i) * factorial(j) * factorial(k) / factorial(d + 2);
        const double got = integrate_triangle(r, a, b, c, [&](const Vec2& q) {
          const Eigen::Vector3d l = Tinv * Eigen::Vector3d(q.x(), q.y(), 1.0);
          return std::pow(l[0], i) * std::pow(l[1], j) * std::pow(l[2], k);
        });
        EXPECT_NEAR(got, exact, 1e-11 * exact) << "degree " << d << " (" << i << "," << j << "," << k << ")";
      }
  }
}

TEST(TriangleRule, NotExactOneDegreeHigher) {
  // Guards against every degree silently using one huge rule: an n-point Gauss rule in the
  // radial direction misses x^(2n) on the reference triangle.
  for (int d : {1, 3, 5, 11}) {
    const TriangleRule& r = triangle_rule(d);
    const int e = r.degree + 1;
    const double exact = factorial(e) / factorial(e + 2);
    const double got = integrate_triangle(r, Vec2(0, 0), Vec2(1, 0), Vec2(0, 1),
                                          [&](const Vec2& q) { return std::pow(q.x(), e); });
    EXPECT_GT(std::abs(got - exact), 1e-10 * exact) << "degree " << d;
  }
}

TEST(TriangleRule, VectorValuedIntegrand) {
  const auto v = integrate_triangle(triangle_rule(4), Vec2(0, 0), Vec2(2, 0), Vec2(0, 2),
                                    [](const Vec2& q) { return Eigen::Vector3d(1.0, q.x(), q.x() * q.y()); });
  EXPECT_NEAR(v[0], 2.0, 1e-14);
  EXPECT_NEAR(v[1], 4.0 / 3.0, 1e-14);  // area * centroid x = 2 * 2/3
  EXPECT_NEAR(v[2], 2.0 / 3.0, 1e-14);  // 2^4 * 1!1!/4! = 16/24
}

TEST(TriangleRule, DegreeOutOfRangeThrows) {
  EXPECT_THROW(triangle_rule(0), InvalidInput);
  EXPECT_THROW(triangle_rule(config::max_triangle_rule_degree + 1), InvalidInput);
}

TEST(GaussJacobi, LegendreAndRadialMoments) {
  std::vector<double> x, w;
  for (int alpha : {0, 1}) {
    for (int n = 1; n <= 12; ++n) {
      gauss_jacobi_01(n, alpha, x, w);
      for (int m = 0; m <= 2 * n - 1; ++m) {
        double s = 0;
        for (int i = 0; i < n; ++i) s += w[i] * std::pow(x[i], m);
        const double exact = 1.0 / (m + alpha + 1);  // integral of s^(m+alpha) over [0,1]
        EXPECT_NEAR(s, exact, 1e-14) << "alpha " << alpha << " n " << n << " m " << m;
      }
    }
  }
}

}  // namespace
}  // namespace hovcov
