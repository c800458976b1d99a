// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Internal: exact (Epeck) weighted points of candidates, and exact clipping of Q by power
// half-planes. Shared by the exact and the certified level.
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

#include <optional>
#include <span>
#include <vector>

#include "level.hpp"
#include "tagged_clip.hpp"

namespace hovcov::detail {

using Epeck = CGAL::Epeck;
using EFT = Epeck::FT;
using EPoint = Epeck::Point_2;
using EWPoint = Epeck::Weighted_point_2;

// Exact weighted points s_T = sum p_t, w_T = |s_T|^2 - j sum |p_t|^2, built on demand.
class ExactWeights {
 public:
  explicit ExactWeights(const LevelInput& in);
  const EWPoint& operator()(int c);
  // Q scaled by j, exact.
  const std::vector<EPoint>& scaled_region() const { return scaled_region_; }
  int j() const { return j_; }

 private:
  const LevelInput& in_;
  int j_;
  std::vector<EFT> x_, y_;
  std::vector<std::optional<EWPoint>> cache_;
  std::vector<EPoint> scaled_region_;
};

struct TaggedVertex {
  EPoint p;
  Tags tags;
};

// The point where two crossing (not parallel) lines meet, exact.
EPoint crossing_point(const Epeck::Line_2& l1, const Epeck::Line_2& l2);

// Q ∩ { pow(., c) <= pow(., u) for every u in neighbors }, exact, in scaled coordinates, each
// vertex tagged with the lines through it (see Tags). Empty when the
// intersection has no interior.
std::vector<TaggedVertex> clip_power_cell(ExactWeights& w, int c, std::span<const int> neighbors);

// True when the exact convex polygon has positive area.
bool has_positive_area(const std::vector<EPoint>& poly);

// Rounded to double within config::vertex_rounding_rel_precision * (|v| + scale), from the
// interval approximation when it is tight enough, else from the exact value.
double round_exact(const EFT& v, double scale);

// Corners only (vertices in the middle of a straight edge dropped), rounded and unscaled by j;
// `scale` is the region's largest |coordinate|.
Points round_polygon(const std::vector<EPoint>& poly, int j, double scale);

// Stores candidate c's final polygon (rounded, consecutive duplicates merged) into `out`, and
// its exact area and centroid when the rounded polygon cannot give them to about 1e-3 relative
// (cells within ~1e3 rounding units of degenerate).
void finish_final_cell(LevelCells& out, int c, const std::vector<EPoint>& exact, int j, double scale);

// True when a rounded polygon's area is within ~1e3 rounding units (of corners rounded as
// round_exact does, for a region of largest |coordinate| `scale`) of zero, times its perimeter:
// its area and centroid are then to be taken from the exact corners.
bool too_thin_for_rounding(const Points& poly, double scale);

// The region's largest |coordinate|.
double region_scale(const Points& region);

}  // namespace hovcov::detail
