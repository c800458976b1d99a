// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Tolerances and limits in one place (no magic numbers in the algorithms). Modules with
/// their own constants add them to the same `hovcov::config` namespace in their headers
/// (coverage_config.hpp, quadrature_config.hpp, ...). Compile-time constants: no exceptions,
/// safe from any thread.
#include <cstddef>

namespace hovcov::config {

/// Library version, also printed by `hovcov-sim --version`.
inline constexpr const char* version = "0.1.0";

/// Relative tolerance of `OrderKDiagram::is_valid()` for sums of areas (a check of the
/// double-precision output, not of the exact combinatorics), on top of the corners' rounding
/// (vertex_rounding_rel_precision) times the cells' perimeters.
inline constexpr double validity_area_rel_tol = 1e-9;

/// Precision requested when exact cell vertices are rounded to double: each rounded coordinate
/// is within this factor times (|coordinate| + the region's largest |coordinate|) of the exact
/// one (about 45 ulp of the region's scale); wider enclosures are computed exactly first.
inline constexpr double vertex_rounding_rel_precision = 1e-14;

/// An order-k diagram of at least this many sites is built as two overlapping halves of the
/// region, merged (two threads then build one each; see src/voronoi/region_split.hpp). The
/// halves' overlap (each triangulates its own sites, those near the other half too) costs one
/// thread about 9%.
inline constexpr int split_build_min_sites = 4096;

}  // namespace hovcov::config
