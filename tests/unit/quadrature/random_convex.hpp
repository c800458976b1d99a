// SPDX-License-Identifier: GPL-3.0-or-later
// Random convex polygons for the quadrature tests: m points on an ellipse about `centre` (the
// semi-axes `radius` and a random fraction 0.3..1 of it), in angle order (counter-clockwise).
#pragma once

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "hovcov/geometry/vec2.hpp"

namespace hovcov::test {

inline Points random_convex(std::mt19937& rng, int m, const Vec2& centre, double radius) {
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<double> angles;
  for (int i = 0; i < m; ++i) angles.push_back(2 * M_PI * u(rng));
  std::sort(angles.begin(), angles.end());
  const double ay = radius * (0.3 + 0.7 * u(rng));
  Points out;
  for (double a : angles) out.emplace_back(centre + Vec2(radius * std::cos(a), ay * std::sin(a)));
  return out;
}

}  // namespace hovcov::test
