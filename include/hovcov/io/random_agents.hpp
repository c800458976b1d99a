// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Reproducible uniform random agent positions in a convex region (`agents.random`).
///
/// The generator is std::mt19937_64 seeded with `seed` (its output sequence is fixed by the C++
/// standard). Each 64-bit draw g becomes u = (g >> 11) * 2^-53 in [0, 1), and a candidate point is
/// (fma(u_x, xmax - xmin, xmin), fma(u_y, ymax - ymin, ymin)) over the region's bounding box,
/// drawing x first. Candidates outside the closed region are rejected. Every step is exact or a
/// single correctly rounded IEEE operation, so the points are bit-identical on every platform.
/// Thread-safety: pure functions (each call has its own generator).
#include <cstdint>

#include "hovcov/geometry/convex_polygon.hpp"
#include "hovcov/geometry/region.hpp"
#include "hovcov/geometry/vec2.hpp"

namespace hovcov::io {

/// @param[in] region  the convex region Q.
/// @param[in] count   number of points.
/// @param[in] seed    generator seed.
/// @return count by 2 points inside `region`, in the order they were accepted.
/// @throws InvalidInput  if the region is so thin that rejection sampling does not finish
///                       (more than 10^6 + 1000 count attempts).
Points random_points_in(const ConvexPolygon& region, std::uint64_t count, std::uint64_t seed);

/// The same in a region with holes (candidates in the outer ring's bounding box, accepted in
/// the closed Q; a convex Region gives the ConvexPolygon's points bit for bit).
Points random_points_in(const Region& region, std::uint64_t count, std::uint64_t seed);

/// The uniform mapping above: a 64-bit draw to [0, 1) with 53 random bits.
inline double unit_interval_from_bits(std::uint64_t bits) {
  return static_cast<double>(bits >> 11) * 0x1.0p-53;
}

}  // namespace hovcov::io
