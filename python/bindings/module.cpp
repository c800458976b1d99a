// SPDX-License-Identifier: GPL-3.0-or-later
// The `hovcov._hovcov` extension module: the library's classes and functions for Python
// (python/hovcov/__init__.py re-exports them). Exceptions: hovcov::InvalidInput and
// io::ScenarioError become ValueError, io::IoError OSError, each with the library's message.
#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "hovcov/config.hpp"
#include "hovcov/error.hpp"
#include "hovcov/io/error.hpp"

namespace py = pybind11;

PYBIND11_MODULE(_hovcov, m) {
  m.doc() = "hovcov: exact order-k Voronoi diagrams and higher-order coverage control "
            "(the C++ library's bindings; use the `hovcov` package).";
  m.attr("__version__") = hovcov::config::version;
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const hovcov::io::ScenarioError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const hovcov::io::IoError& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    } catch (const hovcov::InvalidInput& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  hovcov::python::bind_geometry(m);
  hovcov::python::bind_coverage(m);
  hovcov::python::bind_dynamics(m);
  hovcov::python::bind_simulation(m);
  hovcov::python::bind_scenario(m);
}
