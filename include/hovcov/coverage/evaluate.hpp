// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// coverage::evaluate: the coverage cost H, its gradient dH/dp_i, and the masses and centroids
/// of the cells and of the W_i, for one order-k diagram, density phi and cost f.
///
/// In: an `OrderKDiagram` (sites p_0..p_{n-1}, region Q, order k), a `Density` phi, a
/// `CostFunction` f accepting k, options. Out: an `Evaluation` (docs/mathematics.md, "Cost, gradient, centroids"):
///   H           = sum over cells V(T) of  integral over V(T) of f(|q - p_t| : t in T) phi dq
///   gradient[i] = dH/dp_i = sum over T in P_i of integral over V(T) of
///                 (df/dd_i) (p_i - q)/|p_i - q| phi dq   (boundary terms cancel)
///   mass_W[i]   = M_{W_i} = integral over W_i of phi,  centroid_W[i] = C_{W_i}
///   cell_mass[c], cell_mass_centroid[c]: the same for each cell (aligned with diagram.cells()).
///
/// Methods, per (density, cost) (`Quadrature`):
///   - polygon_moments: sum_sq and a uniform density: exact polygon moments,
///     H = 1/2 sum_t c integral |q - p_t|^2, gradient_t = M (p_t - C).
///   - raster_moments: sum_sq and a raster density: exact moments of phi over the cell, same
///     formulas; whole pixels from the density's per-row prefix sums and only the pixels the
///     boundary crosses clipped (`raster_moments_about`) when the density keeps the sums
///     (`RasterDensity` does), else every pixel clipped (`for_each_raster_piece`).
///   - distance_moments: sum or max (costs linear in the distances where their order is fixed,
///     `CostFunction::linear_form`) under a uniform or raster density: the cell is cut along the
///     bisectors among its own sites (max only), and on each piece H and the gradient parts are
///     sums of c_t times the exact integrals of |q - p_t| and of its unit vector
///     (`distance_moments`), c_t = df/dd_t on the piece; masses and centroids from the exact
///     polygon moments. Under a raster the distance integrals come from the grid segments the
///     piece covers (`raster_distance_moments`, no clipping per pixel) and the moments from the
///     prefix sums when the density keeps them, else pixel piece by pixel piece. Exact up to
///     rounding (see distance_moments.hpp).
///   - adaptive: everything else. Each cell is cut along the bisectors among its own sites
///     (inside each piece the order of the k distances is fixed, so max-type costs are smooth
///     there), a raster cell is further clipped against the pixels (phi constant on each piece),
///     and each piece is fanned from a site of T lying in it when there is one. Each fan
///     triangle is integrated in its collapsed (Duffy) coordinates (s, v) in [0,1]^2,
///     q = a + s ((1-v)(b-a) + v (c-a)), with tensor Gauss-Legendre rules: the cone singularity
///     |q - p_t| at the apex is smooth in (s, v). Refinement is global per cell (as QUADPACK:
///     split the element of largest scaled error in four in (s, v)), so every element keeps the
///     apex as its collapsed side, until the estimated error |high - low| meets `rel_tol`; an element
///     first climbs a ladder of rules (`start_degree` up to the low/high pair, each raise costing
///     only the new rule) before it is split, so smooth elements stop at a cheap rule
///     (below). sum_sq with a smooth density skips
///     the cuts (its integrand is a polynomial times phi) and integrates H, mass and first
///     moment only; the gradient follows from M (p_t - C).
///     sum and max (`CostFunction::linear_form`) under a density with no closed form (a
///     mixture, a callback) are integrated site by site: on each piece where f = sum_t c_t d_t
///     (the cell for sum, its bisector pieces for max), the terms c_t |q - p_t| and
///     c_t (p_t - q)/|p_t - q| of each site are integrated over the piece's fan from p_t itself
///     (`site_fan`: signed triangles when p_t is outside the piece), where they are smooth in
///     (s, v) (the unit vector depends on v only), with v mapped by v = foot + (h/L) sinh(sigma)
///     so that the edge's near singularity (a site close to an edge's line) is resolved too; a
///     site farther than config::coverage_own_fan_max_distance piece diameters rides on
///     another fan (smooth there). Same refinement and error estimates; closed_forms = false
///     keeps the one-fan integrand above.
///
/// Accuracy (adaptive). Per cell and per quantity q (H, mass, first moment, gradient parts), the
/// estimated error is driven below rel_tol * s_q, s_q = the larger of the cell's own |q| and its
/// area share (|V|/|Q|) of the sum over cells of |q| (the first moment also has the floor
/// mass * cell diameter, the gradient |H| / cell diameter). Hence the error of H and of every M_W
/// is about rel_tol relative (at most ~2 rel_tol of the sum of |cell contributions|), and the
/// gradient's is rel_tol relative to the sum of |cell contributions| to it (a gradient that
/// cancels to ~0 at an equilibrium is accurate in that absolute sense only). `error` reports the
/// estimates, which are those of the low rule while the high rule's result is kept: the true
/// error is usually far smaller. Closed forms report 0 (exact up to rounding).
///
/// Conventions where docs/mathematics.md is silent:
///   - zero mass (phi = 0 on the cell, e.g. a black raster region): cell_mass_centroid = the
///     cell's geometric centroid; centroid_W = the area-weighted geometric centroid of W_i;
///     an agent with no cell (W_i empty: outside Q, or a higher-index coincident copy at small
///     k) gets mass_W = 0, centroid_W = p_i, gradient 0.
///   - a cell whose rounded polygon has fewer than 3 corners (narrower than the rounding) is
///     integrated by one point: its exact area times the integrand at its exact centroid.
///   - at q = p_t (measure zero) the unit vector (p_t - q)/|p_t - q| is taken as 0.
///
/// Determinism: every cell is integrated on its own (in parallel, oneTBB) into its own slot; each
/// agent's sums run over its cells in ascending cell order (agents in parallel). H, its error and
/// the statistics sum the cells in fixed chunks of config::coverage_reduction_chunk consecutive
/// cells (each in cell order, in parallel), then the chunks in order; the error maxima over agents
/// likewise. The chunks depend on the counts only, so the results are bitwise identical for any
/// number of threads.
///
/// Thread-safety: `evaluate` only reads its arguments; phi and f must allow concurrent calls
/// (their concepts require it).
#include <vector>

