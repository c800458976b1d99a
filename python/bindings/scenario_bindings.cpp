// SPDX-License-Identifier: GPL-3.0-or-later
// Scenario, load_scenario(), parse_scenario() and run() for Python. A Scenario keeps the YAML
// text it was parsed from and its overrides, so that further overrides apply to the same text
// (the library's io::parse_scenario, as `--set`) and it pickles as (text, path, overrides) for
// Dask workers.
#include <pybind11/stl.h>

#include <tbb/task_arena.h>

#include <fstream>
#include <sstream>

#include "arrays.hpp"
#include "bindings.hpp"
#include "hovcov/error.hpp"
#include "hovcov/io/error.hpp"
#include "hovcov/io/scenario_loader.hpp"
#include "hovcov/io/scenario_objects.hpp"
#include "hovcov/io/simulation_setup.hpp"
#include "hovcov/io/scenario_yaml.hpp"
#include "hovcov/io/summary_json.hpp"

namespace hovcov::python {

namespace {

using Overrides = std::vector<io::Override>;

struct PyScenario {
  io::Scenario value;
  std::string yaml;  // the text it was parsed from, before value.overrides
};

std::string path_string(const py::handle& path, const std::string& what) {
  const py::module_ os = py::module_::import("os");
  if (!py::isinstance<py::str>(path) && !py::hasattr(path, "__fspath__")) {
    throw py::type_error(what + ": expected a path (str or os.PathLike), got " +
                         std::string(py::str(py::type::of(path).attr("__name__"))));
  }
  return py::str(os.attr("fsdecode")(path));
}

Overrides overrides_of(const py::handle& overrides) {
  Overrides out;
  if (overrides.is_none()) return out;
  if (!py::isinstance<py::dict>(overrides)) {
    throw py::type_error("overrides: expected a dict {dotted key: value}");
  }
  const py::module_ json = py::module_::import("json");
  for (const auto& [key, value] : py::reinterpret_borrow<py::dict>(overrides)) {
    if (!py::isinstance<py::str>(key)) throw py::type_error("overrides: keys must be str (dotted scenario keys)");
    py::object v = py::reinterpret_borrow<py::object>(value);
    if (py::isinstance<py::array>(v)) v = v.attr("tolist")();
    std::string text;
    try {
      text = py::str(json.attr("dumps")(v, py::arg("allow_nan") = false));
    } catch (const py::error_already_set& e) {
      throw py::type_error("overrides: the value of '" + std::string(py::str(key)) +
                           "' is not a plain number, string, bool, list or dict");
    }
    const std::string k = py::str(key);
    out.push_back(io::Override{k, text, "overrides['" + k + "'] = " + text});
  }
  return out;
}

// `yaml` parsed with `before`, then `more`, applied in order (a later key wins).
PyScenario parse_with(const std::string& yaml, const std::string& path, Overrides before,
                      const Overrides& more = {}) {
  before.insert(before.end(), more.begin(), more.end());
  return PyScenario{io::parse_scenario(yaml, path, before), yaml};
}

PyScenario load_py(const py::handle& file, const py::handle& overrides) {
  const std::string path = path_string(file, "load_scenario");
  const Overrides o = overrides_of(overrides);
  py::gil_scoped_release release;
  io::load_scenario(path);  // the library's own checks and messages, the file's locations
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in && !in.eof()) throw io::IoError(path, "cannot read the file");
  return parse_with(text.str(), path, o);
}

PyScenario with_overrides(const PyScenario& s, const py::handle& overrides) {
  return parse_with(s.yaml, s.value.source.string(), s.value.overrides, overrides_of(overrides));
}

PyScenario scenario_of(const py::handle& s_or_path) {
  if (py::isinstance<PyScenario>(s_or_path)) return s_or_path.cast<PyScenario>();
  return load_py(s_or_path, py::none());
}

py::object run_py(const py::handle& s_or_path, const py::handle& threads, const py::handle& observer,
                  bool record, const py::handle& overrides) {
  PyScenario sc = scenario_of(s_or_path);
  if (!overrides.is_none()) sc = with_overrides(sc, overrides);
  const io::Scenario& s = sc.value;
  if (!s.events.empty()) {  // not silently a run without them
    throw InvalidInput("hovcov.run: scenario events (agents that leave or arrive) are not supported here yet: "
                       "run it with hovcov-sim run, whose agents.csv says who was present when");
  }
  const Region shape = s.region_shape();
  SimulationRequest q{shape.hull()};
  if (!shape.is_convex()) q.free_space = shape;  // the diagram cut to Q, agents kept in it
  q.order = s.order;
  q.density = io::make_density(s);
  q.cost = io::make_cost(s);
  // The options hovcov-sim run takes from the scenario (the library's mapping).
  const io::SimulationSetup setup = io::simulation_setup(s);
  q.controller = setup.controller;
  q.dynamics = io::agent_dynamics(s.agents.dynamics);
  q.density_over_time = io::make_density_over_time(s);
  q.initial = s.agents.positions;
  q.integrator = setup.integrator;
  q.options = setup.simulation;
  q.options.threads = to_int(threads, "threads");
  if (!observer.is_none() && !PyCallable_Check(observer.ptr())) {
    throw py::type_error("observer: expected a callable fn(t, positions, evaluation) or None");
  }
  q.observer = py::reinterpret_borrow<py::object>(observer);
  q.every = std::max(1, s.output.every);
  q.record = record;
  Trajectory tr = run_simulation(q);
  tr.scenario = py::str(s.source.string());
  // summary.json as hovcov-sim run writes it (the library's document).
  const int used = tr.threads > 0 ? tr.threads : tbb::this_task_arena::max_concurrency();
  tr.summary_json = io::summary_json(s, tr.result, {s.source.string(), {"hovcov.run", s.source.string()}, used,
                                                    tr.wall_seconds});
  return py::cast(std::move(tr));
}

py::object density_of(const PyScenario& sc) {
  return py::cast(std::shared_ptr<Density>(io::make_density(sc.value)));
}
py::object cost_of(const PyScenario& sc) {
  return py::cast(std::shared_ptr<CostFunction>(io::make_cost(sc.value)));
}

}  // namespace

