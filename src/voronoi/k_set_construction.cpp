// The k-set construction (docs/mathematics.md): level 1 is the Delaunay triangulation of the distinct site
// locations; level j+1's candidates are a level-j cell plus a Delaunay neighbour of a member
// (or one more copy of a coincident member). Each level is decided by the certified fast path,
// or exactly when a certificate is uncertain.
#include "k_set_construction.hpp"

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <span>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <tbb/parallel_invoke.h>

#include "for_chunks.hpp"
#include "insert_in_hilbert_order.hpp"
#include "level.hpp"
#include "region_split.hpp"

namespace hovcov::detail {
namespace {

thread_local BuildStats last_stats;  // of the last build_order_k on this thread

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

// Order-independent hash of a multiset of locations (sum of per-location random keys), so that
// the candidates' deduplication hashes integers instead of tuples.
std::uint64_t location_key(int loc) {
  std::uint64_t z = static_cast<std::uint64_t>(loc) + 0x9E3779B97F4A7C15ull;  // splitmix64
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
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

// `warm`: set when the level certified the warm start's triangulation (LevelInput::hint_faces).
LevelCells run_level(LevelInput in, bool force_exact, bool& warm, BuildStats& stats) {
  warm = false;
  if (!force_exact && in.hint_faces != nullptr) {
    const char* rejected = "";  // a warm start that does not certify is no fallback: build afresh
    if (auto certified = certified_level(in, rejected)) {
      ++stats.certified_levels;
      ++stats.warm_levels;
      warm = true;
      return std::move(*certified);
    }
  }
  in.hint_faces = nullptr;
  if (!force_exact)
    if (auto certified = certified_level(in, stats.fallback_reason)) {
      ++stats.certified_levels;
      return std::move(*certified);
    }
  ++stats.exact_levels;
  return exact_level(in);
}

}  // namespace

const BuildStats& last_build_stats() { return last_stats; }

int& parallel_grain_override() {
  static int grain = 0;
  return grain;
}

namespace {

// The build of Q as one region (the stats are the caller's: a split build's parts may run
// nested on one thread).
KSetResult build_whole(const Points& sites, const Points& region_ccw, int k, bool force_exact, bool parallel,
                       const BuildStructure* warm_start, BuildStructure* record, KSetResult* reuse,
                       BuildStats& stats) {
  stats = {};
  const Locations loc = group_locations(sites);
  Candidates cand;
  cand.flat.resize(loc.size());
  std::iota(cand.flat.begin(), cand.flat.end(), 0);
  // The warm start's levels are candidates for the same locations only.
  if (warm_start != nullptr && warm_start->locations != loc.members) warm_start = nullptr;
  if (record != nullptr) {
    record->locations = loc.members;
    record->levels.clear();
  }

  Lists delaunay;
  bool all_warm = warm_start != nullptr;  // every level so far certified the warm start's triangulation
  for (int j = 1;; ++j) {
    LevelInput input{loc, cand, region_ccw, j == k, parallel};
    input.record = record != nullptr;
    if (warm_start != nullptr && j <= static_cast<int>(warm_start->levels.size())) {
      const LevelStructure& hint = warm_start->levels[j - 1];
      if (!hint.faces.empty() && hint.candidates == cand.flat) input.hint_faces = &hint.faces;
    }
    bool warm = false;
    LevelCells level = run_level(input, force_exact, warm, stats);
    all_warm &= warm;
    // The next level's candidates depend only on the locations, this level's candidates,
    // triangulation (through its neighbour lists) and flags, and level 1's triangulation: when
    // all of them are the warm start's, so are the candidates it derived from them.
    const std::vector<int>* same_next = nullptr;
    if (j < k && all_warm && j < static_cast<int>(warm_start->levels.size())) {
      const LevelStructure& kept = warm_start->levels[j - 1];
      if (kept.has_cell == level.has_cell && kept.interior == level.interior)
        same_next = &warm_start->levels[j].candidates;
    }
    if (record != nullptr) {
      const bool recorded = !level.faces.empty() && j < k;
      record->levels.push_back({cand.flat, std::move(level.faces), recorded ? level.has_cell : std::vector<char>{},
                                recorded ? level.interior : std::vector<char>{}});
    }
    stats.candidates.push_back(cand.size());
    stats.cells.push_back(static_cast<int>(std::count(level.has_cell.begin(), level.has_cell.end(), 1)));
    if (j < k) {
      if (same_next != nullptr) {
        ++stats.kept_candidates;
        cand.j = j + 1;
        cand.flat = *same_next;
        if (j == 1) delaunay = std::move(level.empty_circle_neighbors);
        continue;
      }
      if (all_warm) ++stats.rederived_candidates;
      // Level 1's neighbour lists are the Delaunay neighbours (kept for the later levels).
      cand = next_candidates(cand, level, loc, j == 1 ? level.empty_circle_neighbors : delaunay);
      if (j == 1) delaunay = std::move(level.empty_circle_neighbors);
      continue;
    }
    std::vector<int> with_cell;  // candidates with a cell
    for (int c = 0; c < cand.size(); ++c)
      if (level.has_cell[c]) with_cell.push_back(c);
    const int num_cells = static_cast<int>(with_cell.size());
    // Each cell's T by the tie rule (a location's lowest-indexed members first), ascending.
    std::vector<int> ts(static_cast<std::size_t>(num_cells) * k);
    auto t_of = [&](int i) { return ts.data() + static_cast<std::ptrdiff_t>(i) * k; };
    for_chunks(parallel, num_cells, 1024, [&](int begin, int end) {
      for (int i = begin; i < end; ++i) {
        const int* t = cand.tuple(with_cell[i]);
        int* out = t_of(i);
        for (int a = 0; a < k; ++a)
          if (a == 0 || t[a] != t[a - 1]) {
            const auto count = std::count(t, t + k, t[a]);
            const auto mem = loc.members[t[a]];
            out = std::copy(mem.begin(), mem.begin() + count, out);
          }
        std::sort(t_of(i), t_of(i) + k);
      }
    });
    // Cells in lexicographic order of T: by the first site (counting sort), then the rest.
    const int n = static_cast<int>(sites.size());
    std::vector<int> start(n + 1, 0), by_t(num_cells);
    for (int i = 0; i < num_cells; ++i) ++start[t_of(i)[0] + 1];
    std::partial_sum(start.begin(), start.end(), start.begin());
    {
      std::vector<int> fill(start.begin(), start.end() - 1);
      for (int i = 0; i < num_cells; ++i) by_t[fill[t_of(i)[0]]++] = i;
    }
    for_chunks(parallel, n, 1024, [&](int begin, int end) {
      for (int s = begin; s < end; ++s)
        std::sort(by_t.begin() + start[s], by_t.begin() + start[s + 1], [&](int a, int b) {
          return std::lexicographical_compare(t_of(a) + 1, t_of(a) + k, t_of(b) + 1, t_of(b) + k);
        });
    });
    std::vector<int> cell_of(cand.size(), -1);
    for (int r = 0; r < num_cells; ++r) cell_of[with_cell[by_t[r]]] = r;
    KSetResult result;
    if (reuse != nullptr) result = std::move(*reuse);  // assign() below keeps the inner capacities
    result.cells.resize(num_cells);
    for_chunks(parallel, num_cells, 1024, [&](int begin, int end) {
      for (int r = begin; r < end; ++r) {
        KSetCell& cell = result.cells[r];
        const int i = by_t[r], c = with_cell[i];
        cell.sites.assign(t_of(i), t_of(i) + k);
        cell.polygon = std::move(level.polygon[c]);
        cell.moments = level.moments[c];
      }
    });
    // Per-cell lists (short) rather than one global sort of all pairs, each allocated once.
    result.adjacency.resize(num_cells);
    for (auto& adj : result.adjacency) adj.clear();
    {
      std::vector<int> degree(num_cells, 0);
      for (auto [a, b] : level.touching)
        if (a != b && cell_of[a] >= 0 && cell_of[b] >= 0) ++degree[cell_of[a]], ++degree[cell_of[b]];
      for (int r = 0; r < num_cells; ++r) result.adjacency[r].reserve(degree[r]);
    }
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

}  // namespace

KSetResult build_order_k(const Points& sites, const Points& region_ccw, int k, bool force_exact, bool parallel,
                         const BuildStructure* warm_start, BuildStructure* record, KSetResult* reuse) {
  if (auto split = plan_split(sites, region_ccw)) {
    const bool warm_parts = warm_start != nullptr && warm_start->parts.size() == 2;
    BuildStructure part_record[2];
    KSetResult part[2];
    BuildStats part_stats[2];
    auto run = [&](int h) {
      // The part's sites, renumbered in order: T and the cells' order by T map back unchanged.
      const std::vector<int> keep = part_sites(sites, *split, h == 0, k);
      Points kept(keep.size());
      for (std::size_t i = 0; i < keep.size(); ++i) kept[i] = sites[keep[i]];
      part[h] = build_whole(kept, h == 0 ? split->lower : split->upper, k, force_exact, parallel,
                            warm_parts ? &warm_start->parts[h] : nullptr, record != nullptr ? &part_record[h] : nullptr,
                            h == 0 ? reuse : nullptr, part_stats[h]);
      for (KSetCell& cell : part[h].cells)
        for (int& t : cell.sites) t = keep[t];
      part_stats[h].part_sites = static_cast<int>(keep.size());
    };
    if (parallel) {
      tbb::parallel_invoke([&] { run(0); }, [&] { run(1); });
    } else {
      run(0), run(1);
    }
    if (auto merged = merge_parts(part[0], part[1], *split, parallel)) {
      BuildStats& stats = last_stats;
      stats = part_stats[0];
      const BuildStats& u = part_stats[1];
      stats.certified_levels += u.certified_levels;
      stats.exact_levels += u.exact_levels;
      stats.warm_levels += u.warm_levels;
      stats.kept_candidates += u.kept_candidates;
      stats.rederived_candidates += u.rederived_candidates;
      if (*stats.fallback_reason == '\0') stats.fallback_reason = u.fallback_reason;
      for (std::size_t j = 0; j < stats.candidates.size(); ++j) {
        stats.candidates[j] += u.candidates[j];
        stats.cells[j] += u.cells[j];
      }
      stats.split_parts = 2;
      stats.part_sites = std::max(part_stats[0].part_sites, part_stats[1].part_sites);
      if (record != nullptr) {
        record->locations.clear();
        record->levels.clear();
        record->parts.assign(std::make_move_iterator(part_record), std::make_move_iterator(part_record + 2));
      }
      return std::move(*merged);
    }
  }
  if (record != nullptr) record->parts.clear();
  return build_whole(sites, region_ccw, k, force_exact, parallel, warm_start, record, reuse, last_stats);
}

}  // namespace hovcov::detail
