// SPDX-License-Identifier: GPL-3.0-or-later
// Region (hovcov::Region: a simple polygon with holes) and OrderKDiagram for Python: arrays out, GIL released while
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

// holes: None or a sequence of (m_h, 2) rings; each converted with its index in the message.
std::vector<Points> to_holes(const py::handle& holes) {
  std::vector<Points> out;
  if (holes.is_none()) return out;
  if (py::isinstance<py::str>(holes) || !py::isinstance<py::sequence>(holes)) {
    throw py::type_error("Region: holes: expected a list of (m, 2) rings, got " +
                         std::string(py::str(py::type::of(holes).attr("__name__"))));
  }
  const py::sequence seq = py::reinterpret_borrow<py::sequence>(holes);
  for (std::size_t h = 0; h < seq.size(); ++h) out.push_back(to_points(seq[h], "Region: holes[" + std::to_string(h) + "]"));
  return out;
}

// The library's messages name the ring ("outer boundary", "hole h") and the corner.
Region make_region(const py::handle& polygon, const py::handle& holes) {
  Points outer = to_points(polygon, "Region: polygon");
  return Region(outer, to_holes(holes));
}

// The convex outline as the partition JSON writes it; the outer ring otherwise.
Array region_vertices(const Region& q) { return points_array(q.is_convex() ? q.hull().vertices() : q.outer()); }

py::list rings_list(const std::vector<Points>& rings) {
  py::list out;
  for (const Points& r : rings) out.append(points_array(r));
  return out;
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
  Region q = to_region(region, "region");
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
  if (!d.domain().is_convex()) {
    throw InvalidInput("cell_polygons: the region is not convex, so a cell may be non-convex, holed or in "
                       "several pieces: use cell_pieces");
  }
  py::list out;
  for (const auto& c : d.cells()) out.append(points_array(c.polygon));
  return out;
}

// One list per cell of {"outer": (v, 2), "holes": [(w, 2), ...]}, as partition --json's pieces;
// a convex Q: each cell's polygon as its one piece.
py::list cell_pieces(const OrderKDiagram& d) {
  py::list out;
  const bool convex = d.domain().is_convex();
  for (const auto& c : d.cells()) {
    py::list pieces;
    auto piece = [&](const Points& outer, const std::vector<Points>& holes) {
      py::dict p;
      p["outer"] = points_array(outer);
      p["holes"] = rings_list(holes);
      pieces.append(p);
    };
    if (convex) {
      piece(c.polygon, {});
    } else {
      for (const CellPiece& p : c.pieces) piece(p.outer, p.holes);
    }
    out.append(pieces);
  }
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

Region to_region(const py::handle& object, const std::string& what) {
  if (py::isinstance<Region>(object)) return object.cast<Region>();
  return Region(to_points(object, what));
}

void bind_geometry(py::module_& m) {
  py::class_<Region>(m, "Region", R"doc(
The region Q: a simple polygon, convex or not, with any number of holes (obstacles).

Region(polygon, holes=[])
  polygon: array-like (m, 2), the outer ring's corners in either orientation, m >= 3, simple.
  holes:   a list of array-likes (m_h, 2), each a simple ring strictly inside the outer ring and
           apart from the other holes (touching is an error), either orientation.
Rings are cleaned (repeated and collinear corners dropped); the outer ring is made
counter-clockwise, the holes clockwise. Raises ValueError with the library's reason, naming the
ring ("outer boundary" or "hole h", as given) and the corner (its index as given): a ring that
is not simple, a hole outside, touching or nesting, NaN or infinite corners, a wrong shape;
TypeError for something that is not numbers.)doc")
      .def(py::init(&make_region), py::arg("polygon"), py::arg("holes") = py::none())
      .def_property_readonly("vertices", &region_vertices,
                             "(m, 2) corners of the outer ring, counter-clockwise, cleaned (convex Q: as partition --json's region).")
      .def_property_readonly("outer", [](const Region& q) { return points_array(q.outer()); },
                             "(m, 2) the outer ring, counter-clockwise, no closing repeat.")
      .def_property_readonly("holes", [](const Region& q) { return rings_list(q.holes()); },
                             "List of (m_h, 2) hole rings, clockwise, no closing repeats.")
      .def_property_readonly("is_convex", &Region::is_convex, "True when Q is convex and has no hole.")
      .def_property_readonly("hull", [](const Region& q) { return points_array(q.hull().vertices()); },
                             "(h, 2) the convex hull of the outer ring, counter-clockwise (= vertices when convex).")
      .def_property_readonly("area", &Region::area, "|Q| (holes excluded).")
      .def_property_readonly("centroid", [](const Region& q) { return points_array({q.centroid()}).attr("reshape")(2); },
                             "(2,) centroid of Q.")
      .def("contains", [](const Region& q, const py::handle& points) {
            const Points p = to_points(points, "points");
            py::array_t<bool> out(static_cast<py::ssize_t>(p.size()));
            for (std::size_t i = 0; i < p.size(); ++i) out.mutable_data()[i] = q.contains(p[i]);
            return out;
          }, py::arg("points"), "(n,) bool: which of the (n, 2) points lie in the closed region (not strictly inside a hole).")
      .def("__repr__", [](const Region& q) {
        return "Region(" + std::to_string(q.outer().size()) + " corners, " + std::to_string(q.holes().size()) +
               " holes, area " + std::to_string(q.area()) + ")";
      })
      .def(py::pickle([](const Region& q) { return py::make_tuple(points_array(q.outer()), rings_list(q.holes())); },
                      [](const py::tuple& t) { return make_region(t[0], t[1]); }));

  py::class_<OrderKDiagram, DiagramPtr>(m, "OrderKDiagram", R"doc(
The exact order-k Voronoi partition of n sites in a region Q (holes allowed).

OrderKDiagram(sites, region, k, threads=0)
  sites:   array-like (n, 2), n >= 2, finite; coincident sites are allowed.
  region:  a Region or an (m, 2) array-like outer ring (no holes). A Q that is not convex:
           the diagram of its hull cut exactly to Q; cells then have pieces (cell_pieces).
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
      .def_property_readonly("region", &OrderKDiagram::domain, "The Region Q, holes included.")
      .def_property_readonly("cell_sites", &cell_sites, "(m, k) int64: T of every cell, each row ascending.")
      .def_property_readonly("cell_areas", &cell_areas, "(m,) cell areas |V(T) ∩ Q|.")
      .def_property_readonly("cell_centroids", &cell_centroids, "(m, 2) cell centroids.")
      .def_property_readonly("cell_polygons", &cell_polygons,
                             "List of m arrays (v, 2): each cell's corners, counter-clockwise, no closing repeat "
                             "(convex Q only; ValueError otherwise: use cell_pieces).")
      .def_property_readonly("cell_pieces", &cell_pieces,
                             "List of m lists, one dict per connected piece of V(T) ∩ Q: 'outer' (v, 2) "
                             "counter-clockwise and 'holes' [(w, 2), ...] clockwise (partition --json's pieces; "
                             "a convex Q: the polygon as the one piece).")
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
