// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// max: f = max_t d_t (supermarket for k = 2, TDOA for k = 3).
///
/// df/dd_t = 1 on the largest distance, 0 elsewhere. Ties (m distances exactly equal to the
/// maximum, e.g. coincident agents) split the derivative: 1/m to each. This is the symmetric
/// choice, equal to the central finite difference at the tie, and it keeps the gradient of two
/// coincident agents the same (no agent is preferred by its index). Stateless: safe from any thread.
#include "hovcov/cost/cost_function.hpp"

namespace hovcov {

/// f = max_t d_t.
class MaxCost final : public CostFunction {
 public:
  std::string name() const override { return "max"; }
  LinearForm linear_form() const override { return LinearForm::between_bisectors; }
  double value(std::span<const double> d) const override {
    double m = d.empty() ? 0.0 : d[0];
    for (double x : d) m = x > m ? x : m;
    return m;
  }
  double value_and_gradient(std::span<const double> d, std::span<double> df_dd) const override {
    const double m = value(d);
    int ties = 0;
    for (double x : d) ties += (x == m);
    for (std::size_t t = 0; t < d.size(); ++t) df_dd[t] = d[t] == m ? 1.0 / ties : 0.0;
    return m;
  }
};

}  // namespace hovcov
