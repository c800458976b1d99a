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
  if (p == std::floor(p) && p <= 16) integral_p_ = static_cast<int>(p);
}

namespace {
double integer_power(double x, int n) {
  double r = 1.0;
  for (; n > 0; n >>= 1, x *= x)
    if (n & 1) r *= x;
  return r;
}
}  // namespace

double PNormCost::power(double x) const {
  return integral_p_ ? integer_power(x, integral_p_) : std::pow(x, p_);
}
double PNormCost::power_less_one(double x) const {
  return integral_p_ ? integer_power(x, integral_p_ - 1) : std::pow(x, p_ - 1.0);
}
double PNormCost::root(double s) const {
  switch (integral_p_) {
    case 1: return s;
    case 2: return std::sqrt(s);
    case 3: return std::cbrt(s);
    default: return std::pow(s, 1.0 / p_);
  }
}

double PNormCost::value(std::span<const double> d) const {
  double m = 0;
  for (double x : d) m = std::max(m, x);
  if (m == 0) return 0.0;
  double s = 0;
  for (double x : d) s += power(x / m);
  return m * root(s);
}

double PNormCost::value_and_gradient(std::span<const double> d, std::span<double> df_dd) const {
  const double f = value(d);
  if (f == 0) {
    const double diag = std::pow(static_cast<double>(d.size()), -(p_ - 1.0) / p_);
    for (auto& g : df_dd) g = diag;
    return 0.0;
  }
  for (std::size_t t = 0; t < d.size(); ++t) df_dd[t] = power_less_one(d[t] / f);
  return f;
}

}  // namespace hovcov
