// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// UniformDensity: phi(q) = 1 everywhere (H is then a plain area integral, in closed form for
/// sum_sq). Stateless: safe from any thread.
#include "hovcov/density/density.hpp"

namespace hovcov {

/// phi = 1.
class UniformDensity final : public Density {
 public:
  double value(const Vec2&) const override { return 1.0; }
  bool is_uniform() const override { return true; }
};

}  // namespace hovcov
