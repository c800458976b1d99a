// SPDX-License-Identifier: GPL-3.0-or-later
#include "hovcov/cost/piecewise_chebyshev.hpp"

#include <algorithm>
#include <numbers>
#include <string>

#include "hovcov/error.hpp"

namespace hovcov {
namespace {

constexpr int kMaxHalvings = 9;
constexpr int kChecksPerDegree = 4;

}  // namespace

template <std::size_t C>
PiecewiseChebyshev<C>::PiecewiseChebyshev(const std::function<Sample(double)>& g, double b,
                                          int degree, const Sample& tolerance) {
  if (!std::isfinite(b) || !(b > 0) || degree < 2)
    throw InvalidInput("PiecewiseChebyshev: the interval end " + std::to_string(b) +
                       " must be finite and > 0, the degree " + std::to_string(degree) + " >= 2");
  degree_ = static_cast<std::size_t>(degree);
  const std::size_t N = degree_;
  // cos(pi k (j + 1/2) / N), the DCT behind the coefficients, once for all pieces.
  std::vector<double> node(N), cosine(N * N);
  for (std::size_t j = 0; j < N; ++j) {
    const double theta = std::numbers::pi * (static_cast<double>(j) + 0.5) / static_cast<double>(N);
    node[j] = std::cos(theta);
    for (std::size_t k = 0; k < N; ++k) cosine[k * N + j] = std::cos(static_cast<double>(k) * theta);
  }
  for (int halving = 0; halving <= kMaxHalvings; ++halving) {
    pieces_ = std::size_t{1} << halving;
    const double width = b / static_cast<double>(pieces_);
    inv_width_ = 1.0 / width;
    coef_.assign(C * pieces_ * N, 0.0);
    std::vector<Sample> at(N);
    for (std::size_t i = 0; i < pieces_; ++i) {
      const double mid = (static_cast<double>(i) + 0.5) * width;
      for (std::size_t j = 0; j < N; ++j) at[j] = g(mid + 0.5 * width * node[j]);
      for (std::size_t c = 0; c < C; ++c)
        for (std::size_t k = 0; k < N; ++k) {
          double s = 0;
          for (std::size_t j = 0; j < N; ++j) s += at[j][c] * cosine[k * N + j];
          coef_[(c * pieces_ + i) * N + k] = 2.0 * s / static_cast<double>(N);
        }
    }
    // The check: 4N + 1 equally spaced points per piece, its ends included.
    checked_.fill(0.0);
    bool ok = true;
    const std::size_t checks = kChecksPerDegree * N;
    for (std::size_t i = 0; i < pieces_ && ok; ++i)
      for (std::size_t m = 0; m <= checks && ok; ++m) {
        const double x = std::min(b, (static_cast<double>(i) + static_cast<double>(m) / static_cast<double>(checks)) * width);
        const Sample exact = g(x);
        // Evaluated within piece i (x on a boundary belongs to either; check both fits).
        for (std::size_t c = 0; c < C; ++c) {
          const double y = 2.0 * static_cast<double>(m) / static_cast<double>(checks) - 1.0;
          const double approx = clenshaw(&coef_[(c * pieces_ + i) * N], N, y);
          const double e = std::abs(approx - exact[c]);
          checked_[c] = std::max(checked_[c], e);
          if (!(e <= tolerance[c])) ok = false;
        }
      }
    if (ok) return;
  }
  throw InvalidInput("PiecewiseChebyshev: tolerance not met with " + std::to_string(pieces_) +
                     " pieces of degree " + std::to_string(degree));
}

template class PiecewiseChebyshev<2>;

}  // namespace hovcov
