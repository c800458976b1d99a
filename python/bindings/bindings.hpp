// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The pieces of the `hovcov._hovcov` extension module, one function per part of the library;
// module.cpp calls them in order (a part may use the classes an earlier one registered).
//
// Conventions every part follows: the GIL is released around library work and taken again for
// each Python callback; bad arguments raise hovcov::InvalidInput (ValueError) or
// pybind11::type_error (TypeError) with a message naming the argument; a Python exception raised
// in a callback leaves the library as pybind11::error_already_set and reaches the caller unchanged.
#include <optional>
#include <pybind11/pybind11.h>

#include <memory>

#include "hovcov/geometry/region.hpp"
#include "hovcov/coverage/evaluate.hpp"
#include "hovcov/density/density.hpp"
#include "hovcov/voronoi/order_k_diagram.hpp"

namespace hovcov::python {

namespace py = pybind11;

/// Region (Q, holes allowed) and OrderKDiagram.
void bind_geometry(py::module_& m);
/// Density classes, cost classes and evaluate().
void bind_coverage(py::module_& m);
/// Dynamics and its kinds SingleIntegrator, Unicycle, DoubleIntegrator (the agent models).
void bind_dynamics(py::module_& m);
/// simulate() with built-in or Python control laws, observers.
void bind_simulation(py::module_& m);
/// Scenario, load_scenario(), parse_scenario(), run().
void bind_scenario(py::module_& m);

/// An evaluation as Python sees it: the library's value and the diagram it was made on.
struct PyEvaluation {
  std::shared_ptr<const coverage::Evaluation> value;
  std::shared_ptr<const OrderKDiagram> diagram;
};

/// `object` as a Region (a Region instance, or any (m, 2) array-like outer ring without holes).
Region to_region(const py::handle& object, const std::string& what);
/// A Python int (not bool, not float) as an int. @throws TypeError naming `what`.
int to_int(const py::handle& object, const std::string& what);

/// The density to integrate with, for one call: a FunctionDensity's callable is wrapped so that
/// the library may call it from any thread (it takes the GIL per call).
std::shared_ptr<const Density> to_density(const py::handle& object);
/// The cost object of `object` (a Cost instance). @throws TypeError.
std::shared_ptr<const CostFunction> to_cost(const py::handle& object);

/// coverage::evaluate, called without the GIL; a FunctionDensity's callable is called in batches
/// (see coverage_bindings.cpp), with the GIL taken for each batch.
coverage::Evaluation evaluate_without_gil(const OrderKDiagram& diagram, const Density& phi,
                                          const CostFunction& cost,
                                          const coverage::EvaluateOptions& options);
/// True for a hovcov.FunctionDensity (a Python callable).
bool is_function_density(const Density& phi);
/// coverage::evaluate with the GIL released; a FunctionDensity's callable is called in batches
/// (see coverage_bindings.cpp). Call with the GIL held.
coverage::Evaluation evaluate_released(const OrderKDiagram& diagram, const py::handle& density,
                                       const CostFunction& cost,
                                       const coverage::EvaluateOptions& options);

}  // namespace hovcov::python

#include "hovcov/control/simulation.hpp"
#include "hovcov/density/density_over_time.hpp"

namespace hovcov::python {

/// Everything one simulation needs, parsed from Python arguments or a scenario.
struct SimulationRequest {
  explicit SimulationRequest(ConvexPolygon q) : region(std::move(q)) {}
  ConvexPolygon region;
  std::optional<Region> free_space;  ///< Q when it is not convex (region is then its hull)
  int order = 1;
  std::shared_ptr<const Density> density;
  std::shared_ptr<const CostFunction> cost;
  control::ControllerOptions controller;  ///< the built-in law (when controller_fn is None)
  control::AgentDynamics dynamics;        ///< the agent model (run(): agents.dynamics)
  /// A density that moves (run(): a moving gaussian_mixture), else null.
  std::shared_ptr<const DensityOverTime> density_over_time;
  py::object controller_fn = py::none();  ///< fn(t, positions, evaluation) -> (n, 2), or None
  Points initial;
  control::IntegratorOptions integrator;
  control::SimulationOptions options;
  long every = 1;        ///< record every N-th step, and the last
  py::object observer = py::none();  ///< fn(t, positions, evaluation) -> bool or None, or None
  bool record = true;    ///< keep the recorded steps (t, positions, H, ...)
};

/// The recorded steps and the result, as the Python Trajectory.
struct Trajectory {
  std::vector<double> t, H, grad_norm, min_separation;
  std::vector<Points> positions;
  std::vector<Points> velocities;             ///< dp_i/dt at each recorded step
  std::vector<std::vector<double>> headings;  ///< unicycles: theta_i at each recorded step
  control::AgentModel model = control::AgentModel::single_integrator;
  control::SimulationResult result;
  double wall_seconds = 0.0;
  int threads = 0;
  py::object scenario = py::none();  ///< the scenario's path for run(), else None
  std::string summary_json;          ///< run(): io::summary_json, as summary.json; else empty
};

/// simulate()'s `dynamics` argument: None (single integrator), a Dynamics, or a dict with the
/// keys of agents.dynamics. @throws TypeError / InvalidInput naming the parameter.
control::AgentDynamics to_dynamics(const py::handle& object);

/// Runs the request (GIL released while the library works; callbacks take it). Call with the GIL.
Trajectory run_simulation(const SimulationRequest& request);

}  // namespace hovcov::python