#include "hovcov/cost/cost_function.hpp"
#include "hovcov/coverage/coverage_config.hpp"
#include "hovcov/density/density.hpp"
#include "hovcov/geometry/vec2.hpp"
#include "hovcov/voronoi/order_k_diagram.hpp"

namespace hovcov::coverage {

/// How the cells were integrated.
enum class Quadrature {
  polygon_moments,  ///< sum_sq, uniform density: exact
  raster_moments,   ///< sum_sq, raster density: exact (prefix sums + boundary pixel clipping)
  distance_moments, ///< sum or max, uniform or raster density: exact distance integrals
  adaptive,         ///< Gauss rules on the (cut, fanned) triangles, refined to rel_tol
};

/// Options of `evaluate`.
struct EvaluateOptions {
  /// Requested relative accuracy of the adaptive quadrature (see the file comment), >= 0.
  double rel_tol = config::coverage_default_rel_tol;
  /// Worker threads: 0 = the current oneTBB arena (all cores by default, or a
  /// tbb::global_control limit); n >= 1 runs in a tbb::task_arena of n threads (1 = the calling
  /// thread only; a caller already in an arena of n threads, as a simulation step, is reused).
  int threads = 0;
  /// Use the exact closed forms where they exist; false forces the adaptive path (for tests).
  bool closed_forms = true;
  /// Degrees (per coordinate of (s, v)) of the low and high tensor Gauss-Legendre rules,
  /// 1 <= low < high <= config::max_triangle_rule_degree (n = floor(degree/2) + 1 nodes each way).
  int low_degree = config::coverage_default_low_degree;    ///< the error estimate's rule
  int high_degree = config::coverage_default_high_degree;  ///< the rule whose result is kept
  /// Degree of the cheapest rule an element starts with (1..config::max_triangle_rule_degree):
  /// elements climb a ladder of rules from it to low/high before any split (see the file
  /// comment); start_degree >= low_degree starts every element at the low/high pair.
  int start_degree = config::coverage_default_start_degree;
  int max_elements_per_cell = config::coverage_default_max_elements_per_cell;  ///< >= 1
};

/// Estimated absolute errors (0 for the closed forms).
struct ErrorEstimate {
  double H = 0.0;         ///< of H
  double mass_W = 0.0;    ///< largest over agents, of M_{W_i}
  double gradient = 0.0;  ///< largest over agents and both coordinates, of dH/dp_i
};

/// What the quadrature did.
struct IntegrationStats {
  Quadrature method = Quadrature::adaptive;  ///< closed form or adaptive
  long evaluations = 0;        ///< integrand evaluations (adaptive)
  long elements = 0;           ///< elements in the final subdivisions (adaptive)
  long pieces = 0;             ///< convex pieces integrated (after bisector and pixel cuts)
  int unconverged_cells = 0;   ///< cells that hit max_elements_per_cell
  /// @return true if every cell met rel_tol
  bool converged() const { return unconverged_cells == 0; }
};

/// The result of `evaluate`; per-agent vectors have \#n entries, per-cell \#cells (the order of
/// diagram.cells()).
struct Evaluation {
  double H = 0.0;                    ///< the coverage cost
  Points gradient;                   ///< \#n: dH/dp_i
  std::vector<double> mass_W;        ///< \#n: M_{W_i}
  Points centroid_W;                 ///< \#n: C_{W_i}
  std::vector<double> cell_H;        ///< \#cells: each cell's contribution to H
  std::vector<double> cell_mass;     ///< \#cells: integral of phi over V(T)
  Points cell_mass_centroid;         ///< \#cells: centroid of phi over V(T)
  ErrorEstimate error;               ///< estimated absolute errors
  IntegrationStats stats;            ///< method and work
};

/// H, dH/dp_i, M_W, C_W, cell masses and centroids (see the file comment).
/// @param[in] diagram  the order-k cells of the agents
/// @param[in] density  phi >= 0
/// @param[in] cost     f; must accept the diagram's order
/// @param[in] options  accuracy, threads, rules (see `EvaluateOptions`)
/// @return H, per-agent and per-cell quantities, error estimates and statistics
/// @throws InvalidInput if the cost rejects k (`check_order`), or for bad options (rel_tol < 0 or
///         NaN, threads < 0, max_elements_per_cell < 1, degrees out of range or not increasing).
Evaluation evaluate(const OrderKDiagram& diagram, const Density& density, const CostFunction& cost,
                    const EvaluateOptions& options = {});

/// "polygon_moments", "raster_moments", "distance_moments" or "adaptive".
const char* to_string(Quadrature method);

}  // namespace hovcov::coverage
