// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Test helpers: a diagram with the stats of its build, and options that split builds.
#include <limits>
#include <optional>
#include <utility>

#include "hovcov/voronoi/order_k_diagram.hpp"

namespace hovcov::test {

// Builds of at least `min_sites` sites split into two parts of Q (src/voronoi/region_split.hpp),
// at `at` when given; kNeverSplit keeps every build whole.
inline constexpr int kNeverSplit = std::numeric_limits<int>::max();
inline OrderKOptions split_options(int min_sites, std::optional<double> at = std::nullopt, OrderKOptions base = {}) {
  base.tuning.split_min_sites = min_sites;
  base.tuning.split_at = at;
  return base;
}

struct BuiltDiagram {
  OrderKDiagram diagram;
  OrderKBuildStats stats;
};

// A fresh build (a new builder) and how its levels were decided.
inline BuiltDiagram build_with_stats(const Points& sites, const ConvexPolygon& region, int k,
                                     const OrderKOptions& options = {}) {
  OrderKBuilder builder(options);
  OrderKDiagram d = builder.build(sites, region, k);
  return {std::move(d), builder.last_stats()};
}

}  // namespace hovcov::test
