// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The configuration every benchmark shares, so that figures from different benchmarks (a build,
// an evaluation, a render of the same n) are of the same sites: uniform in the unit square.
#include <cstdint>
#include <random>

#include "hovcov/geometry/convex_polygon.hpp"

namespace hovcov::bench {

inline Points uniform_sites(int n, std::uint64_t seed = 20261214) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Points p(n);
  for (auto& q : p) q = Vec2(u(rng), u(rng));
  return p;
}

inline const ConvexPolygon& unit_square() {
  static const ConvexPolygon q({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  return q;
}

}  // namespace hovcov::bench
