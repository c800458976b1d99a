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
/// Both come from one Poisson mixture in double precision: with J ~ Poisson(lambda/2) and
/// N ~ Poisson(v_t/2) independent, P_D = P(N <= J) = sum_j P(J=j) F_N(j) (or 1 - P(N > J) when
/// that is the smaller sum) and
/// dP_D/dlambda = 1/2 sum_j P(J=j) P(N=j+1). Every term is positive (no cancellation); F_N and
/// P(N=n) depend on pfa only and are tabulated once by the constructor, so a call costs one exp,
/// one lgamma and a few hundred multiply-adds (about 5x less than Boost.Math's noncentral
/// chi-square, which the tests use as one of the references).
/// Limits, without exceptions or NaN:
///   - near an agent (d_t = 0, d_1^2 d_2^2 underflowing, lambda = inf) and whenever
///     sqrt(lambda) - sqrt(v_t) > `config::radar_saturation_gap`: P_D = 1, df/dd = 0 (beyond it
///     1 - P_D and dP_D/dlambda are below exp(-gap^2/2) ~ 5e-32, far under the rounding of 1;
///     the cut also keeps lambda where Boost's series are robust);
///   - far away (d_1^2 d_2^2 overflowing, lambda = 0): P_D = pfa, df/dd = 0;
///   - a partial that would overflow is clamped to the largest finite double.
/// @throws InvalidInput for K <= 0 or not finite, pfa outside (0, 1); `check_order` for k != 2.
/// Thread-safety: immutable, const calls concurrent.
#include <vector>

#include "hovcov/cost/cost_function.hpp"

namespace hovcov {

namespace config {
/// sqrt(lambda) - sqrt(v_t) beyond which P_D = 1 and dP_D/dlambda = 0 (the neglected tail is
/// below exp(-12^2/2) ~ 5e-32).
inline constexpr double radar_saturation_gap = 12.0;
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
  /// P_D and its lambda-derivative at noncentrality lambda >= 0 (inf allowed).
  DetectionProbability detection(double lambda) const;

  std::string name() const override { return "bistatic_radar"; }
  void check_order(int k) const override;
  double value(std::span<const double> d) const override;
  double value_and_gradient(std::span<const double> d, std::span<double> df_dd) const override;

 private:
  double K_, pfa_, threshold_;
  std::vector<double> pmf_n_;  // P(N = n), N ~ Poisson(v_t / 2), n = 0 .. size-1
  std::vector<double> cdf_n_;  // F_N(n); 1 beyond the table
  std::vector<double> sf_n_;   // 1 - F_N(n), summed from the top; 0 beyond the table
};

}  // namespace hovcov
