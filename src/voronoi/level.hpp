#pragma once
// Internal: one level j of the k-set construction. Candidates are j-sets of site locations; a
// level decides which have a cell of positive area in Q and, at the final level, the cells'
// polygons and which cells touch.
#include <initializer_list>
#include <iterator>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "hovcov/geometry/vec2.hpp"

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

struct LevelInput {
  const Locations& locations;
  const Candidates& candidates;
  const Points& region;   // ccw, validated
  bool final_level;       // polygons and touching pairs are wanted
  bool parallel = false;  // may use oneTBB (in the caller's arena); the result is the same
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
  // true neighbour cells (empty_circle_neighbors). 0 when unknown.
  std::vector<char> interior;
  // LevelInput::record: the finite faces as in LevelStructure; empty when not recordable.
  std::vector<int> faces;
};

// Fast path: double-precision regular triangulation whose every decision is certified with
// interval arithmetic on the exact values; nullopt when a certificate is uncertain (degenerate
// or nearly degenerate input), and then `exact_level` decides.
std::optional<LevelCells> certified_level(const LevelInput& in, const char*& fallback_reason);

// Exact path: CGAL Epeck throughout (lazy exact rationals).
LevelCells exact_level(const LevelInput& in);

}  // namespace hovcov::detail
