// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// bistatic_radar: f = -P_D(d_1, d_2), k = 2 (docs/mathematics.md, "Cost"; paper, V.A).
///
/// lambda = K / (d_1^2 d_2^2) (signal-to-noise ratio), v_t = -2 ln(pfa) (threshold),
/// P_D = Q_2(v_t; lambda): the survival function at v_t of the noncentral chi-square with 2
/// degrees of freedom and noncentrality lambda, i.e. the paper's integral of
/// 1/2 I0(sqrt(lambda theta)) exp(-(theta+lambda)/2) over theta > v_t.
/// dP_D/dlambda = 1/2 (Q_4 - Q_2), dlambda/dd_t = -2 lambda / d_t, so
///   df/dd_t = (2 lambda / d_t) dP_D/dlambda >= 0.
/// Reference: both from one Poisson mixture in double precision (`detection_series`): with
/// J ~ Poisson(lambda/2) and N ~ Poisson(v_t/2) independent, P_D = P(N <= J) = sum_j P(J=j) F_N(j)
/// (or 1 - P(N > J) when that is the smaller sum) and dP_D/dlambda = 1/2 sum_j P(J=j) P(N=j+1).
/// Every term is positive (no cancellation); F_N and P(N=n) depend on pfa only and are tabulated
/// once by the constructor. A call costs one exp, one lgamma and a few hundred multiply-adds.
/// Fast path (`detection`, and the cost's calls): ln P_D and ln dP_D/dlambda as functions of
/// u = sqrt(lambda) on [0, sqrt(v_t) + gap] are analytic and slowly varying (ln P_D from ln pfa to
/// ~0, ln dP_D/dlambda close to a parabola), so the constructor fits each with a
/// `PiecewiseChebyshev` of `config::radar_chebyshev_degree` coefficients per piece to the series,
/// within `config::radar_log_p_tolerance` and `config::radar_log_dp_tolerance` (absolute, in the
/// logarithms, i.e. relative in P_D and dP_D/dlambda). A call is then u = sqrt(K)/(d_1 d_2), two
/// Clenshaw sums (interleaved, `PiecewiseChebyshev::all`) and two exp. Stated bound (checked against Boost.Math's noncentral chi-square
/// over the whole range in tests/unit/cost/radar_chebyshev_test.cpp): relative error of P_D
/// <= `config::radar_p_bound`, of dP_D/dlambda <= `config::radar_dp_bound`, for 0 <= lambda <= inf.
/// Building the fits costs 1 to 40 ms of series calls (more pieces as pfa falls). Below pfa ~
/// 1e-30 the series' own rounding exceeds the fitting tolerance; then `detection` keeps summing
/// the series (`fitted()` says which).
/// Limits, without exceptions or NaN:
///   - near an agent (d_t = 0, d_1^2 d_2^2 underflowing, lambda = inf) and whenever
///     sqrt(lambda) - sqrt(v_t) > `config::radar_saturation_gap`: P_D = 1, df/dd = 0 (beyond it
///     1 - P_D and dP_D/dlambda are below exp(-gap^2/2) ~ 5e-32, far under the rounding of 1;
///     the cut also keeps lambda where Boost's series are robust);
///   - far away (d_1^2 d_2^2 overflowing, lambda = 0): P_D = pfa, df/dd = 0;
///   - a partial that would overflow is clamped to the largest finite double.
/// @throws InvalidInput for K <= 0 or not finite, pfa outside (0, 1); `check_order` for k != 2.
/// Thread-safety: immutable, const calls concurrent.
#include <cmath>
#include <vector>

#include "hovcov/cost/cost_function.hpp"
#include "hovcov/cost/piecewise_chebyshev.hpp"

namespace hovcov {

namespace config {
/// sqrt(lambda) - sqrt(v_t) beyond which P_D = 1 and dP_D/dlambda = 0 (the neglected tail is
/// below exp(-12^2/2) ~ 5e-32).
inline constexpr double radar_saturation_gap = 12.0;
/// Chebyshev coefficients per piece of the fits of ln P_D and ln dP_D/dlambda in sqrt(lambda).
inline constexpr int radar_chebyshev_degree = 10;
/// Fitting tolerances (absolute in the logarithms) on the check points of the fits.
inline constexpr double radar_log_p_tolerance = 3e-13;
inline constexpr double radar_log_dp_tolerance = 1e-12;
/// The stated relative error bounds of `detection` against the exact P_D and dP_D/dlambda
/// (fitting tolerance plus the series' own rounding, with margin), for pfa >= 1e-30.
inline constexpr double radar_p_bound = 1e-12;
inline constexpr double radar_dp_bound = 1e-11;
}  // namespace config

/// P_D and dP_D/dlambda at one noncentrality (the scalar core of `BistaticRadarCost`).
struct DetectionProbability {
  double p_d;        ///< Q_2(v_t; lambda)
  double dp_dlambda; ///< 1/2 (Q_4 - Q_2) >= 0
};

/// f = -P_D (see the file comment).
class BistaticRadarCost final : public CostFunction {
 public:
  /// @param[in] K    SNR constant, > 0
  /// @param[in] pfa  false-alarm probability, 0 < pfa < 1
  /// @throws InvalidInput  for values outside these ranges
  BistaticRadarCost(double K, double pfa);
  /// The SNR constant K (lambda = K / (d_1^2 d_2^2), distances in region units).
  double K() const { return K_; }
  /// The false-alarm probability.
  double pfa() const { return pfa_; }
  /// v_t = -2 ln(pfa).
  double threshold() const { return threshold_; }
  /// P_D and its lambda-derivative at noncentrality lambda >= 0 (inf allowed): the fitted fast
  /// path, within `config::radar_p_bound` / `config::radar_dp_bound` relative of the series.
  DetectionProbability detection(double lambda) const { return detection_at_root(std::sqrt(lambda)); }
  /// The same at u = sqrt(lambda) >= 0 (inf allowed).
  DetectionProbability detection_at_root(double u) const;
  /// The reference Poisson-mixture series (see the file comment): slower, to rounding.
  DetectionProbability detection_series(double lambda) const;
  /// The fits behind `detection` (pieces, measured errors); meaningful when `fitted()`.
  const PiecewiseChebyshev<2>& fits() const { return fits_; }
  /// True when `detection` uses the fits (every pfa down to ~1e-30); else it sums the series.
  bool fitted() const { return fitted_; }

  std::string name() const override { return "bistatic_radar"; }
  void check_order(int k) const override;
  double value(std::span<const double> d) const override;
  double value_and_gradient(std::span<const double> d, std::span<double> df_dd) const override;

 private:
  double K_, sqrt_K_, pfa_, threshold_, root_max_;
  std::vector<double> pmf_n_;  // P(N = n), N ~ Poisson(v_t / 2), n = 0 .. size-1
  std::vector<double> cdf_n_;  // F_N(n); 1 beyond the table
  std::vector<double> sf_n_;   // 1 - F_N(n), summed from the top; 0 beyond the table
  PiecewiseChebyshev<2> fits_; // ln P_D, ln dP_D/dlambda against u = sqrt(lambda)
  bool fitted_ = false;        // false: the fits missed their tolerance, `detection` sums the series
};

}  // namespace hovcov
