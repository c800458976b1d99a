// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Agent models: how an agent's state moves under the command w_i of a control law
/// (velocity_law.hpp). docs/mathematics.md, "Agent dynamics", has the derivations.
///
/// In: the model (`AgentDynamics`), the agents' state, the commands w (\#n by 2). Out: the
/// state's rate. The state of agent i:
///   single_integrator:  p_i;                    dp/dt = w
///   unicycle:           (p_i, theta_i);         point ahead z = p + l h(theta), h = (cos, sin):
///                         v     = clamp(h . w,             -max_speed,     max_speed)
///                         omega = clamp(h_perp . w / l,    -max_turn_rate, max_turn_rate)
///                         dp/dt = v h(theta),  dtheta/dt = omega
///                       (h_perp = (-sin, cos); unclamped, dz/dt = w exactly: the near-identity
///                       diffeomorphism / point-offset feedback linearisation, Olfati-Saber 2002,
///                       as the Robotarium maps single-integrator commands to unicycles).
///                       The velocity is along the heading by construction and inside the limits.
///   double_integrator:  (p_i, v_i);             u = w - damping v, then u *= min(1, max_accel/|u|)
///                         dp/dt = v,  dv/dt = u
///
/// What is guaranteed (exact flow; tests check each on the integrated runs):
///   - single integrator, gradient law: H non-increasing (a gradient flow).
///   - unicycle, gradient law w = -gain dH/dp (H measured at the wheel axis p): dH/dt =
///     v (h . grad H), and v has the sign of h . w = -gain h . grad H (clamping keeps the sign),
///     so dH/dt = -|v| |h . grad H| <= 0 for any limits: H is non-increasing and settles.
///   - double integrator, gradient law, no acceleration limit: E = gain H + 1/2 sum |v_i|^2 is
///     non-increasing (dE/dt = -damping sum |v_i|^2); H itself need not be monotone.
///     With max_accel the acceleration is inside the limit but E may rise.
///
/// State layout in the integrator (simulation.hpp): x_0, y_0, ..., x_{n-1}, y_{n-1}, then the
/// model's extra entries: theta_0..theta_{n-1} (unicycle) or vx_0, vy_0, ... (double integrator).
/// The single integrator has none, so its state and trajectory are those of before the models.
#include <limits>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "hovcov/geometry/vec2.hpp"

namespace hovcov::control {

/// The agent model.
enum class AgentModel {
  single_integrator,  ///< dp/dt = w (the paper's agents)
  unicycle,           ///< (p, theta), inputs v and omega
  double_integrator,  ///< (p, v), input an acceleration
};

/// "single_integrator", "unicycle", "double_integrator" (as scenario files name them).
std::string_view to_string(AgentModel model);

/// A model and its parameters (see the file comment).
struct AgentDynamics {
  AgentModel model = AgentModel::single_integrator;  ///< which model
  /// Unicycle: |v| limit, > 0 (default none).
  double max_speed = std::numeric_limits<double>::infinity();
  /// Unicycle: |omega| limit, > 0 (default none).
  double max_turn_rate = std::numeric_limits<double>::infinity();
  /// Unicycle: l > 0, the distance of the controlled point ahead of the wheel axis.
  double lookahead = 0.05;
  /// Unicycle: initial headings theta_i (radians); empty = all 0, one entry = all the same.
  std::vector<double> initial_headings;
  /// Double integrator: |u| limit, > 0 (default none).
  double max_accel = std::numeric_limits<double>::infinity();
  /// Double integrator: damping >= 0 in u = w - damping v.
  double damping = 1.0;
  /// Double integrator: initial velocities (\#n by 2); empty = all at rest.
  Points initial_velocities;
};

/// Checks the parameters for n agents.
/// @throws InvalidInput naming the parameter: a limit <= 0 or NaN, lookahead <= 0 or not
///         finite, damping < 0 or not finite, initial headings or velocities of a wrong count or
///         not finite.
void validate(const AgentDynamics& dynamics, int n);

/// Entries of the state per agent beyond its position: 0, 1 (theta) or 2 (v).
int extra_per_agent(AgentModel model);

/// The initial extra state (the layout of the file comment) for n agents.
Eigen::VectorXd initial_extra_state(const AgentDynamics& dynamics, int n);

/// What the model does with one set of commands at one state.
struct ModelRate {
  Eigen::VectorXd rate;  ///< d/dt of the whole state (2n + extra entries)
  Points velocities;     ///< \#n by 2: dp_i/dt
  /// Unicycle: (v_i, omega_i); double integrator: u_i (the acceleration); single: empty.
  Points inputs;
  double max_rate = 0.0;  ///< the stop rule's speed: max_i |rate of agent i| (file comment)
};

/// The state's rate (see the file comment).
/// @param[in] dynamics  the model
/// @param[in] state     the whole state (2n + extra entries)
/// @param[in] commands  \#n by 2: w_i
/// @return the rate, dp/dt, the inputs and the stop rule's speed. The stop rule's speed of agent
///         i is |dp_i/dt| (single), |(dp_i/dt, l dtheta_i/dt)| (unicycle), |(v_i, u_i)| (double).
ModelRate model_rate(const AgentDynamics& dynamics, const Eigen::VectorXd& state,
                     const Points& commands);

}  // namespace hovcov::control
