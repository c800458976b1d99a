// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Adaptive integration over a convex polygon, fanned from a chosen point.
///
/// In: a convex polygon (\#m by 2, either orientation), a fan point, an integrand g(q) returning
/// a double or an Eigen column vector (all evaluations of one call the same size), options.
/// Out: the integral over the polygon, an error estimate, and counts.
///
/// Method (global adaptive, as QUADPACK): the polygon is fanned from the fan point
/// (`fan_triangulation`); each triangle is integrated with the collapsed Gauss rules of
/// `low_degree` and `high_degree`; |high - low| (max-norm over components) estimates the
/// triangle's error and the high result is kept. While the summed estimate exceeds
/// max(abs_tol, rel_tol * |total|) (max-norm), the triangle with the largest estimate is split
/// into four at its edge midpoints, the child at the parent's first vertex keeping it first, so
/// that a cone singularity at the fan point stays at the collapsed vertex of the one child
/// that touches it.
/// `max_triangles` bounds the work; if it is reached, `converged` is false and the best value so
/// far is returned (no exception).
///
/// The estimate is that of the low rule while the high result is returned, so the true error
/// is usually far below `error` (e.g. exp(x+y) on the unit square at rel_tol 1e-6: estimate
/// 1.5e-10, true error 6e-16). It is an estimate, not a bound: an integrand that the two
/// rules agree on by accident (e.g. a spike between all nodes) can fool it. Discontinuous
/// densities (rasters) should be split at the discontinuities first (`for_each_raster_piece`).
#include <algorithm>
#include <cmath>
#include <queue>
#include <string>
#include <type_traits>
#include <vector>

#include "hovcov/error.hpp"
#include "hovcov/quadrature/fan_triangulation.hpp"
#include "hovcov/quadrature/quadrature_config.hpp"
#include "hovcov/quadrature/triangle_rule.hpp"

namespace hovcov {

/// Options of `integrate_convex_polygon`.
struct AdaptiveOptions {
  double rel_tol = config::adaptive_default_rel_tol;  ///< requested relative accuracy
  double abs_tol = 0.0;                               ///< absolute floor (for integrals near 0)
  int low_degree = config::adaptive_default_low_degree;   ///< degree of the estimate's rule, >= 1
  int high_degree = config::adaptive_default_high_degree;  ///< must exceed low_degree's rule
  int max_triangles = config::adaptive_default_max_triangles;  ///< work cap, >= 1
};

/// The result of an adaptive integration.
template <class Value>
struct IntegrationResult {
  Value value{};           ///< the integral (the high-degree sums)
  double error = 0.0;      ///< estimated absolute error (max-norm over components)
  int triangles = 0;       ///< triangles in the final subdivision
  long evaluations = 0;    ///< integrand calls
  bool converged = false;  ///< error <= max(abs_tol, rel_tol * |value|)
};

namespace detail {
inline double max_abs(double v) { return std::abs(v); }
template <class Derived>
double max_abs(const Eigen::MatrixBase<Derived>& v) {
  return v.size() == 0 ? 0.0 : v.cwiseAbs().maxCoeff();
}
}  // namespace detail

/// Adaptive integration over the triangles of `start` (each with its singular vertex first).
/// @throws InvalidInput for bad options (degrees out of range or not increasing, negative tolerances).
template <class G>
auto integrate_triangles_adaptive(const std::vector<Triangle>& start, G&& g,
                                  const AdaptiveOptions& options = {}) {
  using Value = std::decay_t<decltype(g(std::declval<const Vec2&>()))>;
  const TriangleRule& low = triangle_rule(options.low_degree);
  const TriangleRule& high = triangle_rule(options.high_degree);
  if (high.degree <= low.degree)
    throw InvalidInput("adaptive integration: high_degree " + std::to_string(options.high_degree) +
                       " must give a rule of higher degree than low_degree " +
                       std::to_string(options.low_degree));
  if (!(options.rel_tol >= 0) || !(options.abs_tol >= 0) || options.max_triangles < 1)
    throw InvalidInput("adaptive integration: rel_tol and abs_tol must be >= 0 and max_triangles >= 1");
  IntegrationResult<Value> result;
  struct Piece {
    Triangle t;
    Value value;
    double error;
    bool operator<(const Piece& o) const { return error < o.error; }
  };
  auto evaluate = [&](const Triangle& t) {
    Value vh = integrate_triangle(high, t[0], t[1], t[2], g);
    Value vl = integrate_triangle(low, t[0], t[1], t[2], g);
    result.evaluations += static_cast<long>(low.size() + high.size());
    const double err = detail::max_abs(Value(vh - vl));
    return Piece{t, std::move(vh), err};
  };
  std::priority_queue<Piece> heap;
  for (const auto& t : start) heap.push(evaluate(t));
  if (heap.empty()) {
    if constexpr (std::is_arithmetic_v<Value>) result.value = 0.0;
    result.converged = true;
    return result;
  }
  auto totals = [&](Value& value, double& error) {
    // Rebuilds the sums from the pieces (a copy of the heap's storage), avoiding drift.
    auto copy = heap;
    value = copy.top().value;
    error = copy.top().error;
    copy.pop();
    while (!copy.empty()) {
      value += copy.top().value;
      error += copy.top().error;
      copy.pop();
    }
  };
  Value total;
  double error = 0;
  totals(total, error);
  auto target = [&] { return std::max(options.abs_tol, options.rel_tol * detail::max_abs(total)); };
  while (error > target() && static_cast<int>(heap.size()) + 3 <= options.max_triangles) {
    Piece worst = heap.top();
    heap.pop();
    total -= worst.value;
    error -= worst.error;
    const Vec2 a = worst.t[0], b = worst.t[1], c = worst.t[2];
    const Vec2 ab = 0.5 * (a + b), bc = 0.5 * (b + c), ca = 0.5 * (c + a);
    for (const Triangle& child : {Triangle{a, ab, ca}, Triangle{ab, b, bc}, Triangle{ca, bc, c},
                                  Triangle{bc, ca, ab}}) {
      Piece p = evaluate(child);
      total += p.value;
      error += p.error;
      heap.push(std::move(p));
    }
    error = std::max(error, 0.0);
  }
  totals(total, error);
  result.value = total;
  result.error = error;
  result.triangles = static_cast<int>(heap.size());
  result.converged = error <= target();
  return result;
}

/// Integral of g over the convex `polygon`, fanned from `fan_point` (see the file comment).
/// @param[in] polygon    \#m by 2 convex outline, either orientation
/// @param[in] fan_point  apex of the fan; a site inside the polygon, for distance costs
/// @param[in] g          callable Vec2 -> double or Eigen vector
/// @param[in] options    tolerances, rules, work cap
/// @return value, error estimate, counts (`IntegrationResult`)
/// @throws InvalidInput  for bad options
/// Thread-safety: reentrant; g is called on the calling thread only.
template <class G>
auto integrate_convex_polygon(const Points& polygon, const Vec2& fan_point, G&& g,
                              const AdaptiveOptions& options = {}) {
  return integrate_triangles_adaptive(fan_triangulation(polygon, fan_point), std::forward<G>(g),
                                      options);
}

}  // namespace hovcov
