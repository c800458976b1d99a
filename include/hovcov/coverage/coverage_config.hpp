// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Tolerances and defaults of the coverage module (same `hovcov::config` namespace as
/// hovcov/config.hpp, so that no literal hides in the algorithm).
#include <cstddef>

namespace hovcov::config {

/// Default requested relative accuracy of `coverage::evaluate` (smooth integrands).
inline constexpr double coverage_default_rel_tol = 1e-10;

/// Default cap on the elements of one cell's adaptive subdivision; reaching it leaves the cell
/// unconverged (reported in the statistics, never an exception).
inline constexpr int coverage_default_max_elements_per_cell = 20000;

/// Default degrees of the tensor Gauss-Legendre rules of the adaptive cell integration (8 x 8
/// and 11 x 11 nodes): the high rule's result is kept, |high - low| estimates the error. High
/// degrees pay off: at 1e-13 on distance costs they need ~30x fewer elements than 7/11.
inline constexpr int coverage_default_low_degree = 15;   ///< 8 x 8 nodes
inline constexpr int coverage_default_high_degree = 21;  ///< 11 x 11 nodes
/// Degree of the ladder's cheapest rule (5 x 5 nodes): the ladder is then 5, 8, 11 nodes per
/// coordinate; an element starts with 8 x 8 kept against 5 x 5 and is raised to 11 x 11 against
/// 8 x 8 only while its estimate is the largest (see rule_ladder in src/coverage/evaluate.cpp).
/// Starting lower (3: 2, 3, 5, 8, 11 nodes) is cheaper still, but a sharp integrand (the radar's
/// ring on a raster pixel) fooled its 2 x 2 / 3 x 3 pair in tests; 9 passes them all.
inline constexpr int coverage_default_start_degree = 9;

/// Site-separated integration (sum, max under a density with no closed form): a site of the
/// cell gets a fan of its own (apex at the site, signed when it is outside the piece) when it
/// lies within this many piece diameters of the piece; a farther site's terms are smooth over
/// the piece and ride on the piece's plain fan instead, where long signed triangles would
/// cancel (at rel_tol 1e-13 they left cells unconverged) and cost elements for nothing.
inline constexpr double coverage_own_fan_max_distance = 0.5;

/// Closed-form cells are cheap: below this many cells the evaluation runs on the calling thread
/// (the results are the same either way).
inline constexpr std::size_t coverage_parallel_min_closed_form_cells = 512;

/// Adaptive cells are handed to the threads in runs of at most this many consecutive cells, one
/// task each, on demand: a cell costs ~10 us to ~10 ms, so runs of ~0.3 ms keep both the task
/// overhead (~1 us) and the wait for the last run small. Results do not depend on it.
inline constexpr std::size_t coverage_adaptive_cells_per_task = 8;

/// Sums over cells (H, its error, the statistics) and maxima over agents are taken in fixed
/// chunks of this many consecutive members, the chunks then in order: a split that does not
/// depend on the thread count (bitwise identical results) yet leaves no serial pass over all
/// cells. 256 closed-form cells are ~50 us of work, well above a task's overhead.
inline constexpr std::size_t coverage_reduction_chunk = 256;

}  // namespace hovcov::config
