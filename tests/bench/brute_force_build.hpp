// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The all-subsets peer of the k-set construction: every k-subset of n sites inserted into one
// regular triangulation (the same certified/exact level the construction uses). Shared by
// BM_BruteForceOrderK and the instruction-count driver hovcov-icount.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <numeric>
#include <utility>
#include <vector>

#include "../../src/voronoi/insert_in_hilbert_order.hpp"
#include "../../src/voronoi/level.hpp"
#include "bench_sites.hpp"

namespace hovcov::bench {

struct BruteForceInput {
  detail::Locations locations;
  detail::Candidates candidates;
};

/// Every k-subset of `sites` (in lexicographic order) as the candidates of one level.
inline BruteForceInput all_k_subsets(const Points& sites, int k) {
  BruteForceInput b;
  const int n = static_cast<int>(sites.size());
  b.locations.position = sites;
  for (int i = 0; i < n; ++i) b.locations.members.push_back({i});
  b.candidates.j = k;
  std::vector<int> t(k);
  std::iota(t.begin(), t.end(), 0);
  while (true) {
    b.candidates.flat.insert(b.candidates.flat.end(), t.begin(), t.end());
    int i = k - 1;
    while (i >= 0 && t[i] == n - k + i) --i;
    if (i < 0) break;
    ++t[i];
    for (int r = i + 1; r < k; ++r) t[r] = t[r - 1] + 1;
  }
  return b;
}

/// The number of k-subsets with a cell in Q, computed by one regular triangulation of them all.
/// The certified level inserts candidates in their own order, which the construction makes
/// spatially coherent; lexicographic subsets are not, so they are first sorted along a Hilbert
/// curve of their centroids (here, in the timed part, as the construction's own insertion once
/// sorted every level).
inline std::size_t brute_force_cells(const BruteForceInput& b, const ConvexPolygon& region) {
  const int k = b.candidates.j, m = b.candidates.size();
  std::vector<CGAL::Epick::Point_2> centroids;
  centroids.reserve(m);
  for (int c = 0; c < m; ++c) {
    double x = 0, y = 0;
    for (int i = 0; i < k; ++i) {
      const Vec2& p = b.locations.position[b.candidates.tuple(c)[i]];
      x += p.x(), y += p.y();
    }
    centroids.emplace_back(x / k, y / k);
  }
  detail::Candidates sorted;
  sorted.j = k;
  sorted.flat.reserve(b.candidates.flat.size());
  for (const int c : detail::hilbert_order(centroids, CGAL::Epick()))
    sorted.flat.insert(sorted.flat.end(), b.candidates.tuple(c), b.candidates.tuple(c) + k);
  const detail::LevelInput in{b.locations, sorted, region.vertices(), true};
  auto level = detail::certified_level(in);
  const detail::LevelCells result = level ? std::move(*level) : detail::exact_level(in);
  return static_cast<std::size_t>(std::count(result.has_cell.begin(), result.has_cell.end(), 1));
}

}  // namespace hovcov::bench
