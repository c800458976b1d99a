// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// sum: f = sum_t d_t, df/dd_t = 1. Stateless: safe from any thread.
#include "hovcov/cost/cost_function.hpp"

namespace hovcov {

/// f = sum_t d_t.
class SumCost final : public CostFunction {
 public:
  std::string name() const override { return "sum"; }
  LinearForm linear_form() const override { return LinearForm::everywhere; }
  double value(std::span<const double> d) const override {
    double s = 0;
    for (double x : d) s += x;
    return s;
  }
  double value_and_gradient(std::span<const double> d, std::span<double> df_dd) const override {
    for (auto& g : df_dd) g = 1.0;
    return value(d);
  }
};

}  // namespace hovcov
