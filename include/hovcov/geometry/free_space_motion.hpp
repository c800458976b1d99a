// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// move_in_free_space: an agent's step kept in the free space Q (outside the obstacles, inside
/// the outer ring), whatever its length: no tunnelling through a wall thinner than the step.
///
/// In: the region Q, the agent's position before the step (in Q, or within `slack` of it) and
/// the position the integrator proposes. Out: where the agent ends. The straight path from
/// `from` to `to` is followed until it first leaves Q (the parts of the path between its
/// crossings with Q's boundary are tested in Q by exact predicates at their midpoints); there
/// the rest of the displacement slides along the boundary edge it met (its component along that
/// edge; at a corner, the edge that lets the agent go farther), and the slide stops in turn
/// where it would leave Q. Positions are doubles: an end point on a slanted edge may lie a
/// rounding off it, so points within `slack` (config::free_space_slack times Q's size) of Q
/// count as in Q, and a wall thinner than that is not seen. No exceptions; pure function.
#include "hovcov/geometry/region.hpp"
#include "hovcov/geometry/vec2.hpp"

namespace hovcov {

namespace config {
/// How far outside Q (relative to the outer ring's largest |coordinate|, or 1) a moved agent
/// may lie: a few roundings of a point on a slanted edge.
inline constexpr double free_space_slack = 1e-12;
}  // namespace config

/// @param[in] region  Q
/// @param[in] from    the position before the step (in Q up to the slack)
/// @param[in] to      the proposed position
/// @return the position after the step, in Q up to the slack
Vec2 move_in_free_space(const Region& region, const Vec2& from, const Vec2& to);

/// As move_in_free_space without the slide: the agent stops where its straight path first
/// leaves Q (for agents that cannot move sideways, such as unicycles).
/// @param[in] region  Q
/// @param[in] from    the position before the step (in Q up to the slack)
/// @param[in] to      the proposed position
/// @return `to` when the whole path lies in Q, else the path's last point in Q (up to the slack)
Vec2 stop_in_free_space(const Region& region, const Vec2& from, const Vec2& to);

}  // namespace hovcov
