#pragma once
/// @file
/// UniformDensity: phi(q) = 1 everywhere.
#include "hovcov/density/density.hpp"

namespace hovcov {

class UniformDensity final : public Density {
 public:
  double value(const Vec2&) const override { return 1.0; }
  bool is_uniform() const override { return true; }
};

}  // namespace hovcov
