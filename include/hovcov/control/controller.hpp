// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Control laws (docs/mathematics.md, "Control laws", signs corrected), the anti-collocation term, speed
/// saturation and the rule that keeps agents in Q.
///
/// In: the agents' positions (\#n by 2), the coverage evaluation at those positions (gradient
/// dH/dp_i, centroid C_{W_i}), `ControllerOptions`. Out: the velocities dp_i/dt (\#n by 2):
///   gradient:  v_i = -gain dH/dp_i                       (any cost)
///   centroid:  v_i =  gain (C_{W_i} - p_i)               (the paper's -K(C_W - p_i) diverges)
///   + u_i      (optional anti-collocation, below)
///   then, if max_speed is set, v_i *= min(1, max_speed / |v_i|)   (direction kept).
///
/// Anti-collocation (separation) term, radius r > 0, gain g >= 0:
///   u_i = g sum_{j != i, d_ij < r} (1 - d_ij / r)^2 (p_i - p_j) / d_ij,   d_ij = |p_i - p_j|,
/// i.e. u = -grad Psi with Psi = g r / 3 sum_{pairs, d < r} (1 - d/r)^3: zero at and beyond r,
/// continuously differentiable there (so it is smooth for the ODE solvers), magnitude g per pair
/// at contact. With the gradient law the closed loop is the gradient flow of gain H + Psi.
/// Coincident agents (d_ij = 0) have no direction: the lower index is pushed along -x and the
/// higher along +x, at full strength g (a fixed, documented choice; it separates them).
/// Each u_i sums its pairs in ascending j, so the result is the same for any thread count.
///
/// Staying in Q: `project_onto` is the Euclidean projection onto the closed convex region (the
/// nearest point of Q; a point of Q is unchanged). The simulation applies it to the state after
/// every accepted step (a projected integrator); intermediate Runge-Kutta stages may lie just
/// outside Q, which the diagram and the quadrature accept. The exact gradient and centroid flows
/// never leave Q (C_{W_i} is in Q); the projection matters for the separation term pushing an agent
/// against the boundary, and for discretisation error at the boundary.
///
/// Thread-safety: pure functions; they may be called concurrently. For many agents
/// (config::control_parallel_min_agents) the per-agent loops run in parallel in the caller's
/// oneTBB arena, each agent writing its own slot: the same results for any thread count.
#include <optional>

#include "hovcov/coverage/evaluate.hpp"
#include "hovcov/geometry/convex_polygon.hpp"
#include "hovcov/geometry/vec2.hpp"

namespace hovcov::control {

/// The control law.
enum class Law {
  gradient,  ///< dp_i/dt = -gain dH/dp_i
  centroid,  ///< dp_i/dt =  gain (C_{W_i} - p_i)
  /// dp_i/dt = gain (C_{W_i} - p_i) + dC_{W_i}/dt: the centroid law with the feed-forward of a
  /// moving density (tracking.hpp); the same as `centroid` for a density that does not move.
  tracking,
};

/// The anti-collocation term (see the file comment).
struct Separation {
  double radius = 0.05;  ///< r > 0: active below this distance
  double gain = 1.0;     ///< g >= 0
};

/// The controller: law, gain, saturation, separation.
struct ControllerOptions {
  Law law = Law::gradient;              ///< gradient or centroid law
  double gain = 1.0;                    ///< kappa or K, > 0
  std::optional<double> max_speed;      ///< > 0; none: unsaturated
  std::optional<Separation> separation; ///< none: no anti-collocation term
  /// Law::tracking: terms of the Neumann series of (I - dC/dP)^-1 taken beyond the first
  /// (tracking.hpp): 0 = the local zeroth-order law, m = m Jacobian products (each two extra
  /// diagrams and evaluations), in 0..config::max_tracking_terms.
  int tracking_terms = 0;
};

/// Checks the options.
/// @param[in] options  the controller
/// @throws InvalidInput  gain <= 0 or not finite, max_speed <= 0, radius <= 0, separation gain < 0.
void validate(const ControllerOptions& options);

/// The velocity of agent i before separation and saturation: -gain gradient_i or gain (C_W_i - p_i).
/// @param[in] options     law and gain
/// @param[in] position    p_i
/// @param[in] gradient    dH/dp_i
/// @param[in] centroid_W  C_{W_i}
/// @return dp_i/dt of the law alone
Vec2 law_velocity(const ControllerOptions& options, const Vec2& position, const Vec2& gradient,
                  const Vec2& centroid_W);

/// u_i of every agent (all zero for a zero gain). Uses a uniform bucket grid of side r:
/// O(n + pairs within r).
/// @param[in] positions   \#n by 2
/// @param[in] separation  radius r and gain g
/// @return \#n by 2: u_i
Points separation_term(const Points& positions, const Separation& separation);

/// v *= min(1, max_speed / |v|) when max_speed is set.
/// @param[in] v          a velocity
/// @param[in] max_speed  the cap, or none
/// @return v, scaled down to the cap if it exceeds it
Vec2 saturate(const Vec2& v, const std::optional<double>& max_speed);

/// The full controller: law + separation (+ feed-forward), then saturation.
/// @param[in] options      the controller
/// @param[in] positions    \#n by 2
/// @param[in] evaluation   the coverage evaluation at `positions` (\#n gradients and C_W)
/// @param[in] feedforward  null, or \#n by 2 added to the law before saturation (the tracking
///                         law's dC_{W_i}/dt)
/// @return \#n by 2: dp_i/dt
Points velocities(const ControllerOptions& options, const Points& positions,
                  const coverage::Evaluation& evaluation, const Points* feedforward = nullptr);

/// The nearest point of the closed convex region (q itself when q is in Q). The result is
/// guaranteed to satisfy region.contains() (rounding outwards is corrected towards the centroid).
/// @param[in] region  Q
/// @param[in] q       any finite point
/// @return the point of Q nearest to q
Vec2 project_onto(const ConvexPolygon& region, const Vec2& q);

/// The smallest distance between two agents (0 for coincident agents, +inf for n < 2).
/// A bucket grid: O(n) for spread-out agents; exact minimum, independent of any ordering.
/// @param[in] positions  \#n by 2
/// @return min over i < j of |p_i - p_j|
double min_separation(const Points& positions);

}  // namespace hovcov::control
