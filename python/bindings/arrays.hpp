// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// numpy <-> library values for the Python module: checked conversions in, copies out.
//
// In: any Python object that numpy can turn into a float64 array. Out: hovcov::Points or plain
// vectors, or a ValueError/TypeError (via hovcov::InvalidInput / pybind11::type_error) whose
// message names the argument (`what`), its expected shape and what was wrong (shape, NaN, inf).
// Every function here runs with the GIL held.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "hovcov/geometry/vec2.hpp"

namespace hovcov::python {

namespace py = pybind11;
using Array = py::array_t<double, py::array::c_style>;

/// `object` as a C-contiguous float64 array; TypeError when numpy cannot convert it to numbers.
Array to_float_array(const py::handle& object, const std::string& what);
/// An (n, 2) array of finite values as Points. @throws InvalidInput naming `what`.
Points to_points(const py::handle& object, const std::string& what);
/// A 1-D array of finite values. @throws InvalidInput naming `what`.
std::vector<double> to_vector(const py::handle& object, const std::string& what);
/// A finite Python number. @throws TypeError (not a number) or InvalidInput (NaN/inf).
double to_finite(const py::handle& object, const std::string& what);

/// Points as a new (n, 2) float64 array.
Array points_array(const Points& points);
/// A vector as a new (n,) float64 array.
Array vector_array(const std::vector<double>& values);

}  // namespace hovcov::python
