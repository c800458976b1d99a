// SPDX-License-Identifier: GPL-3.0-or-later
// The agent models for Python's simulate(dynamics=...): Dynamics (control::AgentDynamics) and its
// three kinds SingleIntegrator, Unicycle, DoubleIntegrator, with the scenario file's parameter
// names (agents.dynamics, docs/scenario-reference.md); or a dict of those keys as in YAML.
#include <pybind11/stl.h>

#include <cmath>
#include <limits>
#include <string>

#include "arrays.hpp"
#include "bindings.hpp"
#include "hovcov/control/agent_dynamics.hpp"
#include "hovcov/error.hpp"

namespace hovcov::python {

namespace {

using control::AgentDynamics;
using control::AgentModel;

// One class per model, so that isinstance(d, hovcov.Unicycle) holds; the value is the base's.
struct SingleIntegrator : AgentDynamics {};
struct Unicycle : AgentDynamics {};
struct DoubleIntegrator : AgentDynamics {};

constexpr double none = std::numeric_limits<double>::infinity();

double limit_of(const py::handle& value, const std::string& what) {
  if (value.is_none()) return none;
  const double v = to_finite(value, "dynamics: " + what);
  if (!(v > 0.0)) throw InvalidInput("dynamics: " + what + " = " + std::to_string(v) + " must be > 0 (None: no limit)");
  return v;
}

// The library's checks (agent_dynamics.cpp) with Python's argument names; n: the count given.
void checked(const AgentDynamics& d) {
  const int n = std::max<int>({2, static_cast<int>(d.initial_headings.size()), static_cast<int>(d.initial_velocities.size())});
  try {
    control::validate(d, n);
  } catch (const InvalidInput& e) {
    std::string m = e.what();
    const std::string prefix = "agents.dynamics: ";
    if (m.rfind(prefix, 0) == 0) m = "dynamics: " + m.substr(prefix.size());
    throw InvalidInput(m);
  }
}

Unicycle make_unicycle(const py::handle& max_speed, const py::handle& max_turn_rate,
                       const py::handle& lookahead, const py::handle& headings) {
  Unicycle d;
  d.model = AgentModel::unicycle;
  d.max_speed = limit_of(max_speed, "max_speed");
  d.max_turn_rate = limit_of(max_turn_rate, "max_turn_rate");
  d.lookahead = to_finite(lookahead, "dynamics: lookahead");
  if (py::isinstance<py::sequence>(headings) || py::isinstance<py::array>(headings)) {
    d.initial_headings = to_vector(headings, "dynamics: headings");
  } else {
    d.initial_headings = {to_finite(headings, "dynamics: headings")};
  }
  checked(d);
  return d;
}

DoubleIntegrator make_double(const py::handle& max_accel, const py::handle& damping, const py::handle& velocities) {
  DoubleIntegrator d;
  d.model = AgentModel::double_integrator;
  d.max_accel = limit_of(max_accel, "max_accel");
  d.damping = to_finite(damping, "dynamics: damping");
  if (!velocities.is_none()) d.initial_velocities = to_points(velocities, "dynamics: velocities");
  checked(d);
  return d;
}

// {"type": ..., parameters...} as agents.dynamics in a scenario file.
AgentDynamics from_dict(const py::dict& spec) {
  py::dict rest;
  std::string type = "single_integrator";
  for (const auto& [key, value] : spec) {
    if (!py::isinstance<py::str>(key)) throw py::type_error("dynamics: keys must be str");
    if (std::string(py::str(key)) == "type") {
      if (!py::isinstance<py::str>(value)) throw py::type_error("dynamics: type must be a str");
      type = py::str(value);
    } else {
      rest[key] = value;
    }
  }
  auto take = [&](const char* name, py::object fallback) {
    if (!rest.contains(name)) return fallback;
    py::object v = rest[name];
    PyDict_DelItemString(rest.ptr(), name);
    return v;
  };
  AgentDynamics d;
  std::string expected;
  if (type == "single_integrator") {
    expected = "none";
  } else if (type == "unicycle") {
    d = make_unicycle(take("max_speed", py::none()), take("max_turn_rate", py::none()), take("lookahead", py::float_(0.05)),
                      take("headings", py::float_(0.0)));
    expected = "max_speed, max_turn_rate, lookahead, headings";
  } else if (type == "double_integrator") {
    d = make_double(take("max_accel", py::none()), take("damping", py::float_(1.0)), take("velocities", py::none()));
    expected = "max_accel, damping, velocities";
  } else {
    throw InvalidInput("dynamics: unknown type '" + type + "' (expected single_integrator, unicycle or double_integrator)");
  }
  if (py::len(rest) != 0) {
    throw InvalidInput("dynamics: unknown key '" + std::string(py::str(rest.begin()->first)) + "' for type " + type +
                       " (expected " + expected + ")");
  }
  return d;
}

std::string repr(const AgentDynamics& d) {
  auto num = [](double v) { return std::isinf(v) ? std::string("None") : std::string(py::repr(py::float_(v))); };
  switch (d.model) {
    case AgentModel::single_integrator: return "SingleIntegrator()";
    case AgentModel::unicycle:
      return "Unicycle(max_speed=" + num(d.max_speed) + ", max_turn_rate=" + num(d.max_turn_rate) +
             ", lookahead=" + num(d.lookahead) + ", " + std::to_string(d.initial_headings.size()) + " headings)";
    case AgentModel::double_integrator:
      return "DoubleIntegrator(max_accel=" + num(d.max_accel) + ", damping=" + num(d.damping) + ", " +
             std::to_string(d.initial_velocities.size()) + " velocities)";
  }
  return "Dynamics()";
}

py::object limit(double v) { return std::isinf(v) ? py::object(py::none()) : py::object(py::float_(v)); }

}  // namespace

control::AgentDynamics to_dynamics(const py::handle& object) {
  if (object.is_none()) return {};
  if (py::isinstance<AgentDynamics>(object)) return object.cast<AgentDynamics>();
  if (py::isinstance<py::dict>(object)) return from_dict(py::reinterpret_borrow<py::dict>(object));
  throw py::type_error("dynamics: expected None, hovcov.SingleIntegrator(), hovcov.Unicycle(...), "
                       "hovcov.DoubleIntegrator(...) or a dict like agents.dynamics, got " +
                       std::string(py::str(py::type::of(object).attr("__name__"))));
}

void bind_dynamics(py::module_& m) {
  py::class_<AgentDynamics>(m, "Dynamics", R"doc(
An agent model for simulate(dynamics=...): SingleIntegrator, Unicycle or DoubleIntegrator
(docs/mathematics.md, "Agent dynamics"). Read-only attributes: type (the scenario file's name)
and the model's parameters (None: no limit).)doc")
      .def_property_readonly("type", [](const AgentDynamics& d) { return std::string(control::to_string(d.model)); })
      .def_property_readonly("max_speed", [](const AgentDynamics& d) { return limit(d.max_speed); })
      .def_property_readonly("max_turn_rate", [](const AgentDynamics& d) { return limit(d.max_turn_rate); })
      .def_property_readonly("lookahead", [](const AgentDynamics& d) { return d.lookahead; })
      .def_property_readonly("headings", [](const AgentDynamics& d) { return vector_array(d.initial_headings); })
      .def_property_readonly("max_accel", [](const AgentDynamics& d) { return limit(d.max_accel); })
      .def_property_readonly("damping", [](const AgentDynamics& d) { return d.damping; })
      .def_property_readonly("velocities", [](const AgentDynamics& d) { return points_array(d.initial_velocities); })
      .def("__repr__", &repr);
  py::class_<SingleIntegrator, AgentDynamics>(m, "SingleIntegrator", "dp/dt = w: the paper's agents (the default).")
      .def(py::init<>());
  py::class_<Unicycle, AgentDynamics>(m, "Unicycle", R"doc(
Unicycle(*, max_speed=None, max_turn_rate=None, lookahead=0.05, headings=0.0)
State (x, y, theta); inputs v (|v| <= max_speed) and omega (|omega| <= max_turn_rate, radians per
time unit). The law's command w drives the point l = lookahead ahead of the wheel axis:
v = h.w, omega = h_perp.w / l, then clamped. headings: one initial theta for all (radians from
+x), or one per agent.)doc")
      .def(py::init(&make_unicycle), py::kw_only(), py::arg("max_speed") = py::none(),
           py::arg("max_turn_rate") = py::none(), py::arg("lookahead") = 0.05, py::arg("headings") = 0.0);
  py::class_<DoubleIntegrator, AgentDynamics>(m, "DoubleIntegrator", R"doc(
DoubleIntegrator(*, max_accel=None, damping=1.0, velocities=None)
State (p, v); u = w - damping v, scaled down to |u| <= max_accel; dp/dt = v, dv/dt = u.
velocities: (n, 2) initial velocities (None: at rest).)doc")
      .def(py::init(&make_double), py::kw_only(), py::arg("max_accel") = py::none(), py::arg("damping") = 1.0,
           py::arg("velocities") = py::none());
}

}  // namespace hovcov::python
