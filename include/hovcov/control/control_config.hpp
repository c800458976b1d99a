// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Sizes that decide when the per-agent loops of the control module run in parallel (same
/// `hovcov::config` namespace as hovcov/config.hpp, so that no literal hides in the algorithm).
/// They change the speed only: every agent writes its own slot, so the results are the same.

namespace hovcov::config {

/// Below this many agents the controller's loops (velocities, separation term, minimum
/// separation, projection onto Q) run on the calling thread: a parallel_for costs more.
inline constexpr int control_parallel_min_agents = 2048;

/// Agents per task in those loops once they run in parallel.
inline constexpr int control_parallel_grain = 512;

/// The largest ControllerOptions::tracking_terms.
inline constexpr int max_tracking_terms = 8;

/// Central-difference step of the tracking law's Jacobian products, times the region's diameter
/// over the largest entry of the direction.
inline constexpr double tracking_jacobian_step = 1e-5;

}  // namespace hovcov::config
