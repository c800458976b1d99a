// SPDX-License-Identifier: GPL-3.0-or-later
// simulate() for Python: the library's closed loop (control::simulate) for every law: the
// built-in ones, or a Python control law as a control::VelocityLaw that takes the GIL per call; a
// FunctionDensity is evaluated in batches through SimulationOptions::evaluator; a recording
// observer in C++ (no Python per step unless the user gives an observer); the Trajectory class.
#include <pybind11/stl.h>

#include <chrono>
#include <optional>

#include "arrays.hpp"
#include "bindings.hpp"
#include "hovcov/config.hpp"
#include "hovcov/error.hpp"

namespace hovcov::python {

namespace {

// Keeps every `every`-th step and the last one (as `hovcov-sim run` writes trajectory.csv),
// with the agents' velocities and, for unicycles, their headings.
class Recorder {
 public:
  Recorder(Trajectory& out, long every, bool record) : out_(out), every_(every), record_(record) {}
  void step(const control::StepState& s) {
    if (!record_) return;
    Row row{s.t, s.positions, s.velocities, s.headings ? *s.headings : std::vector<double>{},
            s.H, s.gradient_norm, s.min_separation};
    if (s.step % every_ == 0) {
      add(std::move(row));
      pending_.reset();
    } else {
      pending_ = std::move(row);
    }
  }
  void finish() {
    if (pending_) add(std::move(*pending_));
    pending_.reset();
  }

 private:
  struct Row {
    double t;
    Points p, v;
    std::vector<double> theta;
    double H, g, sep;
  };
  void add(Row r) {
    out_.t.push_back(r.t);
    out_.positions.push_back(std::move(r.p));
    out_.velocities.push_back(std::move(r.v));
    out_.headings.push_back(std::move(r.theta));
    out_.H.push_back(r.H);
    out_.grad_norm.push_back(r.g);
    out_.min_separation.push_back(r.sep);
  }
  Trajectory& out_;
  long every_;
  bool record_;
  std::optional<Row> pending_;
};

// The user's observer: called with the GIL; False stops the run, None or True goes on.
bool call_observer(const py::object& observer, const control::StepState& s) {
  py::gil_scoped_acquire gil;
  py::object evaluation = py::none();
  if (s.evaluation != nullptr && s.diagram != nullptr) {
    evaluation = py::cast(PyEvaluation{std::make_shared<const coverage::Evaluation>(*s.evaluation),
                                       std::make_shared<const OrderKDiagram>(*s.diagram)});
  }
  if (PyErr_CheckSignals() != 0) throw py::error_already_set();  // Ctrl-C (main thread only)
  const py::object r = observer(s.t, points_array(s.positions), evaluation);
  return r.is_none() || PyObject_IsTrue(r.ptr()) == 1;
}

// A Python control law fn(t, positions, evaluation) -> (n, 2) as a library law: called on the
// thread that runs control::simulate, with the GIL taken for the call. The evaluation handed to
// Python owns copies of the diagram and evaluation (Python may keep it past the call).
class PythonLaw final : public control::VelocityLaw {
 public:
  explicit PythonLaw(py::object fn) : fn_(std::move(fn)) {}
  Points velocities(const control::LawInput& in) const override {
    auto d = std::make_shared<const OrderKDiagram>(in.diagram);
    auto e = std::make_shared<const coverage::Evaluation>(in.evaluation);
    py::gil_scoped_acquire gil;
    const py::object v = fn_(in.t, points_array(in.positions), PyEvaluation{std::move(e), std::move(d)});
    Points out = to_points(v, "controller: the returned velocities");
    if (out.size() != in.positions.size()) {
      throw InvalidInput("controller: the returned velocities: expected shape (" +
                         std::to_string(in.positions.size()) + ", 2), got (" + std::to_string(out.size()) + ", 2)");
    }
    return out;
  }

