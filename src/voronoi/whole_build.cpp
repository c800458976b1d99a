// SPDX-License-Identifier: GPL-3.0-or-later
#include "whole_build.hpp"

#include <algorithm>
#include <numeric>

#include "candidates.hpp"
#include "for_chunks.hpp"

namespace hovcov::detail {
namespace {

// One level: the warm start's triangulation first (LevelInput::hint_faces), then a fresh
// certified one, then the exact path. `warm`: set when the warm start's certified.
LevelCells run_level(LevelInput in, bool force_exact, bool& warm, BuildStats& stats) {
  warm = false;
  if (!force_exact && in.hint_faces != nullptr) {
    // A warm start that does not certify is no fallback: the level is built afresh.
    if (auto certified = certified_level(in)) {
      ++stats.certified_levels;
      ++stats.warm_levels;
      warm = true;
      return std::move(*certified);
    }
  }
  in.hint_faces = nullptr;
  if (!force_exact) {
    auto certified = certified_level(in);
    if (certified) {
      ++stats.certified_levels;
      return std::move(*certified);
    }
    stats.fallback_reason = certified.reason();
  }
  ++stats.exact_levels;
  return exact_level(in);
}

// The final level's candidates and cells.
struct FinalLevel {
  Locations locations;
  Candidates candidates;
  LevelCells cells;
};

// The levels 1..k (see the file comment of whole_build.hpp), recording their structure.
FinalLevel run_levels(const Points& sites, const Points& region_ccw, int k, const BuildSettings& settings,
                      const BuildReuse& reuse, BuildStats& stats) {
  FinalLevel last{group_locations(sites), {}, {}};
  const Locations& loc = last.locations;
  Candidates& cand = last.candidates;
  cand.flat.resize(loc.size());
  std::iota(cand.flat.begin(), cand.flat.end(), 0);
  // The warm start's levels are candidates for the same locations only.
  const BuildStructure* warm_start = reuse.warm_start;
  if (warm_start != nullptr && warm_start->locations != loc.members) warm_start = nullptr;
  BuildStructure* record = reuse.record;
  if (record != nullptr) {
    record->locations = loc.members;
    record->levels.clear();
    record->parts.clear();
  }
  Lists delaunay;
  bool all_warm = warm_start != nullptr;  // every level so far certified the warm start's triangulation
  for (int j = 1;; ++j) {
    LevelInput input{loc, cand, region_ccw, j == k, settings.parallel};
    input.record = record != nullptr;
    if (warm_start != nullptr && j <= static_cast<int>(warm_start->levels.size())) {
      const LevelStructure& hint = warm_start->levels[j - 1];
      if (!hint.faces.empty() && hint.candidates == cand.flat) input.hint_faces = &hint.faces;
    }
    bool warm = false;
    LevelCells level = run_level(input, settings.force_exact, warm, stats);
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
    if (j == k) {
      last.cells = std::move(level);
      return last;
    }
    if (same_next != nullptr) {
      ++stats.kept_candidates;
      cand.j = j + 1;
      cand.flat = *same_next;
    } else {
      if (all_warm) ++stats.rederived_candidates;
      // Level 1's neighbour lists are the Delaunay neighbours (kept for the later levels).
      cand = next_candidates(cand, level, loc, j == 1 ? level.empty_circle_neighbors : delaunay);
    }
    if (j == 1) delaunay = std::move(level.empty_circle_neighbors);
  }
}

// Each cell's T by the tie rule (a location's lowest-indexed members first), ascending, k per
// cell in `with_cell` order.
std::vector<int> cell_sites(const FinalLevel& last, const std::vector<int>& with_cell, int k,
                            const Parallelism& parallel) {
  const int num_cells = static_cast<int>(with_cell.size());
  std::vector<int> ts(static_cast<std::size_t>(num_cells) * k);
  for_chunks(parallel, num_cells, 1024, [&](int begin, int end) {
    for (int i = begin; i < end; ++i) {
      const int* t = last.candidates.tuple(with_cell[i]);
      int* first = ts.data() + static_cast<std::ptrdiff_t>(i) * k;
      int* out = first;
      for (int a = 0; a < k; ++a)
        if (a == 0 || t[a] != t[a - 1]) {
          const auto count = std::count(t, t + k, t[a]);
          const auto mem = last.locations.members[t[a]];
          out = std::copy(mem.begin(), mem.begin() + count, out);
        }
      std::sort(first, first + k);
    }
  });
  return ts;
}

// The order of the cells by T: by the first site (counting sort), then the rest.
std::vector<int> order_by_t(const std::vector<int>& ts, int num_cells, int n, int k, const Parallelism& parallel) {
  auto t_of = [&](int i) { return ts.data() + static_cast<std::ptrdiff_t>(i) * k; };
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
  return by_t;
}

// The cells' adjacency from the level's touching candidate pairs (`cell_of`: candidate to cell,
// -1 for none): per-cell lists (short) rather than one global sort of all pairs.
void adjacency_of(const LevelCells& level, const std::vector<int>& cell_of, int num_cells,
                  const Parallelism& parallel, std::vector<std::vector<int>>& adjacency) {
  adjacency.resize(num_cells);
  for (auto& adj : adjacency) adj.clear();
  {
    std::vector<int> degree(num_cells, 0);
    for (auto [a, b] : level.touching)
      if (a != b && cell_of[a] >= 0 && cell_of[b] >= 0) ++degree[cell_of[a]], ++degree[cell_of[b]];
    for (int r = 0; r < num_cells; ++r) adjacency[r].reserve(degree[r]);
  }
  for (auto [a, b] : level.touching)
    if (a != b && cell_of[a] >= 0 && cell_of[b] >= 0) {
      adjacency[cell_of[a]].push_back(cell_of[b]);
      adjacency[cell_of[b]].push_back(cell_of[a]);
    }
  for_chunks(parallel, num_cells, 1024, [&](int begin, int end) {
    for (int c = begin; c < end; ++c) {
      auto& adj = adjacency[c];
      std::sort(adj.begin(), adj.end());
      adj.erase(std::unique(adj.begin(), adj.end()), adj.end());
    }
  });
}

// The final level's cells in lexicographic order of T, with their adjacency, in the storage of
// `storage` (may be null).
KSetResult assemble(FinalLevel& last, int n, int k, const Parallelism& parallel, KSetResult* storage) {
  LevelCells& level = last.cells;
  std::vector<int> with_cell;  // candidates with a cell
  for (int c = 0; c < last.candidates.size(); ++c)
    if (level.has_cell[c]) with_cell.push_back(c);
  const int num_cells = static_cast<int>(with_cell.size());
  const std::vector<int> ts = cell_sites(last, with_cell, k, parallel);
  const std::vector<int> by_t = order_by_t(ts, num_cells, n, k, parallel);
  std::vector<int> cell_of(last.candidates.size(), -1);
  for (int r = 0; r < num_cells; ++r) cell_of[with_cell[by_t[r]]] = r;
  KSetResult result;
  if (storage != nullptr) result = std::move(*storage);  // assign() below keeps the inner capacities
  result.cells.resize(num_cells);
  for_chunks(parallel, num_cells, 1024, [&](int begin, int end) {
    for (int r = begin; r < end; ++r) {
      KSetCell& cell = result.cells[r];
      const int i = by_t[r], c = with_cell[i];
      cell.sites.assign(ts.data() + static_cast<std::ptrdiff_t>(i) * k, ts.data() + static_cast<std::ptrdiff_t>(i + 1) * k);
      cell.polygon = std::move(level.polygon[c]);
      cell.moments = level.moments[c];
      cell.edges_certified = level.interior[c] != 0;
    }
  });
  adjacency_of(level, cell_of, num_cells, parallel, result.adjacency);
  return result;
}

}  // namespace

KSetResult build_whole(const Points& sites, const Points& region_ccw, int k, const BuildSettings& settings,
                       const BuildReuse& reuse) {
  BuildStats stats;
  FinalLevel last = run_levels(sites, region_ccw, k, settings, reuse, stats);
  KSetResult result = assemble(last, static_cast<int>(sites.size()), k, settings.parallel, reuse.storage);
  result.stats = std::move(stats);
  return result;
}

}  // namespace hovcov::detail
