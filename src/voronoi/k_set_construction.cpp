// The k-set construction (docs/mathematics.md): level 1 is the Delaunay triangulation of the distinct site
// locations; level j+1's candidates are a level-j cell plus a Delaunay neighbour of a member
// (or one more copy of a coincident member). Each level is decided by the certified fast path,
// or exactly when a certificate is uncertain.
#include "k_set_construction.hpp"

#include <algorithm>
#include <cstdint>
#include <numeric>

#include "for_chunks.hpp"
#include "level.hpp"

namespace hovcov::detail {
namespace {

thread_local BuildStats stats;

Locations group_locations(const Points& sites) {
  std::vector<int> order(sites.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return sites[a].x() != sites[b].x() ? sites[a].x() < sites[b].x() : sites[a].y() < sites[b].y();
  });
  Locations loc;
  for (std::size_t i = 0; i < order.size(); ++i) {
    const Vec2& p = sites[order[i]];
    if (i == 0 || p != sites[order[i - 1]]) {
      loc.position.push_back(p);
      loc.members.emplace_back();
    }
    loc.members.back().push_back(order[i]);  // stable sort: ascending within a location
  }
  return loc;
}

// Order-independent hash of a multiset of locations (sum of per-location random keys), so that
// the candidates' deduplication sorts integers instead of tuples.
std::uint64_t location_key(int loc) {
  std::uint64_t z = static_cast<std::uint64_t>(loc) + 0x9E3779B97F4A7C15ull;  // splitmix64
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

Candidates next_candidates(const Candidates& cand, const LevelCells& level, const Locations& loc,
                           const std::vector<std::vector<int>>& delaunay) {
  const int j = cand.j, w = j + 1;
  std::vector<int> flat;
  std::vector<std::pair<std::uint64_t, int>> keyed;  // (hash, index into flat / w)
  auto emit = [&](const int* t, std::uint64_t hash, int added) {
    const std::size_t at = flat.size();
    flat.resize(at + w);
    std::merge(t, t + j, &added, &added + 1, flat.begin() + static_cast<std::ptrdiff_t>(at));
    keyed.emplace_back(hash + location_key(added), static_cast<int>(at / w));
  };
  std::vector<int> added;
  for (int c = 0; c < cand.size(); ++c) {
    if (!level.has_cell[c]) continue;
    const int* t = cand.tuple(c);
    std::uint64_t hash = 0;
    for (int i = 0; i < j; ++i) hash += location_key(t[i]);
    // A cell whose whole power cell lies inside Q is the true order-j cell V(T). For U = T + s
    // with a cell there, s's region in Vor(S \ T) meets V(T) but cannot lie inside it (s itself
    // is not in V(T)), so it crosses the boundary of V(T) along an edge shared with a
    // neighbour T - a + b, where s = b. So the new members of T's neighbours suffice, with
    // the extra copies of coincident members.
    if (level.interior[c]) {
      added.clear();
      bool single_swaps = true;
      for (int u : level.empty_circle_neighbors[c]) {
        const int* tu = cand.tuple(u);
        int extra = -1, extras = 0;
        for (int a = 0, b = 0; a < j || b < j;) {
          if (b == j || (a < j && tu[a] < t[b])) {
            extra = tu[a++];
            ++extras;
          } else if (a == j || t[b] < tu[a]) {
            ++b;
          } else {
            ++a, ++b;
          }
        }
        if (extras != 1) single_swaps = false;
        added.push_back(extra);
      }
      if (single_swaps) {
        // ... and one more copy of a coincident member (that copy does lie in V(T)).
        for (int i = 0; i < j; ++i)
          if ((i + 1 == j || t[i + 1] != t[i]) &&
              static_cast<int>(std::count(t, t + j, t[i])) < static_cast<int>(loc.members[t[i]].size()))
            added.push_back(t[i]);
        std::sort(added.begin(), added.end());
        added.erase(std::unique(added.begin(), added.end()), added.end());
        for (int s : added) emit(t, hash, s);
        continue;
      }
    }
    for (int i = 0; i < j; ++i) {
      if (i + 1 < j && t[i + 1] == t[i]) continue;  // each distinct member once
      const int count = static_cast<int>(std::count(t, t + j, t[i]));
      if (count < static_cast<int>(loc.members[t[i]].size())) emit(t, hash, t[i]);
      for (int u : delaunay[t[i]])
        if (!std::binary_search(t, t + j, u)) emit(t, hash, u);
    }
  }
  std::sort(keyed.begin(), keyed.end());
  Candidates next;
  next.j = w;
  next.flat.reserve(keyed.size() * w / 4);
  auto tuple = [&](int i) { return flat.data() + static_cast<std::ptrdiff_t>(i) * w; };
  for (std::size_t r = 0; r < keyed.size();) {
    std::size_t e = r;
    while (e < keyed.size() && keyed[e].first == keyed[r].first) ++e;
    // Equal hashes: keep each distinct tuple once (a true collision keeps both).
    for (std::size_t a = r; a < e; ++a) {
      bool seen = false;
      for (std::size_t b = r; b < a && !seen; ++b)
        seen = std::equal(tuple(keyed[a].second), tuple(keyed[a].second) + w, tuple(keyed[b].second));
      if (!seen) next.flat.insert(next.flat.end(), tuple(keyed[a].second), tuple(keyed[a].second) + w);
    }
    r = e;
  }
  return next;
}

LevelCells run_level(const LevelInput& in, bool force_exact) {
  if (!force_exact)
    if (auto certified = certified_level(in, stats.fallback_reason)) {
      ++stats.certified_levels;
      return std::move(*certified);
    }
  ++stats.exact_levels;
  return exact_level(in);
}

}  // namespace

const BuildStats& last_build_stats() { return stats; }

int& parallel_grain_override() {
  static int grain = 0;
  return grain;
}

KSetResult build_order_k(const Points& sites, const Points& region_ccw, int k, bool force_exact, bool parallel) {
  stats = {};
  const Locations loc = group_locations(sites);
  Candidates cand;
  cand.flat.resize(loc.size());
  std::iota(cand.flat.begin(), cand.flat.end(), 0);

  std::vector<std::vector<int>> delaunay;
  for (int j = 1;; ++j) {
    LevelCells level = run_level({loc, cand, region_ccw, j == k, parallel}, force_exact);
    stats.candidates.push_back(cand.size());
    stats.cells.push_back(static_cast<int>(std::count(level.has_cell.begin(), level.has_cell.end(), 1)));
    if (j == 1) delaunay = level.empty_circle_neighbors;
    if (j < k) {
      cand = next_candidates(cand, level, loc, delaunay);
      continue;
    }
    KSetResult result;
    std::vector<int> cell_of(cand.size(), -1);
    int num_cells = 0;
    for (int c = 0; c < cand.size(); ++c)
      if (level.has_cell[c]) cell_of[c] = num_cells++;
    result.cells.resize(num_cells);
    for_chunks(parallel, cand.size(), 1024, [&](int begin, int end) {
      for (int c = begin; c < end; ++c) {
        if (cell_of[c] < 0) continue;
        KSetCell& cell = result.cells[cell_of[c]];
        const int* t = cand.tuple(c);
        // The tie rule: a location's lowest-indexed members come first.
        cell.sites.reserve(k);
        for (int i = 0; i < k; ++i)
          if (i == 0 || t[i] != t[i - 1]) {
            const auto count = std::count(t, t + k, t[i]);
            const auto& mem = loc.members[t[i]];
            cell.sites.insert(cell.sites.end(), mem.begin(), mem.begin() + count);
          }
        std::sort(cell.sites.begin(), cell.sites.end());
        cell.polygon = std::move(level.polygon[c]);
        cell.moments = level.moments[c];
      }
    });
    // Per-cell lists (short) rather than one global sort of all pairs.
    result.adjacency.assign(result.cells.size(), {});
    for (auto [a, b] : level.touching)
      if (a != b && cell_of[a] >= 0 && cell_of[b] >= 0) {
        result.adjacency[cell_of[a]].push_back(cell_of[b]);
        result.adjacency[cell_of[b]].push_back(cell_of[a]);
      }
    for_chunks(parallel, num_cells, 1024, [&](int begin, int end) {
      for (int c = begin; c < end; ++c) {
        auto& adj = result.adjacency[c];
        std::sort(adj.begin(), adj.end());
        adj.erase(std::unique(adj.begin(), adj.end()), adj.end());
      }
    });
    return result;
  }
}

}  // namespace hovcov::detail
