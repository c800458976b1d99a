#pragma once
// Internal: the exact k-set construction behind OrderKDiagram (CGAL stays in the .cpp).
#include <optional>
#include <utility>
#include <vector>

#include "hovcov/geometry/vec2.hpp"
#include "level.hpp"

namespace hovcov::detail {

struct KSetCell {
  std::vector<int> sites;  // T, ascending
  Points polygon;          // exact vertices rounded to double, ccw, no collinear vertices
  // area and centroid of the exact polygon, for cells too small for the rounded one
  std::optional<std::pair<double, Vec2>> moments;
};

struct KSetResult {
  std::vector<KSetCell> cells;  // sorted lexicographically by T
  std::vector<std::vector<int>> adjacency;  // per cell: the cells its closure touches, ascending
};

// The triangulations of a build, kept as a warm start for a later one: the sites' grouping into
// locations (Locations::members) and the recordable levels (LevelStructure, empty faces where
// not recordable).
// A split build (region_split.hpp) keeps its parts' structures instead.
struct BuildStructure {
  Lists locations;
  std::vector<LevelStructure> levels;
  std::vector<BuildStructure> parts;  // lower, upper; empty for a whole build
};

// How the levels of the last build on this thread were decided (for tests and benchmarks).
struct BuildStats {
  int certified_levels = 0;  // fast path, certified
  int exact_levels = 0;      // exact fallback
  int warm_levels = 0;       // certified from the warm start's triangulation (also counted certified)
  int kept_candidates = 0;   // levels whose candidates were the warm start's (all levels below warm, same flags)
  int rederived_candidates = 0;  // levels whose candidates were derived again although all levels below were warm
  const char* fallback_reason = "";  // the first uncertain certificate of the last fallback
  std::vector<int> candidates, cells;  // per level: candidate j-sets inserted, cells kept
  int split_parts = 0;  // 2 when the build was split (the counts above are the parts' sums)
  int part_sites = 0;   // a split build: the larger part's number of sites
};
const BuildStats& last_build_stats();

// Tests only: when > 0, every parallel loop of a level splits into chunks of this many items,
// so that small inputs exercise the parallel path too. Not to be changed while a build runs.
int& parallel_grain_override();

// Cells of positive area (sorted by T) of the order-k diagram of `sites` in the convex polygon `region_ccw`
// (validated, counter-clockwise), with the tie rule for coincident sites. Preconditions
// (checked by OrderKDiagram): 1 <= k < sites.size(), finite coordinates.
// `force_exact` skips the certified fast path (tests compare the two). `parallel` lets the
// certified levels use oneTBB (in the caller's task arena); the result is bitwise the same.
// `warm_start` (may be null): the structure of an earlier build, whose triangulations are tried
// first where the candidates are the same; the result is bitwise the same as without it.
// `record` (may be null): receives this build's structure.
// `reuse` (may be null): an earlier result whose vectors' capacity the result takes (its
// contents do not matter; it is left empty).
KSetResult build_order_k(const Points& sites, const Points& region_ccw, int k, bool force_exact = false,
                         bool parallel = false, const BuildStructure* warm_start = nullptr,
                         BuildStructure* record = nullptr, KSetResult* reuse = nullptr);

}  // namespace hovcov::detail
