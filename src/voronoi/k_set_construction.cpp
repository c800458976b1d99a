// SPDX-License-Identifier: GPL-3.0-or-later
// The k-set construction: Q built whole, or as two overlapping parts on two threads, merged
// (region_split.hpp), when the input is large enough and a split with exact chords exists.
#include "k_set_construction.hpp"

#include <algorithm>

#include <tbb/parallel_invoke.h>

#include "region_split.hpp"
#include "whole_build.hpp"

namespace hovcov::detail {
namespace {

// The stats of a split build: the parts' sums.
BuildStats combined(const BuildStats& lower, const BuildStats& upper, int lower_sites, int upper_sites) {
  BuildStats stats = lower;
  stats.certified_levels += upper.certified_levels;
  stats.exact_levels += upper.exact_levels;
  stats.warm_levels += upper.warm_levels;
  stats.kept_candidates += upper.kept_candidates;
  stats.rederived_candidates += upper.rederived_candidates;
  if (*stats.fallback_reason == '\0') stats.fallback_reason = upper.fallback_reason;
  for (std::size_t j = 0; j < stats.candidates.size(); ++j) {
    stats.candidates[j] += upper.candidates[j];
    stats.cells[j] += upper.cells[j];
  }
  stats.split_parts = 2;
  stats.part_sites = std::max(lower_sites, upper_sites);
  return stats;
}

// The split build, or nullopt when a joined cell would need exact moments (merge_parts).
std::optional<KSetResult> build_split(const Points& sites, int k, const RegionSplit& split,
                                      const BuildSettings& settings, const BuildReuse& reuse) {
  const BuildStructure* warm = reuse.warm_start;
  const bool warm_parts = warm != nullptr && warm->parts.size() == 2;
  BuildStructure part_record[2];
  KSetResult part[2];
  int part_size[2] = {0, 0};
  auto run = [&](int h) {
    // The part's sites, renumbered in order: T and the cells' order by T map back unchanged.
    const std::vector<int> keep = part_sites(sites, split, h == 0, k);
    Points kept(keep.size());
    for (std::size_t i = 0; i < keep.size(); ++i) kept[i] = sites[keep[i]];
    const BuildReuse part_reuse{warm_parts ? &warm->parts[h] : nullptr,
                                reuse.record != nullptr ? &part_record[h] : nullptr,
                                h == 0 ? reuse.storage : nullptr};
    part[h] = build_whole(kept, h == 0 ? split.lower : split.upper, k, settings, part_reuse);
    for (KSetCell& cell : part[h].cells)
      for (int& t : cell.sites) t = keep[t];
    part_size[h] = static_cast<int>(keep.size());
  };
  if (settings.parallel.enabled) {
    tbb::parallel_invoke([&] { run(0); }, [&] { run(1); });
  } else {
    run(0), run(1);
  }
  const BuildStats stats = combined(part[0].stats, part[1].stats, part_size[0], part_size[1]);
  auto merged = merge_parts(part[0], part[1], split, settings.parallel);
  if (!merged) return std::nullopt;
  merged->stats = stats;
  if (reuse.record != nullptr) {
    reuse.record->locations.clear();
    reuse.record->levels.clear();
    reuse.record->parts.assign(std::make_move_iterator(part_record), std::make_move_iterator(part_record + 2));
  }
  return merged;
}

}  // namespace

KSetResult build_order_k(const Points& sites, const Points& region_ccw, int k, const BuildSettings& settings,
                         const BuildReuse& reuse) {
  if (auto split = plan_split(sites, region_ccw, settings))
    if (auto merged = build_split(sites, k, *split, settings, reuse)) return std::move(*merged);
  BuildReuse whole = reuse;
  if (whole.warm_start != nullptr && !whole.warm_start->parts.empty()) whole.warm_start = nullptr;
  return build_whole(sites, region_ccw, k, settings, whole);
}

}  // namespace hovcov::detail
