// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The point/vector type used throughout hovcov: a 2-vector of doubles (Eigen).
///
/// Units are the region's: hovcov never scales coordinates. Plain values, no exceptions.
#include <Eigen/Core>
#include <vector>

namespace hovcov {

/// A point or vector of the plane, (x, y).
using Vec2 = Eigen::Vector2d;
/// A list of points, e.g. the n agent positions (n by 2, agent i at index i) or a polygon's
/// vertices.
using Points = std::vector<Vec2>;

}  // namespace hovcov
