// SPDX-License-Identifier: GPL-3.0-or-later
#include "hovcov/io/random_agents.hpp"

#include <cmath>
#include <random>
#include <string>

#include "hovcov/error.hpp"

namespace hovcov::io {

namespace {

// Rejection sampling in the bounding box of `outline` (see the header); Q: ConvexPolygon or Region.
template <class Q>
Points sample(const Q& region, const Points& outline, std::uint64_t count, std::uint64_t seed) {
  Vec2 lo = outline.front();
  Vec2 hi = lo;
  for (const Vec2& v : outline) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const double width = hi.x() - lo.x();
  const double height = hi.y() - lo.y();

  std::mt19937_64 generator(seed);
  Points points;
  points.reserve(static_cast<std::size_t>(count));
  // A convex region with positive area fills a fair share of its bounding box unless it is a
  // sliver; the cap only turns a pathological region into an error instead of a hang.
  const std::uint64_t max_attempts = 1000 * count + 1'000'000;
  for (std::uint64_t attempt = 0; points.size() < count; ++attempt) {
    if (attempt == max_attempts) {
      throw InvalidInput("random agents: the region fills too little of its bounding box to place " +
                         std::to_string(count) + " agents by rejection sampling");
    }
    const double ux = unit_interval_from_bits(generator());
    const double uy = unit_interval_from_bits(generator());
    const Vec2 q(std::fma(ux, width, lo.x()), std::fma(uy, height, lo.y()));
    if (region.contains(q)) points.push_back(q);
  }
  return points;
}

}  // namespace

Points random_points_in(const ConvexPolygon& region, std::uint64_t count, std::uint64_t seed) {
  return sample(region, region.vertices(), count, seed);
}

Points random_points_in(const Region& region, std::uint64_t count, std::uint64_t seed) {
  return sample(region, region.outer(), count, seed);
}

}  // namespace hovcov::io
