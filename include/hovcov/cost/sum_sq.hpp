// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// sum_sq: f = 1/2 sum_t d_t^2, df/dd_t = d_t (the paper's centroidal case). With a uniform or
/// raster density `coverage::evaluate` integrates it in closed form. Stateless: safe from any thread.
#include "hovcov/cost/cost_function.hpp"

namespace hovcov {

/// f = 1/2 sum_t d_t^2.
class SumSqCost final : public CostFunction {
 public:
  std::string name() const override { return "sum_sq"; }
  double value(std::span<const double> d) const override {
    double s = 0;
    for (double x : d) s += x * x;
    return 0.5 * s;
  }
  double value_and_gradient(std::span<const double> d, std::span<double> df_dd) const override {
    for (std::size_t t = 0; t < d.size(); ++t) df_dd[t] = d[t];
    return value(d);
  }
  bool is_sum_sq() const override { return true; }
};

}  // namespace hovcov
