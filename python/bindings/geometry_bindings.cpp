// SPDX-License-Identifier: GPL-3.0-or-later
// Region (hovcov::ConvexPolygon) and OrderKDiagram for Python: arrays out, GIL released while
// the diagram is built.
#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "arrays.hpp"
#include "bindings.hpp"
#include "hovcov/error.hpp"

namespace hovcov::python {

namespace {

using DiagramPtr = std::shared_ptr<OrderKDiagram>;  // pybind11 holders cannot be const

ConvexPolygon make_region(const py::handle& polygon, const py::handle& holes) {
  if (!holes.is_none() && py::len(holes) != 0) {
    // The library takes regions with holes (hovcov::Region); Python's Region is still the convex
    // ConvexPolygon, so a holed scenario runs through run(), not through Region.
    throw InvalidInput("Region: holes are not supported by the Python Region yet (got " +
                       std::to_string(py::len(holes)) +
                       " holes); give holes=[] (a scenario with region.holes runs through hovcov.run)");
  }
  return ConvexPolygon(to_points(polygon, "Region: polygon"));
}

int checked_agent(const OrderKDiagram& d, const py::handle& i) {
  const int agent = to_int(i, "agent");
  if (agent < 0 || agent >= d.num_sites()) {
    throw InvalidInput("agent " + std::to_string(agent) + " is out of range 0.." +
                       std::to_string(d.num_sites() - 1));
  }
  return agent;
}

DiagramPtr build_diagram(const py::handle& sites, const py::handle& region, const py::handle& k,
                         const py::handle& threads) {
  Points p = to_points(sites, "sites");
  ConvexPolygon q = to_region(region, "region");
  const int order = to_int(k, "k");
  OrderKOptions options;
  options.threads = to_int(threads, "threads");
  py::gil_scoped_release release;
  return std::make_shared<OrderKDiagram>(std::move(p), std::move(q), order, options);
}

py::array_t<std::int64_t> cell_sites(const OrderKDiagram& d) {
  const auto& cells = d.cells();
  const auto k = static_cast<py::ssize_t>(d.order());
  py::array_t<std::int64_t> a({static_cast<py::ssize_t>(cells.size()), k});
  auto w = a.mutable_unchecked<2>();
  for (std::size_t c = 0; c < cells.size(); ++c) {
    for (py::ssize_t t = 0; t < k; ++t) w(static_cast<py::ssize_t>(c), t) = cells[c].sites[t];
  }
  return a;
}

Array cell_areas(const OrderKDiagram& d) {
  std::vector<double> a;
  a.reserve(d.cells().size());
  for (const auto& c : d.cells()) a.push_back(c.area);
  return vector_array(a);
}

Array cell_centroids(const OrderKDiagram& d) {
  Points p;
  p.reserve(d.cells().size());
  for (const auto& c : d.cells()) p.push_back(c.centroid);
  return points_array(p);
}

py::list cell_polygons(const OrderKDiagram& d) {
  py::list out;
  for (const auto& c : d.cells()) out.append(points_array(c.polygon));
  return out;
}

Array areas_W(const OrderKDiagram& d) {
  std::vector<double> a(static_cast<std::size_t>(d.num_sites()));
  for (int i = 0; i < d.num_sites(); ++i) a[static_cast<std::size_t>(i)] = d.area_W(i);
  return vector_array(a);
}

}  // namespace

int to_int(const py::handle& object, const std::string& what) {
  if (py::isinstance<py::bool_>(object) || !py::hasattr(object, "__index__")) {
    throw py::type_error(what + ": expected an int, got " +
                         std::string(py::str(py::type::of(object).attr("__name__"))));
  }
  const py::int_ value = py::reinterpret_steal<py::int_>(PyNumber_Index(object.ptr()));
  const long long v = value.cast<long long>();
  if (v < INT32_MIN || v > INT32_MAX) throw InvalidInput(what + " = " + std::to_string(v) + " is out of range");
  return static_cast<int>(v);
}

ConvexPolygon to_region(const py::handle& object, const std::string& what) {
  if (py::isinstance<ConvexPolygon>(object)) return object.cast<ConvexPolygon>();
  return ConvexPolygon(to_points(object, what));
}

void bind_geometry(py::module_& m) {
  py::class_<ConvexPolygon>(m, "Region", R"doc(
The region Q: a convex polygon (the library's ConvexPolygon).

Region(polygon, holes=[])
  polygon: array-like (m, 2), the corners in either orientation, m >= 3, convex.
  holes:   must be empty (regions with holes are not supported by this library version).
Raises ValueError with the library's reason for a polygon that is not convex, degenerate, has
NaN or infinite corners, or a wrong shape; TypeError for something that is not numbers.)doc")
      .def(py::init(&make_region), py::arg("polygon"), py::arg("holes") = py::none())
      .def_property_readonly("vertices", [](const ConvexPolygon& q) { return points_array(q.vertices()); },
                             "(m, 2) corners, counter-clockwise, cleaned (no repeats, no collinear corners).")
      .def_property_readonly("area", &ConvexPolygon::area, "|Q|.")
      .def_property_readonly("centroid", [](const ConvexPolygon& q) { return points_array({q.centroid()}).attr("reshape")(2); },
                             "(2,) centroid of Q.")
      .def("contains", [](const ConvexPolygon& q, const py::handle& points) {
            const Points p = to_points(points, "points");
            py::array_t<bool> out(static_cast<py::ssize_t>(p.size()));
            for (std::size_t i = 0; i < p.size(); ++i) out.mutable_data()[i] = q.contains(p[i]);
            return out;
          }, py::arg("points"), "(n,) bool: which of the (n, 2) points lie in the closed region.")
      .def("__repr__", [](const ConvexPolygon& q) {
        return "Region(" + std::to_string(q.size()) + " corners, area " + std::to_string(q.area()) + ")";
      })
      .def(py::pickle([](const ConvexPolygon& q) { return py::object(points_array(q.vertices())); },
                      [](const py::object& v) { return ConvexPolygon(to_points(v, "Region")); }));

  py::class_<OrderKDiagram, DiagramPtr>(m, "OrderKDiagram", R"doc(
The exact order-k Voronoi partition of n sites in a convex region Q.

OrderKDiagram(sites, region, k, threads=0)
  sites:   array-like (n, 2), n >= 2, finite; coincident sites are allowed.
  region:  a Region or an (m, 2) array-like convex outline.
  k:       the order, 1 <= k <= n - 1.
  threads: worker threads (0 = all cores); the diagram is bitwise the same for any value.
The GIL is released while the diagram is built. Cells are the k-sets T with a cell of positive
area, sorted lexicographically by T (as in `hovcov-sim partition --json`).)doc")
      .def(py::init(&build_diagram), py::arg("sites"), py::arg("region"), py::arg("k"),
           py::arg("threads") = 0)
      .def_property_readonly("order", &OrderKDiagram::order, "k.")
      .def_property_readonly("num_sites", &OrderKDiagram::num_sites, "n.")
      .def_property_readonly("num_cells", [](const OrderKDiagram& d) { return d.cells().size(); }, "m, the number of cells.")
      .def("__len__", [](const OrderKDiagram& d) { return d.cells().size(); })
      .def_property_readonly("sites", [](const OrderKDiagram& d) { return points_array(d.sites()); }, "(n, 2) sites as given.")
      .def_property_readonly("region", &OrderKDiagram::region, "The Region Q.")
      .def_property_readonly("cell_sites", &cell_sites, "(m, k) int64: T of every cell, each row ascending.")
      .def_property_readonly("cell_areas", &cell_areas, "(m,) cell areas |V(T) ∩ Q|.")
      .def_property_readonly("cell_centroids", &cell_centroids, "(m, 2) cell centroids.")
      .def_property_readonly("cell_polygons", &cell_polygons,
                             "List of m arrays (v, 2): each cell's corners, counter-clockwise, no closing repeat.")
      .def_property_readonly("adjacency", &OrderKDiagram::adjacency,
                             "List of m lists: the cells whose closure shares a point with each cell, ascending.")
      .def_property_readonly("area_W", &areas_W, "(n,) |W_i|, the area covered by each agent.")
      .def("neighbors", [](const OrderKDiagram& d, const py::handle& i) { return d.neighbors(checked_agent(d, i)); },
           py::arg("i"), "N_i: the agents (ascending, without i) sharing or touching a cell of agent i.")
      .def("cells_of", [](const OrderKDiagram& d, const py::handle& i) { return d.cells_of(checked_agent(d, i)); },
           py::arg("i"), "P_i: the indices of the cells whose T contains agent i, ascending.")
      .def("check", [](const OrderKDiagram& d) { return d.check().problems; },
           "The violated invariants (areas sum to |Q|, convex cells, |T| = k, symmetric adjacency...); [] when valid.")
      .def("is_valid", &OrderKDiagram::is_valid, "True when check() finds no problem.")
      .def("__repr__", [](const OrderKDiagram& d) {
        return "OrderKDiagram(n=" + std::to_string(d.num_sites()) + ", k=" + std::to_string(d.order()) +
               ", cells=" + std::to_string(d.cells().size()) + ")";
      });
}

}  // namespace hovcov::python