void bind_scenario(py::module_& m) {
  py::class_<PyScenario>(m, "Scenario", R"doc(
A scenario file, loaded and validated by the library (docs/scenario-reference.md). Attributes:
source (the path), yaml (the scenario as run, overrides applied and every default written out,
as a run directory's scenario.yaml), region (a Region, holes included), outer and holes (its rings as given),
order, positions (n, 2) initial agents, num_agents, density and cost (the library objects it
describes), controller, integrator, quadrature and output (dicts of the file's values;
quadrature["tolerance"] is the rel_tol hovcov-sim evaluates with).
with_overrides({dotted key: value}) returns a new Scenario, validated like a file.)doc")
      .def_property_readonly("source", [](const PyScenario& s) { return s.value.source.string(); })
      .def_property_readonly("yaml", [](const PyScenario& s) { return io::scenario_yaml(s.value); })
      .def_property_readonly("region", [](const PyScenario& s) { return s.value.region_shape(); })
      .def_property_readonly("outer", [](const PyScenario& s) { return points_array(s.value.region); })
      .def_property_readonly("holes", [](const PyScenario& s) {
        py::list out;
        for (const Points& h : s.value.holes) out.append(points_array(h));
        return out;
      })
      .def_property_readonly("order", [](const PyScenario& s) { return s.value.order; })
      .def_property_readonly("positions", [](const PyScenario& s) { return points_array(s.value.agents.positions); })
      .def_property_readonly("num_agents", [](const PyScenario& s) { return s.value.num_agents(); })
      .def_property_readonly("density", &density_of)
      .def_property_readonly("cost", &cost_of)
      .def_property_readonly("controller", [](const PyScenario& s) {
        const io::ControllerSpec& c = s.value.controller;
        py::dict d;
        d["type"] = std::string(io::to_string(c.type));
        d["gain"] = c.gain;
        d["max_speed"] = c.max_speed ? py::cast(*c.max_speed) : py::none();
        d["separation"] = c.separation ? py::cast(std::make_pair(c.separation->radius, c.separation->gain)) : py::none();
        return d;
      })
      .def_property_readonly("integrator", [](const PyScenario& s) {
        const io::IntegratorSpec& in = s.value.integrator;
        py::dict d;
        d["method"] = std::string(io::to_string(in.method));
        d["dt"] = in.dt;
        d["t_end"] = in.t_end;
        d["tolerance"] = in.tolerance;
        return d;
      })
      .def_property_readonly("quadrature", [](const PyScenario& s) {
        py::dict d;
        d["tolerance"] = s.value.quadrature.tolerance;  // evaluate()'s rel_tol as hovcov-sim uses it
        return d;
      })
      .def_property_readonly("output", [](const PyScenario& s) {
        py::dict d;
        d["dir"] = s.value.output.dir.string();
        d["every"] = s.value.output.every;
        d["png"] = s.value.output.png;
        d["frames"] = s.value.output.frames;
        return d;
      })
      .def("with_overrides", &with_overrides, py::arg("overrides"))
      .def("__repr__", [](const PyScenario& s) {
        return "Scenario('" + s.value.source.string() + "', n=" + std::to_string(s.value.num_agents()) +
               ", k=" + std::to_string(s.value.order) + ")";
      })
      .def(py::pickle(
          [](const PyScenario& s) {
            py::list o;
            for (const io::Override& x : s.value.overrides) o.append(py::make_tuple(x.key, x.value, x.origin));
            return py::make_tuple(s.yaml, s.value.source.string(), o);
          },
          [](const py::tuple& t) {
            Overrides o;
            for (const auto& x : t[2].cast<py::list>()) {
              const auto e = x.cast<std::tuple<std::string, std::string, std::string>>();
              o.push_back(io::Override{std::get<0>(e), std::get<1>(e), std::get<2>(e)});
            }
            return parse_with(t[0].cast<std::string>(), t[1].cast<std::string>(), std::move(o));
          }));
  m.def("load_scenario", &load_py, py::arg("path"), py::arg("overrides") = py::none(), R"doc(
Loads and validates a scenario YAML file. overrides: {dotted key: value}, e.g.
{"agents.random.seed": 3, "order": 2}, applied before validation (as `--set KEY=VALUE`).
Raises OSError if the file cannot be read, ValueError (FILE:LINE:COL: key: reason) if it is
invalid.)doc");
  m.def("parse_scenario", [](const std::string& yaml, const py::handle& path, const py::handle& overrides) {
          return parse_with(yaml, path_string(path, "parse_scenario"), overrides_of(overrides));
        }, py::arg("yaml"), py::arg("path") = "<string>", py::arg("overrides") = py::none(),
        "Parses scenario YAML text as if it were the file `path` (relative raster paths resolve against its folder).");
  m.def("run", &run_py, py::arg("scenario"), py::arg("threads") = 0, py::arg("observer") = py::none(),
        py::arg("record") = true, py::arg("overrides") = py::none(), R"doc(
Simulates a scenario (a Scenario or a path) as `hovcov-sim run` does, without writing files:
returns a Trajectory recording every output.every-th step and the last (the rows of
trajectory.csv and cost.csv), with summary (the keys of summary.json). observer as in
simulate(); record=False keeps only the summary and final state.)doc");
}

}  // namespace hovcov::python
