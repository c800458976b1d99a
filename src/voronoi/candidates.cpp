// SPDX-License-Identifier: GPL-3.0-or-later
#include "candidates.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <span>

#include "insert_in_hilbert_order.hpp"

namespace hovcov::detail {
namespace {

// Order-independent hash of a multiset of locations (sum of per-location random keys), so that
// the candidates' deduplication hashes integers instead of tuples.
std::uint64_t location_key(int loc) {
  std::uint64_t z = static_cast<std::uint64_t>(loc) + 0x9E3779B97F4A7C15ull;  // splitmix64
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

}  // namespace

Locations group_locations(const Points& sites) {
  std::vector<int> order(sites.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return sites[a].x() != sites[b].x() ? sites[a].x() < sites[b].x() : sites[a].y() < sites[b].y();
  });
  // Runs of equal positions in `order` (stable sort: members ascending within a run).
  std::vector<int> run_start;
  for (std::size_t i = 0; i < order.size(); ++i)
    if (i == 0 || sites[order[i]] != sites[order[i - 1]]) run_start.push_back(static_cast<int>(i));
  run_start.push_back(static_cast<int>(order.size()));
  // Locations numbered along a Hilbert curve: level 1's candidates are the locations, each
  // level's candidates come out in the order of the cells they are derived from, so every level
  // is spatially coherent in its own order and is inserted in it (certified_level), with no sort.
  std::vector<CGAL::Epick::Point_2> firsts;
  firsts.reserve(run_start.size() - 1);
  for (std::size_t r = 0; r + 1 < run_start.size(); ++r) {
    const Vec2& p = sites[order[run_start[r]]];
    firsts.emplace_back(p.x(), p.y());
  }
  const std::vector<int> curve = hilbert_order(firsts, CGAL::Epick());
  Locations loc;
  loc.position.reserve(curve.size());
  loc.members.start.reserve(curve.size() + 1);
  loc.members.list.reserve(order.size());
  for (const int r : curve) {
    loc.position.push_back(sites[order[run_start[r]]]);
    loc.members.push_back(std::span<const int>(order.data() + run_start[r], order.data() + run_start[r + 1]));
  }
  return loc;
}

Candidates next_candidates(const Candidates& cand, const LevelCells& level, const Locations& loc,
                           const Lists& delaunay) {
  const int j = cand.j, w = j + 1;
  Candidates next;
  next.j = w;
  // Deduplication by an open-addressing table of (hash, candidate) with linear probing; a slot
  // whose hash matches is a repeat only if its tuple matches too (a true collision keeps both).
  // Candidates keep the order of their first emission: no sort.
  std::size_t expected = 0;
  for (int c = 0; c < cand.size(); ++c)
    if (level.has_cell[c]) expected += level.empty_circle_neighbors[c].size() + 1;
  // `expected` counts emissions, about 2 (order 2) to 5 (order 5) per distinct candidate, so a
  // table of that many slots is at most half full; twice that size only costs memory traffic
  // (tens of MB at 10^5 cells). More candidates than half the slots grow it. A slot keeps the
  // hash's upper half (its lower bits are the slot's place): 8 bytes, so that the table, which
  // every emission reads at a random place, is half as large.
  std::size_t capacity = 16;
  while (capacity < expected) capacity *= 2;
  struct Slot {
    std::uint32_t check;  // hash >> 32
    int candidate;        // -1: empty
  };
  static_assert(sizeof(Slot) == 8);
  std::vector<Slot> table(capacity, Slot{0, -1});
  next.flat.reserve(expected * w);
  std::vector<int> tuple(w);
  auto emit = [&](const int* t, std::uint64_t hash, int added) {
    std::merge(t, t + j, &added, &added + 1, tuple.begin());
    const std::uint64_t h = hash + location_key(added);
    for (std::size_t i = h & (capacity - 1);; i = (i + 1) & (capacity - 1)) {
      Slot& slot = table[i];
      if (slot.candidate < 0) {
        slot = {static_cast<std::uint32_t>(h >> 32), next.size()};
        next.flat.insert(next.flat.end(), tuple.begin(), tuple.end());
        break;
      }
      if (slot.check == static_cast<std::uint32_t>(h >> 32) &&
          std::equal(tuple.begin(), tuple.end(), next.tuple(slot.candidate)))
        break;
    }
    if (2 * static_cast<std::size_t>(next.size()) > capacity) {  // more than expected: grow
      capacity *= 2;
      table.assign(capacity, Slot{0, -1});
      for (int u = 0; u < next.size(); ++u) {
        std::uint64_t hu = 0;
        for (int i = 0; i < w; ++i) hu += location_key(next.tuple(u)[i]);
        std::size_t i = hu & (capacity - 1);
        while (table[i].candidate >= 0) i = (i + 1) & (capacity - 1);
        table[i] = {static_cast<std::uint32_t>(hu >> 32), u};
      }
    }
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
  return next;
}

}  // namespace hovcov::detail
