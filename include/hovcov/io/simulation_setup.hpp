// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The library options a loaded scenario describes for `control::simulate`: what a program that
/// loads a scenario would otherwise copy field by field from the specs.
///
/// In: a Scenario (scenario_loader.hpp) and, for the problem, its density and cost
/// (scenario_objects.hpp). Out: plain option values. `simulation.threads` is 0 (oneTBB's default)
/// and `resume` null: the caller sets them. Pure functions.
///
/// Usage:
///   const io::Scenario s = io::load_scenario(path);
///   const auto phi = io::make_density(s);
///   const auto f = io::make_cost(s);
///   const io::SimulationSetup setup = io::simulation_setup(s);
///   control::simulate(io::make_problem(s, *phi, *f), s.agents.positions, setup.integrator,
///                     setup.simulation, observer);
#include "hovcov/control/events.hpp"
#include "hovcov/control/simulation.hpp"
#include "hovcov/cost/cost_function.hpp"
#include "hovcov/density/density.hpp"
#include "hovcov/io/scenario.hpp"

namespace hovcov::io {

/// `controller:` as control options (law, gain, saturation, separation).
control::ControllerOptions controller_options(const ControllerSpec& spec);

/// `agents.dynamics:` as the agent model (limits left out are none, +inf).
control::AgentDynamics agent_dynamics(const DynamicsSpec& spec);

/// `integrator:` as integrator options (method, dt, t_end, tolerance, the stall rule).
control::IntegratorOptions integrator_options(const IntegratorSpec& spec);

/// Everything `control::simulate` takes from a scenario besides the problem.
struct SimulationSetup {
  control::ControllerOptions controller;  ///< `controller:` (also in make_problem)
  control::IntegratorOptions integrator;  ///< `integrator:`
  /// `controller.mode`, `controller.neighbours`, `quadrature.tolerance`; threads 0, resume null.
  control::SimulationOptions simulation;
};

/// The options of `scenario` (see the file comment).
SimulationSetup simulation_setup(const Scenario& scenario);

/// `events:` as the library's events: per entry its leaves, then its arrivals (so the arrivals
/// take the ids n, n+1, ... in file order, as the scenario's ids say).
std::vector<control::AgentEvent> agent_events(const Scenario& scenario);

/// Every agent id's first position: the initial agents' (ids 0..n-1), then each arrival's point
/// in file order (ids n, n+1, ...), as agent_events numbers them.
Points first_positions(const Scenario& scenario);

/// The problem (Q, k, phi, f, controller, agent model) of `scenario`; `density` and `cost` are borrowed and
/// must outlive its use (normally make_density(scenario) and make_cost(scenario)).
control::Problem make_problem(const Scenario& scenario, const Density& density, const CostFunction& cost);

}  // namespace hovcov::io
