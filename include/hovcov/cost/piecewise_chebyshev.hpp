// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// PiecewiseChebyshev: a function of one variable on [0, b] as Chebyshev series on equal pieces,
/// fitted to a given accuracy and checked where it was fitted.
///
/// In: a callable g(x) -> std::array<double, C> (C functions sampled together, e.g. a value and
/// its derivative from one series), the interval end b > 0, a degree (coefficients per piece)
/// and an absolute tolerance per function. Out: C approximations g~_c, each on the same pieces.
/// Construction: pieces of width b / 2^j, j = 0, 1, ...; on each, the coefficients come from g
/// at the Chebyshev points of the first kind (the discrete cosine transform); the fit is then
/// compared with g at 4 * degree + 1 equally spaced points of every piece (end points included),
/// and the pieces are halved until every comparison is within the tolerance. The bound is thus
/// a measured one, on a grid 4 times finer than the nodes: for the analytic functions it is
/// meant for, whose Chebyshev coefficients decay geometrically, the error between the check
/// points is of the same size (tests check it against independent references on far finer grids).
/// @throws InvalidInput if b is not finite and > 0, or the tolerance is not met with 2^9 pieces.
/// Evaluation: the piece by one multiply and a truncation (x in [0, b]; outside, the end pieces
/// extrapolate), then Clenshaw's recurrence (the sum of Boost.Math's
/// `chebyshev_clenshaw_recurrence`, c_0 halved).
/// Why by hand: Boost.Math's `chebyshev_transform` fits one adaptive series on one interval and
/// needs FFTW, and a single series over the whole range would need hundreds of terms here; the
/// recurrence is written out because this public header may not include Boost (the installed
/// package needs only Eigen) and it is the cost's hot path (inline).
/// Thread-safety: immutable after construction.
#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <vector>

namespace hovcov {

/// C functions on [0, b] as piecewise Chebyshev series (see the file comment).
template <std::size_t C>
class PiecewiseChebyshev {
 public:
  using Sample = std::array<double, C>;
  /// @param[in] g          the functions, g(x) for x in [0, b]
  /// @param[in] b          right end of the interval, finite, > 0
  /// @param[in] degree     coefficients per piece, >= 2
  /// @param[in] tolerance  absolute tolerance of each function on the check points
  PiecewiseChebyshev(const std::function<Sample(double)>& g, double b, int degree, const Sample& tolerance);
  PiecewiseChebyshev() = default;

  /// g~_c(x); x is clamped into the pieces' range.
  double operator()(std::size_t c, double x) const {
    double t = x * inv_width_;
    std::size_t i = t > 0 ? static_cast<std::size_t>(t) : 0;
    if (i >= pieces_) i = pieces_ - 1;
    const double y = 2.0 * (t - static_cast<double>(i)) - 1.0;
    return clenshaw(&coef_[(c * pieces_ + i) * degree_], degree_, y);
  }
  /// All C functions at x in one pass: the C recurrences interleaved, so that their
  /// dependency chains overlap (the cost's hot path evaluates both fits at every node).
  Sample all(double x) const {
    double t = x * inv_width_;
    std::size_t i = t > 0 ? static_cast<std::size_t>(t) : 0;
    if (i >= pieces_) i = pieces_ - 1;
    const double y = 2.0 * (t - static_cast<double>(i)) - 1.0, y2 = 2.0 * y;
    const std::size_t n = degree_;
    std::array<const double*, C> c;
    Sample b1, b2{};
    for (std::size_t f = 0; f < C; ++f) {
      c[f] = &coef_[(f * pieces_ + i) * n];
      b1[f] = c[f][n - 1];
    }
    for (std::size_t j = n - 2; j >= 1; --j)
      for (std::size_t f = 0; f < C; ++f) {
        const double next = y2 * b1[f] - b2[f] + c[f][j];
        b2[f] = b1[f];
        b1[f] = next;
      }
    Sample out;
    for (std::size_t f = 0; f < C; ++f) out[f] = y * b1[f] - b2[f] + 0.5 * c[f][0];
    return out;
  }
  /// sum_k c_k T_k(y) with c_0 halved, |y| <= 1, n >= 2 coefficients.
  static double clenshaw(const double* c, std::size_t n, double y) {
    double b1 = c[n - 1], b2 = 0;
    for (std::size_t j = n - 2; j >= 1; --j) {
      const double t = 2 * y * b1 - b2 + c[j];
      b2 = b1;
      b1 = t;
    }
    return y * b1 - b2 + 0.5 * c[0];
  }
  /// Number of pieces.
  std::size_t pieces() const { return pieces_; }
  /// Coefficients per piece.
  std::size_t degree() const { return degree_; }
  /// The largest |g~_c - g_c| found on the check points.
  double checked_error(std::size_t c) const { return checked_[c]; }

 private:
  std::size_t pieces_ = 0, degree_ = 0;
  double inv_width_ = 0;
  std::vector<double> coef_;  // [function][piece][coefficient]
  Sample checked_{};
};

}  // namespace hovcov