 private:
  py::object fn_;
};

}  // namespace

Trajectory run_simulation(const SimulationRequest& q) {
  if (q.every < 1) throw InvalidInput("every = " + std::to_string(q.every) + " must be >= 1");
  if (q.options.threads < 0) throw InvalidInput("simulate: threads must be >= 0");
  const bool own_loop = !q.controller_fn.is_none() || is_function_density(*q.density);
  if (own_loop && q.options.mode == control::Mode::decentralised) {
    throw InvalidInput(q.controller_fn.is_none()
                           ? "simulate: a FunctionDensity runs in centralised mode only"
                           : "simulate: a Python controller runs in centralised mode only");
  }
  Trajectory out;
  out.threads = q.options.threads;
  out.model = q.dynamics.model;
  Recorder recorder(out, q.every, q.record);
  const bool has_observer = !q.observer.is_none();
  // Ctrl-C: Python runs its signal handlers on the main thread only, and only when asked. A run
  // on the main thread asks once per step (taking the GIL there is uncontended in practice); a
  // KeyboardInterrupt then ends the run like any exception of a callback.
  const py::module_ threading = py::module_::import("threading");
  const bool main_thread = threading.attr("main_thread")().attr("ident").cast<unsigned long long>() ==
                           threading.attr("get_ident")().cast<unsigned long long>();
  const control::Observer observer = [&](const control::StepState& s) {
    recorder.step(s);
    if (main_thread && !has_observer) {
      py::gil_scoped_acquire gil;
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    }
    return has_observer ? call_observer(q.observer, s) : true;
  };
  std::optional<PythonLaw> law;
  control::Problem problem{q.region, q.order, q.density.get(), q.cost.get(), q.controller};
  if (!q.controller_fn.is_none()) problem.law = &law.emplace(q.controller_fn);
  problem.dynamics = q.dynamics;
  problem.free_space = q.free_space;
  problem.density_over_time = q.density_over_time.get();
  control::SimulationOptions options = q.options;
  if (is_function_density(*q.density)) options.evaluator = &evaluate_without_gil;  // batched phi
  const auto start = std::chrono::steady_clock::now();
  {
    py::gil_scoped_release release;
    out.result = control::simulate(problem, q.initial, q.integrator, options, observer);
  }
  out.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  recorder.finish();
  return out;
}

namespace {

control::Method method_of(const std::string& name) {
  if (name == "euler") return control::Method::euler;
  if (name == "rk4") return control::Method::rk4;
  if (name == "dopri5") return control::Method::dopri5;
  throw InvalidInput("method: unknown integrator '" + name + "' (expected euler, rk4 or dopri5)");
}

std::optional<control::Separation> separation_of(const py::handle& s) {
  if (s.is_none()) return std::nullopt;
  control::Separation out;
  if (py::isinstance<py::dict>(s)) {
    const py::dict d = py::reinterpret_borrow<py::dict>(s);
    for (const auto& [key, value] : d) {
      const std::string k = py::str(key);
      if (k == "radius") {
        out.radius = to_finite(value, "separation: radius");
      } else if (k == "gain") {
        out.gain = to_finite(value, "separation: gain");
      } else {
        throw InvalidInput("separation: unknown key '" + k + "' (expected radius, gain)");
      }
    }
    return out;
  }
  if ((py::isinstance<py::tuple>(s) || py::isinstance<py::list>(s)) && py::len(s) == 2) {
    const py::sequence seq = py::reinterpret_borrow<py::sequence>(s);
    return control::Separation{to_finite(seq[0], "separation: radius"), to_finite(seq[1], "separation: gain")};
  }
  throw py::type_error("separation: expected None, (radius, gain) or {'radius': r, 'gain': g}");
}

py::object simulate_py(const py::handle& positions, const py::handle& region, const py::handle& k,
                       const py::handle& density, const py::handle& cost, const py::handle& controller,
                       const py::handle& gain, const py::handle& max_speed, const py::handle& separation,
                       const std::string& method, const py::handle& dt, const py::handle& t_end,
                       const py::handle& tolerance, const py::handle& max_steps, const py::handle& threads,
                       const std::string& mode, const py::handle& observer, const py::handle& every,
                       const py::handle& rel_tol, bool record, const py::handle& dynamics) {
  const Region shape = to_region(region, "region");
  SimulationRequest q{shape.hull()};
  if (!shape.is_convex()) q.free_space = shape;  // the diagram cut to Q, agents kept in it
  q.dynamics = to_dynamics(dynamics);
  q.initial = to_points(positions, "positions");
  q.order = to_int(k, "k");
  q.density = to_density(density);
  q.cost = to_cost(cost);
  if (py::isinstance<py::str>(controller)) {
    const std::string law = py::str(controller);
    if (law == "gradient") {
      q.controller.law = control::Law::gradient;
    } else if (law == "centroid") {
      q.controller.law = control::Law::centroid;
    } else {
      throw InvalidInput("controller: unknown law '" + law + "' (expected 'gradient', 'centroid' or a callable)");
    }
  } else if (PyCallable_Check(controller.ptr())) {
    q.controller_fn = py::reinterpret_borrow<py::object>(controller);
  } else {
    throw py::type_error("controller: expected 'gradient', 'centroid' or a callable fn(t, positions, evaluation)");
  }
  q.controller.gain = to_finite(gain, "gain");
  if (!max_speed.is_none()) q.controller.max_speed = to_finite(max_speed, "max_speed");
  q.controller.separation = separation_of(separation);
  q.integrator.method = method_of(method);
  q.integrator.dt = to_finite(dt, "dt");
  q.integrator.t_end = to_finite(t_end, "t_end");
  q.integrator.tolerance = to_finite(tolerance, "tolerance");
  if (!max_steps.is_none()) q.integrator.max_steps = to_int(max_steps, "max_steps");
  q.options.threads = to_int(threads, "threads");
  if (mode == "centralised" || mode == "centralized") {
    q.options.mode = control::Mode::centralised;
  } else if (mode == "decentralised" || mode == "decentralized") {
    q.options.mode = control::Mode::decentralised;
  } else {
    throw InvalidInput("mode: unknown mode '" + mode + "' (expected 'centralised' or 'decentralised')");
  }
  if (!rel_tol.is_none()) q.options.evaluate.rel_tol = to_finite(rel_tol, "rel_tol");
  if (!observer.is_none() && !PyCallable_Check(observer.ptr())) {
    throw py::type_error("observer: expected a callable fn(t, positions, evaluation) or None");
  }
  q.observer = py::reinterpret_borrow<py::object>(observer);
  q.every = to_int(every, "every");
  q.record = record;
  return py::cast(run_simulation(q));
}

// (T, n, 2) from T steps of n points.
py::array_t<double> steps_array(const std::vector<Points>& rows, py::ssize_t n) {
  const auto steps = static_cast<py::ssize_t>(rows.size());
  py::array_t<double> a({steps, n, py::ssize_t{2}});
  auto w = a.mutable_unchecked<3>();
  for (py::ssize_t s = 0; s < steps; ++s) {
    for (py::ssize_t i = 0; i < n; ++i) {
      w(s, i, 0) = rows[s][i].x();
      w(s, i, 1) = rows[s][i].y();
    }
  }
  return a;
}

// (T, n) headings of a unicycle run; None for the other models.
py::object headings_array(const Trajectory& tr) {
  if (tr.model != control::AgentModel::unicycle) return py::none();
  const auto n = static_cast<py::ssize_t>(tr.result.final_positions.size());
  py::array_t<double> a({static_cast<py::ssize_t>(tr.headings.size()), n});
  auto w = a.mutable_unchecked<2>();
  for (py::ssize_t s = 0; s < a.shape(0); ++s) {
    for (py::ssize_t i = 0; i < n; ++i) w(s, i) = tr.headings[s][i];
  }
  return a;
}

py::array_t<double> positions_array(const Trajectory& tr) {
  const auto n = static_cast<py::ssize_t>(tr.positions.empty() ? tr.result.final_positions.size()
                                                                 : tr.positions.front().size());
  return steps_array(tr.positions, n);
}

py::dict summary(const Trajectory& tr) {
  if (!tr.summary_json.empty()) return py::module_::import("json").attr("loads")(tr.summary_json);
  const control::SimulationResult& r = tr.result;
  py::dict d;
  d["scenario"] = tr.scenario;
  d["H_initial"] = r.H_initial;
  d["H_final"] = r.H_final;
  d["t_final"] = r.t_final;
  d["steps"] = r.steps;
  d["rejected_steps"] = r.rejected_steps;
  d["converged"] = r.converged;
  d["max_speed_final"] = r.max_speed_final;
  d["min_separation"] = r.min_separation;
  d["interrupted"] = r.interrupted;
  d["wall_seconds"] = tr.wall_seconds;
  d["threads"] = tr.threads;
  d["version"] = config::version;
  return d;
}

}  // namespace

void bind_simulation(py::module_& m) {
  py::class_<Trajectory>(m, "Trajectory", R"doc(
A simulated run. Recorded steps (every `every`-th step and the last, T of them): t (T,),
positions (T, n, 2), H (T,), grad_norm (T,) (Euclidean norm of the whole gradient),
min_separation (T,), velocities (T, n, 2) (dp_i/dt; a double integrator's state v, the
vx,vy of trajectory.csv), theta (T, n) (unicycles' headings, trajectory.csv's theta; None for
the other models), dynamics (the model's name). The run: final_positions (n, 2), steps, converged, interrupted,
H_initial, H_final, t_final, rejected_steps, rhs_evaluations; summary, a dict with the keys of
`hovcov-sim run`'s summary.json.)doc")
      .def_property_readonly("t", [](const Trajectory& tr) { return vector_array(tr.t); })
      .def_property_readonly("positions", &positions_array)
      .def_property_readonly("velocities", [](const Trajectory& tr) {
        return steps_array(tr.velocities, static_cast<py::ssize_t>(tr.result.final_positions.size()));
      })
      .def_property_readonly("theta", &headings_array)
      .def_property_readonly("dynamics", [](const Trajectory& tr) { return std::string(control::to_string(tr.model)); })
      .def_property_readonly("H", [](const Trajectory& tr) { return vector_array(tr.H); })
      .def_property_readonly("grad_norm", [](const Trajectory& tr) { return vector_array(tr.grad_norm); })
      .def_property_readonly("min_separation", [](const Trajectory& tr) { return vector_array(tr.min_separation); })
      .def_property_readonly("final_positions", [](const Trajectory& tr) { return points_array(tr.result.final_positions); })
      .def_property_readonly("steps", [](const Trajectory& tr) { return tr.result.steps; })
      .def_property_readonly("converged", [](const Trajectory& tr) { return tr.result.converged; })
      .def_property_readonly("interrupted", [](const Trajectory& tr) { return tr.result.interrupted; })
      .def_property_readonly("H_initial", [](const Trajectory& tr) { return tr.result.H_initial; })
      .def_property_readonly("H_final", [](const Trajectory& tr) { return tr.result.H_final; })
      .def_property_readonly("t_final", [](const Trajectory& tr) { return tr.result.t_final; })
      .def_property_readonly("rejected_steps", [](const Trajectory& tr) { return tr.result.rejected_steps; })
      .def_property_readonly("rhs_evaluations", [](const Trajectory& tr) { return tr.result.rhs_evaluations; })
      .def_property_readonly("summary", &summary)
      .def("__repr__", [](const Trajectory& tr) {
        return "Trajectory(steps=" + std::to_string(tr.result.steps) + ", recorded=" +
               std::to_string(tr.t.size()) + (tr.result.converged ? ", converged" : "") + ")";
      });
  m.def("simulate", &simulate_py, py::arg("positions"), py::arg("region"), py::arg("k"),
        py::arg("density") = py::none(), py::arg("cost") = py::none(), py::arg("controller") = "gradient",
        py::arg("gain") = 1.0, py::arg("max_speed") = py::none(), py::arg("separation") = py::none(),
        py::arg("method") = "rk4", py::arg("dt") = 0.05, py::arg("t_end") = 50.0,
        py::arg("tolerance") = 1e-8, py::arg("max_steps") = py::none(), py::arg("threads") = 0,
        py::arg("mode") = "centralised", py::arg("observer") = py::none(), py::arg("every") = 1,
        py::arg("rel_tol") = py::none(), py::arg("record") = true, py::arg("dynamics") = py::none(), R"doc(
Integrates the closed loop dP/dt = controller(P) from `positions` (n, 2) in `region` at order k.

controller: 'gradient' (v = -gain dH/dp_i) or 'centroid' (v = gain (C_W_i - p_i)), with optional
max_speed saturation and separation=(radius, gain); or a callable fn(t, positions, evaluation)
returning the (n, 2) velocities (called at every right-hand side evaluation, e.g. 4 times per
rk4 step; gain, max_speed and separation are then not applied). method 'euler' | 'rk4' |
'dopri5', dt, t_end, tolerance (dopri5's error tolerance; the run also stops as converged when
the largest speed is below it), max_steps. observer(t, positions, evaluation) is called once per
step (step 0 = the initial state); returning False stops the run (interrupted). mode
'centralised' | 'decentralised' (built-in laws only; the observer's evaluation is then None).
dynamics: the agent model, None (single integrator, dP/dt = the law's command),
hovcov.Unicycle(max_speed=, max_turn_rate=, lookahead=, headings=) or
hovcov.DoubleIntegrator(max_accel=, damping=, velocities=), or a dict with the keys of a
scenario's agents.dynamics ({'type': 'unicycle', 'max_speed': 0.2, ...}); the law's command
then drives the model (docs/mathematics.md, "Agent dynamics").
Records every `every`-th step and the last. The GIL is released while the library works;
exceptions raised by the callbacks propagate unchanged.)doc");
}

}  // namespace hovcov::python
