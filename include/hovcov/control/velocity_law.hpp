// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// VelocityLaw: the interface of a control law, built-in or of your own.
///
/// In (`LawInput`, one right-hand side evaluation of the closed loop): the time t, the agents'
/// positions (\#n by 2), the order-k diagram of those positions, the coverage evaluation on it
/// (H, dH/dp_i, M_{W_i}, C_{W_i}, per-cell masses), the density and cost it was made with, and
/// the agents' model state (headings of unicycles, velocities of double integrators; see
/// agent_dynamics.hpp). Out: one planar command w_i per agent (\#n by 2), which the agent model
/// turns into the state's rate:
///   single integrator:  dp_i/dt = w_i
///   unicycle:           w_i is the velocity asked of the point ahead of the wheel axis
///   double integrator:  w_i is the coverage force, u_i = w_i - damping v_i (then limited)
/// (agent_dynamics.hpp, docs/mathematics.md "Agent dynamics"). For the built-in laws w_i is
/// the paper's velocity (controller.hpp): -gain dH/dp_i or gain (C_{W_i} - p_i), plus the
/// separation term, saturated at max_speed.
///
/// Requirements on a law (the concept): `velocities` returns exactly n finite entries; it is
/// called on the thread that called `simulate`, once per right-hand side evaluation (4 times
/// per rk4 step), never concurrently for one run; it may keep state of its own only if that
/// state does not change the result (a law must be a function of its input, or rk4 and dopri5
/// integrate something else than the law). A law may throw; the exception leaves `simulate`.
/// References in `LawInput` are valid during the call only.
///
/// `simulate` uses `Problem::law` when it is set, else `BuiltinLaw(Problem::controller)`; both
/// go through the same call, so a law of one's own that computes -gain dH/dp_i gives the
/// built-in gradient law's trajectory to the last bit (apps/examples/05_custom_law.cpp).
#include <vector>

#include "hovcov/control/controller.hpp"
#include "hovcov/cost/cost_function.hpp"
#include "hovcov/coverage/evaluate.hpp"
#include "hovcov/density/density.hpp"
#include "hovcov/density/density_over_time.hpp"
#include "hovcov/voronoi/order_k_diagram.hpp"

namespace hovcov::control {

/// What a law sees at one state (see the file comment).
struct LawInput {
  double t = 0.0;                          ///< time of the state
  const Points& positions;                 ///< \#n by 2: p_i
  const OrderKDiagram& diagram;            ///< the order-k diagram of `positions`
  const coverage::Evaluation& evaluation;  ///< H, dH/dp_i, M_W, C_W at `positions`
  const Density& density;                  ///< phi at time t
  const CostFunction& cost;                ///< f
  /// Unicycles: the headings theta_i (\#n); other models: empty.
  const std::vector<double>& headings;
  /// Double integrators: the velocities v_i (\#n by 2); other models: empty.
  const Points& agent_velocities;
  /// The density over time when it moves (Problem::density_over_time), else nullptr.
  const DensityOverTime* density_over_time = nullptr;
  /// The quadrature's relative tolerance of this run (for integrals a law takes itself).
  double rel_tol = 1e-10;
};

/// A control law (see the file comment for its requirements).
class VelocityLaw {
 public:
  virtual ~VelocityLaw() = default;
  /// @param[in] in  the state and its evaluation
  /// @return \#n by 2: the command w_i of every agent
  virtual Points velocities(const LawInput& in) const = 0;

 protected:
  /// @cond INTERNAL
  VelocityLaw() = default;
  VelocityLaw(const VelocityLaw&) = default;
  VelocityLaw& operator=(const VelocityLaw&) = default;
  /// @endcond
};

/// The built-in law's commands: `control::velocities(options, positions, evaluation)`
/// (controller.hpp), with the feed-forward dC_{W_i}/dt of tracking.hpp for `Law::tracking` when
/// the density moves.
Points builtin_velocities(const ControllerOptions& options, const LawInput& in);

/// The built-in laws (gradient | centroid | tracking, + separation, saturation) as a VelocityLaw:
/// `builtin_velocities(options, in)`.
class BuiltinLaw final : public VelocityLaw {
 public:
  /// @param[in] options  the controller; @throws InvalidInput as validate(ControllerOptions)
  explicit BuiltinLaw(ControllerOptions options);
  Points velocities(const LawInput& in) const override;
  /// The options as given.
  const ControllerOptions& options() const { return options_; }

 private:
  ControllerOptions options_;
};

}  // namespace hovcov::control
