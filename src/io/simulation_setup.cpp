// SPDX-License-Identifier: GPL-3.0-or-later
// The scenario's specs as control options (simulation_setup.hpp).
#include "hovcov/io/simulation_setup.hpp"

#include <limits>

namespace hovcov::io {

control::ControllerOptions controller_options(const ControllerSpec& spec) {
  control::ControllerOptions c;
  switch (spec.type) {
    case ControllerType::gradient: c.law = control::Law::gradient; break;
    case ControllerType::centroid: c.law = control::Law::centroid; break;
    case ControllerType::tracking: c.law = control::Law::tracking; break;
  }
  c.gain = spec.gain;
  c.tracking_terms = spec.tracking_terms;
  c.max_speed = spec.max_speed;
  if (spec.separation) c.separation = control::Separation{spec.separation->radius, spec.separation->gain};
  return c;
}

control::IntegratorOptions integrator_options(const IntegratorSpec& spec) {
  control::IntegratorOptions in;
  switch (spec.method) {
    case IntegratorMethod::euler: in.method = control::Method::euler; break;
    case IntegratorMethod::rk4: in.method = control::Method::rk4; break;
    case IntegratorMethod::dopri5: in.method = control::Method::dopri5; break;
  }
  in.dt = spec.dt;
  in.t_end = spec.t_end;
  in.tolerance = spec.tolerance;
  in.stall_window = spec.stall_window;
  in.stall_rel_change = spec.stall_rel_change;
  return in;
}

SimulationSetup simulation_setup(const Scenario& scenario) {
  SimulationSetup setup;
  setup.controller = controller_options(scenario.controller);
  setup.integrator = integrator_options(scenario.integrator);
  setup.simulation.mode = scenario.controller.mode == ControlMode::decentralised
                              ? control::Mode::decentralised
                              : control::Mode::centralised;
  setup.simulation.neighbours = scenario.controller.neighbours == NeighbourSet::paper
                                    ? control::NeighbourRule::paper
                                    : control::NeighbourRule::two_hop;
  setup.simulation.evaluate.rel_tol = scenario.quadrature.tolerance;
  return setup;
}

control::AgentDynamics agent_dynamics(const DynamicsSpec& spec) {
  control::AgentDynamics d;
  constexpr double none = std::numeric_limits<double>::infinity();
  switch (spec.type) {
    case DynamicsType::single_integrator: d.model = control::AgentModel::single_integrator; break;
    case DynamicsType::unicycle: d.model = control::AgentModel::unicycle; break;
    case DynamicsType::double_integrator: d.model = control::AgentModel::double_integrator; break;
  }
  d.max_speed = spec.max_speed.value_or(none);
  d.max_turn_rate = spec.max_turn_rate.value_or(none);
  d.lookahead = spec.lookahead;
  d.initial_headings = spec.headings;
  d.max_accel = spec.max_accel.value_or(none);
  d.damping = spec.damping;
  d.initial_velocities = spec.velocities;
  return d;
}

std::vector<control::AgentEvent> agent_events(const Scenario& scenario) {
  std::vector<control::AgentEvent> out;
  for (const EventSpec& e : scenario.events) {
    for (int id : e.leave) out.push_back({e.t, control::AgentEvent::Kind::leave, id, Vec2::Zero()});
    for (const Vec2& p : e.arrive) out.push_back({e.t, control::AgentEvent::Kind::arrive, 0, p});
  }
  return out;
}

Points first_positions(const Scenario& scenario) {
  Points out = scenario.agents.positions;
  for (const EventSpec& e : scenario.events) out.insert(out.end(), e.arrive.begin(), e.arrive.end());
  return out;
}

control::Problem make_problem(const Scenario& scenario, const Density& density, const CostFunction& cost) {
  const Region q = scenario.region_shape();
  control::Problem p{q.hull(), scenario.order, &density, &cost, controller_options(scenario.controller)};
  p.dynamics = agent_dynamics(scenario.agents.dynamics);
  if (!q.is_convex()) p.free_space = q;
  return p;
}

}  // namespace hovcov::io
