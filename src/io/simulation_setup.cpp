// SPDX-License-Identifier: GPL-3.0-or-later
// The scenario's specs as control options (simulation_setup.hpp).
#include "hovcov/io/simulation_setup.hpp"

namespace hovcov::io {

control::ControllerOptions controller_options(const ControllerSpec& spec) {
  control::ControllerOptions c;
  c.law = spec.type == ControllerType::gradient ? control::Law::gradient : control::Law::centroid;
  c.gain = spec.gain;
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

control::Problem make_problem(const Scenario& scenario, const Density& density, const CostFunction& cost) {
  const Region q = scenario.region_shape();
  control::Problem problem{q.hull(), scenario.order, &density, &cost, controller_options(scenario.controller), {}};
  if (!q.is_convex()) problem.free_space = q;
  return problem;
}

}  // namespace hovcov::io
