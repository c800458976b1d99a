// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// pnorm: f = (sum_t d_t^p)^(1/p), p >= 1 finite; df/dd_t = (d_t / f)^(p-1).
///
/// Evaluated as m (sum (d_t/m)^p)^(1/p), m = max d_t, so large p or large d do not overflow.
/// At d = 0 (all distances zero) f = 0 and the partials are taken along the diagonal,
/// df/dd_t = k^(-(p-1)/p) (1 for p = 1): finite, symmetric, and the limit of the formula as
/// all d_t -> 0 together. (p -> inf gives `max`; use `MaxCost` for it.)
/// Integral p <= 16 (the usual 2, 3, 4) takes the powers by multiplication and the root by
/// sqrt or cbrt where it can (the quadrature's hot path: std::pow was 2k + 1 calls a point);
/// p = 1 is `sum` and says so (`linear_form`), so it gets the exact distance integrals.
/// @throws InvalidInput for p < 1, NaN or infinite p.
/// Thread-safety: immutable, const calls concurrent.
#include "hovcov/cost/cost_function.hpp"

namespace hovcov {

/// f = |d|_p.
class PNormCost final : public CostFunction {
 public:
  /// @param[in] p  the exponent, 1 <= p < inf  @throws InvalidInput  otherwise
  explicit PNormCost(double p);
  /// The exponent p.
  double p() const { return p_; }
  std::string name() const override { return "pnorm"; }
  LinearForm linear_form() const override {
    return p_ == 1.0 ? LinearForm::everywhere : LinearForm::none;
  }
  double value(std::span<const double> d) const override;
  double value_and_gradient(std::span<const double> d, std::span<double> df_dd) const override;

 private:
  double power(double x) const;         // x^p
  double power_less_one(double x) const;  // x^(p-1)
  double root(double s) const;          // s^(1/p)
  double p_;
  int integral_p_ = 0;  // p when it is an integer <= 16, else 0
};

}  // namespace hovcov
