// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Small double-precision helpers shared by the voronoi tests (point location by brute force).
#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>
#include <vector>

#include "hovcov/geometry/vec2.hpp"

namespace hovcov::test {

/// The k nearest sites of q under the tie rule (distance, then index), ascending; nullopt if
/// the k-th and (k+1)-th distances are within `tie_gap` of each other (q is near a tie, where
/// double distances cannot decide).
inline std::optional<std::vector<int>> k_nearest(const Points& sites, const Vec2& q, int k,
                                                 double tie_gap) {
  std::vector<int> order(sites.size());
  std::iota(order.begin(), order.end(), 0);
  std::vector<double> dist(sites.size());
  for (std::size_t i = 0; i < sites.size(); ++i) dist[i] = (sites[i] - q).norm();
  std::nth_element(order.begin(), order.begin() + k, order.end(), [&](int a, int b) {
    return dist[a] != dist[b] ? dist[a] < dist[b] : a < b;
  });
  std::sort(order.begin(), order.begin() + k + 1, [&](int a, int b) {
    return dist[a] != dist[b] ? dist[a] < dist[b] : a < b;
  });
  const int kth = order[static_cast<std::size_t>(k - 1)], next = order[static_cast<std::size_t>(k)];
  // Coincident sites are an exact tie resolved by index: not ambiguous.
  if (sites[kth] != sites[next] && dist[next] - dist[kth] < tie_gap) return std::nullopt;
  std::vector<int> t(order.begin(), order.begin() + k);
  std::sort(t.begin(), t.end());
  return t;
}

/// q in the closed convex ccw polygon, allowing it to lie up to `tol` outside an edge line.
inline bool in_convex_polygon(const Points& ccw, const Vec2& q, double tol) {
  for (std::size_t i = 0; i < ccw.size(); ++i) {
    const Vec2& a = ccw[i];
    const Vec2 e = ccw[(i + 1) % ccw.size()] - a;
    const double cross = e.x() * (q.y() - a.y()) - e.y() * (q.x() - a.x());
    if (cross < -tol * e.norm()) return false;  // signed distance below -tol
  }
  return true;
}

inline double diameter(const Points& pts) {
  double d = 0;
  for (const Vec2& a : pts) {
    for (const Vec2& b : pts) d = std::max(d, (a - b).norm());
  }
  return d;
}

}  // namespace hovcov::test
