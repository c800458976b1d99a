#pragma once
// The all-subsets peer of the k-set construction: every k-subset of n sites inserted into one
// regular triangulation (the same certified/exact level the construction uses). Shared by
// BM_BruteForceOrderK and the instruction-count driver hovcov-icount.
#include <algorithm>
#include <numeric>
#include <vector>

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
inline std::size_t brute_force_cells(const BruteForceInput& b, const ConvexPolygon& region) {
  const char* reason = "";
  const detail::LevelInput in{b.locations, b.candidates, region.vertices(), true};
  auto level = detail::certified_level(in, reason);
  const detail::LevelCells result = level ? std::move(*level) : detail::exact_level(in);
  return static_cast<std::size_t>(std::count(result.has_cell.begin(), result.has_cell.end(), 1));
}

}  // namespace hovcov::bench
