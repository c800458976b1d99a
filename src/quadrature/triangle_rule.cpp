// SPDX-License-Identifier: GPL-3.0-or-later
#include "hovcov/quadrature/triangle_rule.hpp"

#include <array>
#include <cmath>
#include <string>

#include <Eigen/Eigenvalues>

#include "hovcov/error.hpp"

namespace hovcov {

// Golub-Welsch on the monic Jacobi recurrence for (1-x)^a (1+x)^b on [-1,1], a = 0, b = alpha,
// then x -> s = (1+x)/2, so that the weight (1+x)^alpha becomes (2s)^alpha.
void gauss_jacobi_01(int n, int alpha, std::vector<double>& nodes, std::vector<double>& weights) {
  if (n < 1) throw InvalidInput("gauss_jacobi_01: n = " + std::to_string(n) + " must be >= 1");
  if (alpha < 0) throw InvalidInput("gauss_jacobi_01: alpha = " + std::to_string(alpha) + " must be >= 0");
  const double a = 0.0, b = alpha, ab = a + b;
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    const double two_n = 2.0 * i + ab;
    J(i, i) = (i == 0 && ab == 0.0) ? 0.0
              : (i == 0) ? (b - a) / (ab + 2.0)
                         : (b * b - a * a) / (two_n * (two_n + 2.0));
    if (i + 1 < n) {
      const double m = i + 1.0, t = 2.0 * m + ab;
      const double beta = 4.0 * m * (m + a) * (m + b) * (m + ab) / (t * t * (t + 1.0) * (t - 1.0));
      J(i, i + 1) = J(i + 1, i) = std::sqrt(beta);
    }
  }
  // mu_0 = integral of (1+x)^alpha over [-1,1] = 2^(alpha+1) / (alpha+1).
  const double mu0 = std::pow(2.0, alpha + 1) / (alpha + 1.0);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(J);
  nodes.resize(n);
  weights.resize(n);
  // Integral over [0,1] of s^alpha g(s) = 2^-(alpha+1) * integral over [-1,1] of (1+x)^alpha g.
  const double scale = std::pow(2.0, -(alpha + 1));
  for (int i = 0; i < n; ++i) {
    nodes[i] = 0.5 * (1.0 + eig.eigenvalues()[i]);
    const double v0 = eig.eigenvectors()(0, i);
    weights[i] = scale * mu0 * v0 * v0;
  }
}

namespace {

TriangleRule make_collapsed_rule(int n) {
  std::vector<double> s, ws, v, wv;
  gauss_jacobi_01(n, 1, s, ws);  // radial, weight s (the Jacobian)
  gauss_jacobi_01(n, 0, v, wv);  // angular
  TriangleRule rule;
  rule.degree = 2 * n - 1;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      // q = a + s ((1-v)(b-a) + v (c-a)): lambda = (1-s, s(1-v), s v); weights sum 1/2 -> 1.
      rule.barycentric.emplace_back(1.0 - s[i], s[i] * (1.0 - v[j]), s[i] * v[j]);
      rule.weights.push_back(2.0 * ws[i] * wv[j]);
    }
  return rule;
}

}  // namespace

const TriangleRule& triangle_rule(int degree) {
  if (degree < 1 || degree > config::max_triangle_rule_degree)
    throw InvalidInput("triangle_rule: degree " + std::to_string(degree) + " is out of range 1.." +
                       std::to_string(config::max_triangle_rule_degree));
  static const auto rules = [] {
    std::array<TriangleRule, (config::max_triangle_rule_degree + 1) / 2 + 1> all;
    for (std::size_t n = 1; n < all.size(); ++n) all[n] = make_collapsed_rule(static_cast<int>(n));
    return all;
  }();
  return rules[static_cast<std::size_t>((degree + 2) / 2)];
}

}  // namespace hovcov
