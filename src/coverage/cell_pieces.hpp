// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Cutting a convex cell along the bisectors among its own sites (internal to src/coverage).
#include <vector>

#include "hovcov/geometry/vec2.hpp"

namespace hovcov::coverage::detail {

/// Splits the convex `polygon` (ccw) by the bisector of a and b: `near_a` gets the part with
/// |q - a| <= |q - b|, `near_b` the rest. Both share the computed intersection points exactly.
/// A part of fewer than 3 corners or of no positive area comes back empty.
void split_by_bisector(const Points& polygon, const Vec2& a, const Vec2& b, Points& near_a,
                       Points& near_b);

/// The convex pieces of `polygon` cut by the bisectors of every pair of distinct positions in
/// `sites` (coincident pairs are skipped: their distances are equal everywhere). Inside each
/// piece the order of the distances to `sites` is fixed.
std::vector<Points> cut_by_bisectors(const Points& polygon, const Points& sites);

/// Twice the signed area (positive for ccw).
double twice_signed_area(const Points& polygon);

}  // namespace hovcov::coverage::detail
