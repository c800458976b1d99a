// SPDX-License-Identifier: GPL-3.0-or-later
#include "hovcov/cost/pnorm.hpp"

#include <algorithm>
#include <cmath>

#include "hovcov/error.hpp"

namespace hovcov {

PNormCost::PNormCost(double p) : p_(p) {
  if (!std::isfinite(p) || !(p >= 1.0))
    throw InvalidInput("cost 'pnorm': p = " + std::to_string(p) +
                       " must be finite and >= 1 (use 'max' for p = inf)");
}

double PNormCost::value(std::span<const double> d) const {
  double m = 0;
  for (double x : d) m = std::max(m, x);
  if (m == 0) return 0.0;
  double s = 0;
  for (double x : d) s += std::pow(x / m, p_);
  return m * std::pow(s, 1.0 / p_);
}

double PNormCost::value_and_gradient(std::span<const double> d, std::span<double> df_dd) const {
  const double f = value(d);
  if (f == 0) {
    const double diag = std::pow(static_cast<double>(d.size()), -(p_ - 1.0) / p_);
    for (auto& g : df_dd) g = diag;
    return 0.0;
  }
  for (std::size_t t = 0; t < d.size(); ++t) df_dd[t] = std::pow(d[t] / f, p_ - 1.0);
  return f;
}

}  // namespace hovcov
