// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// integrate_closed_loop: control::simulate's centralised loop for a velocity field that the
// library's ControllerOptions cannot express: a Python control law, or a built-in law over a
// FunctionDensity (whose phi is called in batches, coverage_bindings.cpp).
//
// In: Q, the initial positions (#n by 2), IntegratorOptions, a right-hand side (positions ->
// diagram, evaluation, velocities), an observer. Out: control::SimulationResult.
// The steppers, the step times, the projection onto Q after each accepted step, the stop rule
// (max speed < tolerance, t_end, observer false, max_steps) and the observer's StepState are
// those of src/control/simulation.cpp (simulation.hpp's file comment); with the right-hand side
// of the built-in law the trajectory is the same bits as control::simulate's (a test checks it).
// Written here because control::simulate has no hook for such a field; to be replaced by one
// when the library grows it (issue 23, "control laws of your own").
#include <functional>
#include <memory>

#include "hovcov/control/simulation.hpp"

namespace hovcov::python {

/// What the right-hand side learnt at one state.
struct StateDynamics {
  std::shared_ptr<const OrderKDiagram> diagram;
  std::shared_ptr<const coverage::Evaluation> evaluation;
  Points velocities;  ///< #n by 2
};
/// dP/dt at (t, positions), with the diagram and evaluation it came from.
using RightHandSide = std::function<StateDynamics(double t, const Points& positions)>;

/// The closed loop (see the file comment). Exceptions of `rhs` and `observer` pass through.
/// @throws InvalidInput  bad integrator options, fewer than 2 agents, an agent outside Q
control::SimulationResult integrate_closed_loop(const ConvexPolygon& region, const Points& initial,
                                                const control::IntegratorOptions& integrator,
                                                const RightHandSide& rhs,
                                                const control::Observer& observer);

}  // namespace hovcov::python
