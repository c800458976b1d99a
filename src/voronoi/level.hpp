// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Internal: the types that the stages of the k-set construction share (the bottom of
// src/voronoi's includes). One level j: candidates are j-sets of site locations; a level
// decides which have a cell of positive area in Q and, at the final level, the cells' polygons
// and which cells touch. A build: the levels 1..k of Q, or of two parts of Q (region_split.hpp),
// and what it can hand to the next build (BuildStructure).
#include <initializer_list>
#include <iterator>
#include <optional>
#include <span>
#include <utility>
#include <variant>
#include <vector>

#include "hovcov/config.hpp"
#include "hovcov/geometry/vec2.hpp"
#include "hovcov/voronoi/order_k_diagram.hpp"

namespace hovcov::detail {

// Lists of ints, one per item, in one array: item c's list is list[start[c] .. start[c + 1]).
// (One array instead of a vector per item: a small build spent a good share of its time
// allocating them.)
struct Lists {
  std::vector<int> start{0}, list;
  int size() const { return static_cast<int>(start.size()) - 1; }
  std::span<const int> operator[](int c) const { return {list.data() + start[c], list.data() + start[c + 1]}; }
  void clear() {
    start.assign(1, 0);
    list.clear();
  }
  // Appends a list as the next item.
  template <class Range>
  void push_back(const Range& r) {
    list.insert(list.end(), std::begin(r), std::end(r));
    start.push_back(static_cast<int>(list.size()));
  }
  void push_back(std::initializer_list<int> r) { push_back(std::span<const int>(r.begin(), r.size())); }
  bool operator==(const Lists&) const = default;
};

// Distinct site positions; coincident sites share one location, members ascending. Numbered
// along a Hilbert curve (group_locations), so that every level's candidates come in a spatially
// coherent order (insert_in_hilbert_order.hpp).
struct Locations {
  Points position;
  Lists members;  // per location: its sites
  int size() const { return members.size(); }
};

// Candidate j-sets as sorted tuples of location ids (a location repeats for coincident sites).
struct Candidates {
  int j = 1;
  std::vector<int> flat;
  int size() const { return static_cast<int>(flat.size()) / j; }
  const int* tuple(int c) const { return flat.data() + static_cast<std::ptrdiff_t>(c) * j; }
};

// A certified level's triangulation, kept as a warm start for a later build: the candidates it
// triangulates (Candidates::flat) and its finite faces, three candidate indices each,
// counter-clockwise from the smallest. Only levels without hidden or degenerate points are kept
// (their triangulation is then unique, so a later build that certifies it gets the same one).
// Between levels also what, with the triangulation, decides the next level's candidates
// (LevelCells::has_cell and interior; empty when the faces are), so that a later build whose
// levels so far all certified the kept triangulations, with the same flags, takes the next
// level's candidates from here instead of deriving them again.
struct LevelStructure {
  std::vector<int> candidates;
  std::vector<int> faces;
  std::vector<char> has_cell, interior;
};

// Why a certified level gives up: the first certificate that was uncertain.
struct Fallback {
  const char* reason;
};

// A certified stage's result, or the reason to fall back.
template <class T = std::monostate>
class Certified {
 public:
  Certified(T value) : value_(std::move(value)) {}  // NOLINT: implicit, as a return value
  Certified(Fallback fallback) : value_(fallback) {}  // NOLINT
  explicit operator bool() const { return value_.index() == 0; }
  T& operator*() { return std::get<0>(value_); }
  T* operator->() { return &std::get<0>(value_); }
  const char* reason() const { return std::get<1>(value_).reason; }
  Fallback fallback() const { return std::get<1>(value_); }

