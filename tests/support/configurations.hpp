// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Seeded site configurations and regions for the voronoi tests: random sites, and degenerate
/// layouts (co-circular grids and circles, collinear rows, coincident sites, sites on Q's corners
/// and edges, sites outside Q) together with their 1e-12 perturbations.
///
/// Degenerate layouts are built so that the degeneracy is exact in double: coordinates are
/// multiples of a power of two near the region, so that e.g. the 12 "circle" sites really are
/// co-circular and the "collinear" sites really lie on one line.
#include <cstdint>
#include <string>
#include <vector>

#include "hovcov/geometry/vec2.hpp"

namespace hovcov::test {

enum class RegionKind { square, triangle, hexagon, sliver };

/// All four region kinds, for parameterised tests.
std::vector<RegionKind> all_region_kinds();
std::string to_string(RegionKind kind);

/// Counter-clockwise outline: unit square [0,1]^2; triangle (0,0), (1,0), (0.375, 0.875);
/// regular hexagon of circumradius 1 centred at (0.5, 0.5) (corners rounded to double);
/// sliver: the rectangle [0,1] x [0, 0.001] (aspect ratio 1000).
Points region_outline(RegionKind kind);

/// `n` sites uniform in the closed region (rejection sampling in its bounding box).
Points random_sites_in(const Points& region, int n, std::uint64_t seed);

/// Each coordinate moved by a uniform offset in [-eps, eps] times max(1, max |coordinate|).
Points perturbed(const Points& sites, double eps, std::uint64_t seed);

/// A named site configuration.
struct Layout {
  std::string name;
  Points sites;
};

/// 5x5 tensor grid over the region's bounding box (every axis-aligned rectangle of sites is
/// co-circular).
Points grid_sites(const Points& region, int per_side = 5);
/// 12 exactly co-circular sites (the integer points of radius 5, scaled by a power of two),
/// plus the circle's centre if `with_centre`.
Points circle_sites(const Points& region, bool with_centre);
/// `n` exactly collinear sites on a horizontal row through the region's middle.
Points collinear_row_sites(const Points& region, int n);
/// `n` exactly collinear sites on a diagonal (x - y constant).
Points collinear_diagonal_sites(const Points& region, int n);
/// Random sites where several locations carry two agents.
Points coincident_pair_sites(const Points& region, std::uint64_t seed);
/// Random sites where two locations carry three agents each.
Points coincident_triple_sites(const Points& region, std::uint64_t seed);
/// Q's corners, points on its edges, and two interior random points.
Points corner_and_edge_sites(const Points& region, std::uint64_t seed);
/// Half of the sites outside Q (up to 1.5 bounding-box sizes away), half inside.
Points outside_sites(const Points& region, std::uint64_t seed);
/// Every point multiplied by s (the extreme-scale tests: the partition must scale with it).
Points scaled(const Points& points, double s);

/// Every degenerate layout above for `region`, each also with a 1e-12 perturbation
/// (name suffix "+perturbed").
std::vector<Layout> degenerate_layouts(const Points& region, std::uint64_t seed);

}  // namespace hovcov::test
