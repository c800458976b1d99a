// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The `partition --json` document (docs/output-formats.md). Thread-safety: a pure function.
#include <string>
#include <vector>

#include "hovcov/geometry/vec2.hpp"
#include "hovcov/voronoi/order_k_diagram.hpp"

namespace hovcov::io {

/// Mass and centre of mass of one cell under the scenario's density.
struct CellMass {
  double mass = 0.0;                  ///< integral of phi over the cell
  Vec2 mass_centroid = Vec2::Zero();  ///< centroid of phi over the cell
};

/// The JSON document of `diagram`: order, region (counter-clockwise), sites, cells (sites
/// ascending, polygon counter-clockwise, area, centroid, mass, mass_centroid), neighbors (N_i).
/// Numbers are written in shortest round-trip form. One site, cell or neighbour list per line.
/// A region that is not convex: `region` is {"polygon": outer ring, "holes": [rings]} and each
/// cell has `pieces` ([{"outer": ring ccw, "holes": [rings cw]}]) instead of `polygon`.
/// @param[in] diagram  the partition.
/// @param[in] masses   one per cell (in `diagram.cells()` order), or empty for the uniform
///                     density (mass = area, mass_centroid = centroid).
/// @throws InvalidInput  if `masses` is neither empty nor one per cell.
std::string partition_json(const OrderKDiagram& diagram, const std::vector<CellMass>& masses = {});

}  // namespace hovcov::io
