// SPDX-License-Identifier: GPL-3.0-or-later
// Checked numpy conversions (arrays.hpp).
#include "arrays.hpp"

#include <cmath>
#include <sstream>

#include "hovcov/error.hpp"

namespace hovcov::python {

namespace {

std::string shape_of(const py::array& a) {
  std::ostringstream s;
  s << "(";
  for (py::ssize_t d = 0; d < a.ndim(); ++d) s << (d ? ", " : "") << a.shape(d);
  s << (a.ndim() == 1 ? ",)" : ")");
  return s.str();
}

// The first non-finite entry of `a`, as a message, or "".
std::string first_non_finite(const Array& a, const std::string& what) {
  const double* data = a.data();
  for (py::ssize_t i = 0; i < a.size(); ++i) {
    if (!std::isfinite(data[i])) {
      std::ostringstream s;
      s << what << ": entry " << i << " (flat index) is " << data[i] << "; values must be finite";
      return s.str();
    }
  }
  return "";
}

}  // namespace

Array to_float_array(const py::handle& object, const std::string& what) {
  if (object.is_none()) throw py::type_error(what + ": expected an array of numbers, got None");
  if (py::isinstance<py::str>(object) || py::isinstance<py::bytes>(object)) {
    throw py::type_error(what + ": expected an array of numbers, got a string");
  }
  // Booleans and complex numbers are refused as numpy would refuse them in a float computation.
  py::array raw;
  try {
    raw = py::array::ensure(object);
  } catch (const py::error_already_set&) {
    raw = py::array();
  }
  if (!raw) {
    throw py::type_error(what + ": expected an array of numbers, got " +
                         std::string(py::str(py::type::of(object).attr("__name__"))));
  }
  const char kind = raw.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u') {
    throw py::type_error(what + ": expected real numbers, got an array of dtype " +
                         std::string(py::str(raw.dtype())));
  }
  return Array::ensure(raw);
}

Points to_points(const py::handle& object, const std::string& what) {
  const Array a = to_float_array(object, what);
  if (a.ndim() != 2 || a.shape(1) != 2) {
    throw InvalidInput(what + ": expected shape (n, 2), got " + shape_of(a));
  }
  if (std::string m = first_non_finite(a, what); !m.empty()) throw InvalidInput(m);
  Points p(static_cast<std::size_t>(a.shape(0)));
  auto r = a.unchecked<2>();
  for (py::ssize_t i = 0; i < a.shape(0); ++i) p[static_cast<std::size_t>(i)] = Vec2(r(i, 0), r(i, 1));
  return p;
}

std::vector<double> to_vector(const py::handle& object, const std::string& what) {
  const Array a = to_float_array(object, what);
  if (a.ndim() != 1) throw InvalidInput(what + ": expected shape (n,), got " + shape_of(a));
  if (std::string m = first_non_finite(a, what); !m.empty()) throw InvalidInput(m);
  return std::vector<double>(a.data(), a.data() + a.size());
}

double to_finite(const py::handle& object, const std::string& what) {
  if (py::isinstance<py::bool_>(object) || !(py::isinstance<py::float_>(object) ||
                                              py::isinstance<py::int_>(object) ||
                                              py::hasattr(object, "__float__"))) {
    throw py::type_error(what + ": expected a number, got " +
                         std::string(py::str(py::type::of(object).attr("__name__"))));
  }
  const double v = object.cast<double>();
  if (!std::isfinite(v)) {
    std::ostringstream s;
    s << what << " = " << v << " must be finite";
    throw InvalidInput(s.str());
  }
  return v;
}

Array points_array(const Points& points) {
  Array a({static_cast<py::ssize_t>(points.size()), py::ssize_t{2}});
  auto w = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < points.size(); ++i) {
    w(static_cast<py::ssize_t>(i), 0) = points[i].x();
    w(static_cast<py::ssize_t>(i), 1) = points[i].y();
  }
  return a;
}

Array vector_array(const std::vector<double>& values) {
  Array a(static_cast<py::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), a.mutable_data());
  return a;
}

}  // namespace hovcov::python
