#pragma once
/// @file
/// The point/vector type used throughout hovcov: a 2-vector of doubles (Eigen).
#include <Eigen/Core>
#include <vector>

namespace hovcov {

/// A point or vector of the plane, (x, y).
using Vec2 = Eigen::Vector2d;
/// A list of points, e.g. the n agent positions (#n by 2) or a polygon's vertices.
using Points = std::vector<Vec2>;

}  // namespace hovcov