 private:
  std::variant<T, Fallback> value_;
};

// Whether the loops of a build may use oneTBB (in the caller's arena), and, when grain > 0, the
// chunk size of every parallel loop (tests: small inputs exercise the parallel path too). The
// result is the same bits for every value.
struct Parallelism {
  bool enabled = false;
  int grain = 0;
};

struct LevelInput {
  const Locations& locations;
  const Candidates& candidates;
  const Points& region;   // ccw, validated
  bool final_level;       // polygons and touching pairs are wanted
  Parallelism parallel{};
  // Warm start: faces of an earlier triangulation of the same candidates, tried instead of
  // building one; the level is nullopt (to be built afresh) when they do not certify.
  const std::vector<int>* hint_faces = nullptr;
  bool record = false;  // fill LevelCells::faces (when the level is recordable)
};

struct LevelCells {
  std::vector<char> has_cell;                 // per candidate; between levels a superset is fine
  std::vector<Points> polygon;                // final level: ccw, unscaled, rounded
  // final level: area and centroid from the exact polygon, for cells too small for the
  // rounded polygon to give them accurately (nullopt otherwise)
  std::vector<std::optional<std::pair<double, Vec2>>> moments;
  std::vector<std::pair<int, int>> touching;  // final level: candidate pairs (a < b), may repeat
  // between levels (the certified path fills it there only), per candidate: share an empty circle
  Lists empty_circle_neighbors;
  // between levels, per candidate: its power cell is certainly strictly inside Q with no
  // degenerate vertex, so it is its true order-j cell and its triangulation neighbours are its
  // true neighbour cells (empty_circle_neighbors). 0 when unknown. At the final level of the
  // certified path likewise: every cell it touches shares an edge of positive length with it.
  std::vector<char> interior;
  // LevelInput::record: the finite faces as in LevelStructure; empty when not recordable.
  std::vector<int> faces;
};

// Fast path (certified_level.cpp): double-precision regular triangulation whose every decision
// is certified with interval arithmetic on the exact values; the reason to fall back when a
// certificate is uncertain (degenerate or nearly degenerate input): `exact_level` decides then.
Certified<LevelCells> certified_level(const LevelInput& in);

// Exact path: CGAL Epeck throughout (lazy exact rationals).
LevelCells exact_level(const LevelInput& in);

struct KSetCell {
  std::vector<int> sites;  // T, ascending
  Points polygon;          // exact vertices rounded to double, ccw, no collinear vertices
  // area and centroid of the exact polygon, for cells too small for the rounded one
  std::optional<std::pair<double, Vec2>> moments;
  // Certified: every cell in `adjacency` shares an edge of positive length with this one (no
  // cell touches it at a point only). False when unknown.
  bool edges_certified = false;
  // Q not convex (region_cut.hpp): the pieces of V(T) ∩ Q and, for a cell cut by Q's boundary
  // (polygon then empty), their triangles
  std::vector<CellPiece> pieces;
  std::vector<Points> triangles;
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

// How the levels of a build were decided (public: OrderKBuilder::last_stats).
using BuildStats = OrderKBuildStats;

struct KSetResult {
  std::vector<KSetCell> cells;  // sorted lexicographically by T
  std::vector<std::vector<int>> adjacency;  // per cell: the cells its closure touches, ascending
  BuildStats stats;
};

// How a build runs. The result does not depend on `parallel`; the split (region_split.hpp)
// changes only the rounding of the joined cells' vertices.
struct BuildSettings {
  Parallelism parallel{};
  bool force_exact = false;  // skip the certified fast path (tests compare the two)
  int split_min_sites = config::split_build_min_sites;  // builds of at least this many are split
  std::optional<double> split_at;  // where to split (default: the sites' median)
};

// What one build hands to the next (OrderKBuilder): all may be null, none changes the result.
struct BuildReuse {
  const BuildStructure* warm_start = nullptr;  // an earlier build's triangulations, tried first
  BuildStructure* record = nullptr;            // receives this build's
  KSetResult* storage = nullptr;               // an earlier result whose capacity the result takes
};

}  // namespace hovcov::detail
