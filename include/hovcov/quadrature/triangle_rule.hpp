// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Gauss rules on a triangle, exact for polynomials up to a given total degree.
///
/// A rule is a list of barycentric nodes (lambda_0, lambda_1, lambda_2) and weights that sum to
/// 1; for a triangle (a, b, c)
///   integral over (a,b,c) of g  ~=  area(a,b,c) * sum_j w_j g(lambda_0j a + lambda_1j b + lambda_2j c),
/// exactly when g is a polynomial of total degree <= `degree`.
///
/// Construction: the collapsed (Stroud conical product, Duffy) Gauss rule. The square
/// (s, v) in [0,1]^2 maps onto the triangle by q = a + s ((1-v)(b-a) + v (c-a)), Jacobian
/// 2 area s; the radial coordinate s takes the n-point Gauss-Jacobi rule for weight s on [0,1],
/// v the n-point Gauss-Legendre rule, n = ceil((degree+1)/2), so n^2 nodes, all interior, all
/// weights positive. The nodes and weights come from the three-term recurrences (Golub-Welsch),
/// so there are no tables to mistype and every degree up to `config::max_triangle_rule_degree`
/// exists. Vertex a (lambda_0) is the collapsed vertex: a function with a cone singularity at
/// a, such as |q - a| or |q - a| * smooth, is smooth in (s, v), so fanning a polygon from a
/// site makes distance costs converge as if they were smooth.
///
/// Choice: compared with symmetric rules (Dunavant: 33 nodes at degree 12 against 49 here)
/// these cost more nodes per degree; they buy positive weights, any degree, and the cone
/// property above, which the distance costs need more.
///
/// Thread-safety: every function may be called concurrently (the rules are built once, on first
/// use, by a thread-safe static initialisation).
#include <cmath>
#include <type_traits>
#include <vector>

#include <Eigen/Core>

#include "hovcov/geometry/vec2.hpp"
#include "hovcov/quadrature/quadrature_config.hpp"

namespace hovcov {

/// A quadrature rule on a triangle (see the file comment).
struct TriangleRule {
  int degree = 0;                             ///< exact for total degree <= degree
  std::vector<Eigen::Vector3d> barycentric;   ///< \#m nodes, lambda_0 at the collapsed vertex
  std::vector<double> weights;                ///< \#m weights, positive, sum 1
  /// @return the number of nodes
  std::size_t size() const { return weights.size(); }
};

/// The collapsed Gauss rule exact to total degree `degree` (its `degree` member may be higher:
/// even degrees share the rule of the next odd one).
/// @param[in] degree  1 <= degree <= config::max_triangle_rule_degree
/// @returns a reference to a rule built once (thread-safe, lives for the program).
/// @throws InvalidInput for a degree out of range.
const TriangleRule& triangle_rule(int degree);

/// Gauss rule on [0,1] for the weight s^alpha (alpha = 0: Legendre, alpha = 1: the radial rule).
/// @param[in] n      number of nodes, >= 1
/// @param[in] alpha  exponent of the weight s^alpha, >= 0
/// @throws InvalidInput  for n < 1 or alpha < 0
/// @param[out] nodes, weights  \#n each; the weights sum to 1/(alpha+1).
void gauss_jacobi_01(int n, int alpha, std::vector<double>& nodes, std::vector<double>& weights);

/// Applies `rule` on the triangle (a, b, c) (either orientation; the area used is |area|).
/// `g(q)` returns a double or an Eigen vector; the result has the same type.
template <class G>
auto integrate_triangle(const TriangleRule& rule, const Vec2& a, const Vec2& b, const Vec2& c,
                        G&& g) {
  const double area = 0.5 * std::abs((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
  using Value = std::decay_t<decltype(g(a))>;
  const auto& L = rule.barycentric;
  Value sum = rule.weights[0] * g(Vec2(L[0][0] * a + L[0][1] * b + L[0][2] * c));
  for (std::size_t j = 1; j < rule.size(); ++j)
    sum += rule.weights[j] * g(Vec2(L[j][0] * a + L[j][1] * b + L[j][2] * c));
  return Value(area * sum);
}

}  // namespace hovcov
