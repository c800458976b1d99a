// SPDX-License-Identifier: GPL-3.0-or-later
#include "hovcov/cost/bistatic_radar.hpp"

#include <algorithm>
#include <cmath>
#include <math.h>  // lgamma_r (POSIX)
#include <limits>

#include "hovcov/error.hpp"

namespace hovcov {
namespace {

// ln(n!) by lgamma_r, not std::lgamma: glibc's lgamma writes the global `signgam`, a data race
// when cells are integrated on several threads (the TSan stage found it). Same values.
double log_factorial(double n) {
  int sign = 0;
  return ::lgamma_r(n + 1, &sign);
}

// sqrt(lambda) = sqrt(K) / (d1 d2); the product of two finite distances is never NaN (at worst
// 0 or inf), so u is inf near an agent and 0 far away.
double root_of(double sqrt_K, double d1, double d2) { return sqrt_K / (d1 * d2); }

// The Poisson sums run over mean +- 12 standard deviations + 30 of each distribution that can
// carry the mass: J's own (mean a) and that of the product P(J=j) P(N=j), which peaks near
// sqrt(a b) with spread (a b)^(1/4). The neglected tails are below e^-70 of the sums.
constexpr double tail_sd = 12.0;
constexpr double tail_pad = 30.0;

}  // namespace

BistaticRadarCost::BistaticRadarCost(double K, double pfa) : K_(K), sqrt_K_(std::sqrt(K)), pfa_(pfa) {
  if (!std::isfinite(K) || !(K > 0))
    throw InvalidInput("cost 'bistatic_radar': K = " + std::to_string(K) + " must be finite and > 0");
  if (!(pfa > 0 && pfa < 1))
    throw InvalidInput("cost 'bistatic_radar': pfa = " + std::to_string(pfa) +
                       " must lie strictly between 0 and 1");
  threshold_ = -2.0 * std::log(pfa);
  root_max_ = std::sqrt(threshold_) + config::radar_saturation_gap;
  // The largest a = lambda/2 that `detection` sums for (beyond it P_D saturates to 1), and the
  // largest j its sums reach: the table of N covers it, so F_N = 1 and P(N = n) = 0 past it.
  const double b = -std::log(pfa);
  const double a_max = 0.5 * std::pow(std::sqrt(threshold_) + config::radar_saturation_gap, 2);
  const auto size = static_cast<std::size_t>(a_max + tail_sd * std::sqrt(a_max) + tail_pad) + 3;
  pmf_n_.resize(size);
  cdf_n_.resize(size);
  sf_n_.resize(size);
  double cdf = 0;
  for (std::size_t n = 0; n < size; ++n) {
    // Each term from logs (not by recurrence), so pfa near the underflow limit stays accurate.
    const double dn = static_cast<double>(n);
    pmf_n_[n] = n == 0 ? pfa : std::exp(-b + dn * std::log(b) - log_factorial(dn));
    cdf += pmf_n_[n];
    cdf_n_[n] = std::min(cdf, 1.0);
  }
  // 1 - F_N summed from the top, so it keeps its relative precision where F_N is near 1.
  double sf = 0;
  for (std::size_t n = size; n-- > 0;) {
    sf_n_[n] = sf;
    sf += pmf_n_[n];
  }
  // Fitted once per cost; if the series' own rounding (it grows with |ln pfa|, ~1e-13 relative
  // at pfa = 1e-30) keeps the fit from its tolerance, the calls use the series.
  try {
    fits_ = PiecewiseChebyshev<2>(
        [this](double u) {
          const DetectionProbability d = detection_series(u * u);
          return std::array<double, 2>{std::log(d.p_d), std::log(d.dp_dlambda)};
        },
        root_max_, config::radar_chebyshev_degree,
        {config::radar_log_p_tolerance, config::radar_log_dp_tolerance});
    fitted_ = true;
  } catch (const InvalidInput&) {
    fitted_ = false;
  }
}

void BistaticRadarCost::check_order(int k) const {
  if (k != 2)
    throw InvalidInput("cost 'bistatic_radar' needs order k = 2, got k = " + std::to_string(k));
}

DetectionProbability BistaticRadarCost::detection_at_root(double u) const {
  if (std::isnan(u)) return {u, u};
  if (!(u <= root_max_)) return {1.0, 0.0};  // saturated, or inf
  if (u == 0) return {pfa_, 0.25 * threshold_ * pfa_};
  if (!fitted_) return detection_series(u * u);
  const auto logs = fits_.all(u);
  return {std::exp(logs[0]), std::exp(logs[1])};
}

DetectionProbability BistaticRadarCost::detection_series(double lambda) const {
  const double x = threshold_;
  if (std::isnan(lambda)) return {lambda, lambda};
  // Saturated beyond root_max_ (a hair of slack: the fits sample the series at root_max_ itself,
  // whose square's root may round above it; the tables cover the slack).
  if (!(lambda < std::numeric_limits<double>::infinity()) ||
      std::sqrt(lambda) > root_max_ * (1 + 1e-12))
    return {1.0, 0.0};
  if (lambda == 0) return {pfa_, 0.25 * x * pfa_};  // central: Q_4 - Q_2 = x/2 e^{-x/2}
  const double a = 0.5 * lambda, b = 0.5 * x;
  const double ab = std::sqrt(a * b);
  const double lo = std::min(a - tail_sd * std::sqrt(a), ab - tail_sd * std::sqrt(ab)) - tail_pad;
  const double hi = std::max(a + tail_sd * std::sqrt(a), ab + tail_sd * std::sqrt(ab)) + tail_pad;
  const long j_lo = std::max(0L, static_cast<long>(std::floor(lo)));
  const long j_hi = static_cast<long>(std::ceil(hi));
  const long table = static_cast<long>(pmf_n_.size());
  auto cdf_n = [&](long n) { return n < table ? cdf_n_[n] : 1.0; };
  auto sf_n = [&](long n) { return n < table ? sf_n_[n] : 0.0; };
  auto pmf_n = [&](long n) { return n < table ? pmf_n_[n] : 0.0; };

  // P(J = j) from its value at the mode, by the recurrences p_{j+1} = p_j a / (j+1) upwards and
  // p_{j-1} = p_j j / a downwards (no overflow, terms shrink away from the mode).
  const long mode = std::clamp(static_cast<long>(std::floor(a)), j_lo, j_hi);
  const double dm = static_cast<double>(mode);
  const double p_mode = std::exp(-a + (mode == 0 ? 0.0 : dm * std::log(a)) - log_factorial(dm));
  // P_D and 1 - P_D = P(N > J) both, so the smaller of the two is summed without cancellation.
  double p_d = 0, p_miss = 0, dp = 0;
  double p = p_mode;
  for (long j = mode; j <= j_hi; ++j) {
    p_d += p * cdf_n(j);
    p_miss += p * sf_n(j);
    dp += p * pmf_n(j + 1);
    p *= a / static_cast<double>(j + 1);
  }
  p = p_mode;
  for (long j = mode - 1; j >= j_lo; --j) {
    p *= static_cast<double>(j + 1) / a;
    p_d += p * cdf_n(j);
    p_miss += p * sf_n(j);
    dp += p * pmf_n(j + 1);
  }
  return {p_d < 0.5 ? p_d : 1.0 - p_miss, 0.5 * dp};
}

double BistaticRadarCost::value(std::span<const double> d) const {
  return -detection_at_root(root_of(sqrt_K_, d[0], d[1])).p_d;
}

double BistaticRadarCost::value_and_gradient(std::span<const double> d,
                                             std::span<double> df_dd) const {
  const double u = root_of(sqrt_K_, d[0], d[1]);
  const double lambda = u * u;
  const DetectionProbability pd = detection_at_root(u);
  for (std::size_t t = 0; t < 2; ++t) {
    if (pd.dp_dlambda == 0) {
      df_dd[t] = 0.0;
      continue;
    }
    // df/dd_t = (2 lambda / d_t) dP_D/dlambda.
    const double g = 2.0 * pd.dp_dlambda * (lambda / d[t]);
    df_dd[t] = std::isfinite(g) ? g : std::numeric_limits<double>::max();
  }
  return -pd.p_d;
}

}  // namespace hovcov
