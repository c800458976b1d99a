// SPDX-License-Identifier: GPL-3.0-or-later
// Densities, costs and coverage::evaluate for Python.
//
// A FunctionDensity wraps a vectorised Python callable phi(q: (m, 2)) -> (m,). The library asks
// for phi one point at a time (Density::value, from any worker thread); calling Python per point
// would hold the GIL for every quadrature node. So evaluate() runs in passes: a pass reads phi
// from a table of known values and notes each point it lacks (answering 0 for it); the missing
// points are then sent to phi in one call and the pass is repeated. The adaptive quadrature is
// deterministic given phi's values, so the first pass that misses no point has read the true phi
// at every node it used: its result is exactly the pointwise evaluation's. After
// `max_batched_passes` passes the rest are asked one point at a time.
#include <pybind11/stl.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <mutex>
#include <sstream>
#include <unordered_map>

#include "arrays.hpp"
#include "bindings.hpp"
#include "hovcov/cost/bistatic_radar.hpp"
#include "hovcov/cost/max.hpp"
#include "hovcov/cost/pnorm.hpp"
#include "hovcov/cost/sum.hpp"
#include "hovcov/cost/sum_sq.hpp"
#include "hovcov/density/gaussian_mixture.hpp"
#include "hovcov/density/raster_density.hpp"
#include "hovcov/density/uniform_density.hpp"
#include "hovcov/error.hpp"

namespace hovcov::python {

namespace {

constexpr int max_batched_passes = 64;

// phi at the (m, 2) points, checked: shape (m,), finite, >= 0. Call with the GIL held.
std::vector<double> call_phi(const py::function& phi, const Points& q) {
  const py::object result = phi(points_array(q));
  const Array a = to_float_array(result, "FunctionDensity: phi's result");
  if (a.ndim() != 1 || a.shape(0) != static_cast<py::ssize_t>(q.size())) {
    std::ostringstream s;
    s << "FunctionDensity: phi(q) for q of shape (" << q.size() << ", 2) must return shape (" << q.size()
      << ",), got " << (a.ndim() == 1 ? "(" + std::to_string(a.shape(0)) + ",)" : std::to_string(a.ndim()) + " dimensions");
    throw InvalidInput(s.str());
  }
  for (std::size_t i = 0; i < q.size(); ++i) {
    const double v = a.data()[i];
    if (!std::isfinite(v) || v < 0.0) {
      std::ostringstream s;
      s.precision(17);
      s << "FunctionDensity: phi(q) = " << v << " at q = (" << q[i].x() << ", " << q[i].y()
        << "); phi must be finite and >= 0";
      throw InvalidInput(s.str());
    }
  }
  return std::vector<double>(a.data(), a.data() + a.size());
}

// The Python object behind hovcov.FunctionDensity: the callable, and a pointwise Density (used
// where the library integrates without evaluate_released, e.g. the decentralised simulation).
class FunctionDensity final : public Density {
 public:
  explicit FunctionDensity(py::function phi) : phi_(std::move(phi)) {}
  ~FunctionDensity() override {
    py::gil_scoped_acquire gil;
    phi_ = py::function();
  }
  double value(const Vec2& q) const override {
    py::gil_scoped_acquire gil;
    return call_phi(phi_, {q})[0];
  }
  const py::function& phi() const { return phi_; }

 private:
  py::function phi_;
};

struct BitsHash {
  std::size_t operator()(const std::pair<std::uint64_t, std::uint64_t>& k) const {
    return std::hash<std::uint64_t>()(k.first * 0x9E3779B97F4A7C15ull ^ k.second);
  }
};
using Key = std::pair<std::uint64_t, std::uint64_t>;
Key key_of(const Vec2& q) { return {std::bit_cast<std::uint64_t>(q.x()), std::bit_cast<std::uint64_t>(q.y())}; }

// One pass of the batched evaluation (see the file comment). value() may run on any thread.
class BatchedDensity final : public Density {
 public:
  explicit BatchedDensity(const FunctionDensity& f) : f_(f) {}
  double value(const Vec2& q) const override {
    if (const auto it = known_.find(key_of(q)); it != known_.end()) return it->second;
    if (pointwise_) return f_.value(q);
    std::lock_guard lock(mutex_);
    missing_.push_back(q);
    return 0.0;
  }
  // Asks phi for the points the last pass missed (GIL held); false if there were none.
  bool fetch_missing() {
    if (missing_.empty()) return false;
    std::sort(missing_.begin(), missing_.end(), [](const Vec2& a, const Vec2& b) {
      return key_of(a) < key_of(b);
    });
    missing_.erase(std::unique(missing_.begin(), missing_.end(),
                               [](const Vec2& a, const Vec2& b) { return key_of(a) == key_of(b); }),
                   missing_.end());
    const std::vector<double> v = call_phi(f_.phi(), missing_);
    for (std::size_t i = 0; i < missing_.size(); ++i) known_.emplace(key_of(missing_[i]), v[i]);
    missing_.clear();
    return true;
  }
  void go_pointwise() { pointwise_ = true; }

 private:
  const FunctionDensity& f_;
  std::unordered_map<Key, double, BitsHash> known_;
  mutable std::vector<Vec2> missing_;
  mutable std::mutex mutex_;
  bool pointwise_ = false;
};

std::shared_ptr<GaussianMixture> make_gaussian_mixture(const py::handle& weights, const py::handle& means,
                                               const py::handle& covs) {
  const std::vector<double> w = to_vector(weights, "GaussianMixture: weights");
  const Points mu = to_points(means, "GaussianMixture: means");
  const Array c = to_float_array(covs, "GaussianMixture: covs");
  if (c.ndim() != 3 || c.shape(1) != 2 || c.shape(2) != 2) {
    throw InvalidInput("GaussianMixture: covs: expected shape (c, 2, 2)");
  }
  if (mu.size() != w.size() || static_cast<std::size_t>(c.shape(0)) != w.size()) {
    throw InvalidInput("GaussianMixture: weights, means and covs must have the same length c, got " +
                       std::to_string(w.size()) + ", " + std::to_string(mu.size()) + " and " +
                       std::to_string(c.shape(0)));
  }
  auto r = c.unchecked<3>();
  std::vector<GaussianComponent> components(w.size());
  for (std::size_t i = 0; i < w.size(); ++i) {
    components[i].weight = w[i];
    components[i].mean = mu[i];
    const auto s = static_cast<py::ssize_t>(i);
    components[i].cov << r(s, 0, 0), r(s, 0, 1), r(s, 1, 0), r(s, 1, 1);
  }
  return std::make_shared<GaussianMixture>(std::move(components));
}

std::shared_ptr<RasterDensity> make_raster(const py::handle& image, const py::handle& bounds) {
  const Array a = to_float_array(image, "Raster: image");
  if (a.ndim() != 2) throw InvalidInput("Raster: image: expected a 2-D array (rows, columns)");
  const Points b = to_points(bounds, "Raster: bounds");
  if (b.size() != 2) throw InvalidInput("Raster: bounds: expected [[x_min, y_min], [x_max, y_max]]");
  RasterGrid grid;
  grid.height = static_cast<int>(a.shape(0));
  grid.width = static_cast<int>(a.shape(1));
  grid.lower = b[0];
  grid.upper = b[1];
  grid.values.assign(a.data(), a.data() + a.size());
  return std::make_shared<RasterDensity>(std::move(grid));
}

py::object values_at(const Density& phi, const py::handle& points) {
  const Points q = to_points(points, "points");
  std::vector<double> v(q.size());
  for (std::size_t i = 0; i < q.size(); ++i) v[i] = phi.value(q[i]);
  return vector_array(v);
}

py::dict error_dict(const coverage::ErrorEstimate& e) {
  py::dict d;
  d["H"] = e.H;
  d["mass_W"] = e.mass_W;
  d["gradient"] = e.gradient;
  return d;
}

PyEvaluation evaluate_py(const py::handle& diagram, const py::handle& density, const py::handle& cost,
                         const py::handle& rel_tol, const py::handle& threads, bool closed_forms) {
  if (!py::isinstance<OrderKDiagram>(diagram)) {
    throw py::type_error("evaluate: diagram must be an OrderKDiagram, got " +
                         std::string(py::str(py::type::of(diagram).attr("__name__"))));
  }
  std::shared_ptr<const OrderKDiagram> d = diagram.cast<std::shared_ptr<OrderKDiagram>>();
  const auto f = to_cost(cost);
  coverage::EvaluateOptions options;
  if (!rel_tol.is_none()) options.rel_tol = to_finite(rel_tol, "rel_tol");
  options.threads = to_int(threads, "threads");
  options.closed_forms = closed_forms;
  return PyEvaluation{std::make_shared<const coverage::Evaluation>(evaluate_released(*d, density, *f, options)), d};
}

void bind_costs(py::module_& m) {
  py::class_<CostFunction, std::shared_ptr<CostFunction>>(m, "Cost",
      "A cost f(d_1..d_k) of the k distances to the agents of a cell (docs/mathematics.md).")
      .def_property_readonly("name", &CostFunction::name, "The scenario name, e.g. 'sum_sq'.")
      .def("__repr__", [](const CostFunction& f) { return "<hovcov cost " + f.name() + ">"; });
  py::class_<SumSqCost, CostFunction, std::shared_ptr<SumSqCost>>(m, "SumSq",
      "f = 1/2 sum_t d_t^2 (the paper's cost; exact closed forms).")
      .def(py::init<>());
  py::class_<SumCost, CostFunction, std::shared_ptr<SumCost>>(m, "Sum", "f = sum_t d_t.")
      .def(py::init<>());
  py::class_<PNormCost, CostFunction, std::shared_ptr<PNormCost>>(m, "PNorm",
      "f = (sum_t d_t^p)^(1/p), p >= 1.")
      .def(py::init([](const py::handle& p) { return std::make_shared<PNormCost>(to_finite(p, "PNorm: p")); }),
           py::arg("p"))
      .def_property_readonly("p", &PNormCost::p);
  py::class_<MaxCost, CostFunction, std::shared_ptr<MaxCost>>(m, "Max", "f = max_t d_t.")
      .def(py::init<>());
  py::class_<BistaticRadarCost, CostFunction, std::shared_ptr<BistaticRadarCost>>(m, "BistaticRadar",
      "The bistatic radar miss probability 1 - P_D (k = 2 only); K the SNR constant, pfa the false-alarm probability.")
      .def(py::init([](const py::handle& K, const py::handle& pfa) {
             return std::make_shared<BistaticRadarCost>(to_finite(K, "BistaticRadar: K"),
                                                        to_finite(pfa, "BistaticRadar: pfa"));
           }), py::arg("K") = 1.0e-3, py::arg("pfa") = 1.0e-4)
      .def_property_readonly("K", &BistaticRadarCost::K)
      .def_property_readonly("pfa", &BistaticRadarCost::pfa);
}

void bind_densities(py::module_& m) {
  py::class_<Density, std::shared_ptr<Density>>(m, "Density", "A density phi >= 0 over the plane.")
      .def("__call__", &values_at, py::arg("points"), "phi at (n, 2) points, as an (n,) array.");
  py::class_<UniformDensity, Density, std::shared_ptr<UniformDensity>>(m, "Uniform", "phi = 1.")
      .def(py::init<>());
  py::class_<GaussianMixture, Density, std::shared_ptr<GaussianMixture>>(m, "GaussianMixture", R"doc(
phi(q) = sum_c weights[c] N(q; means[c], covs[c]) (normalised normal densities).

GaussianMixture(weights, means, covs): weights (c,) >= 0 (not all 0), means (c, 2),
covs (c, 2, 2) symmetric positive definite.)doc")
      .def(py::init(&make_gaussian_mixture), py::arg("weights"), py::arg("means"), py::arg("covs"))
      .def_property_readonly("total_weight", &GaussianMixture::total_weight);
  py::class_<RasterDensity, Density, std::shared_ptr<RasterDensity>>(m, "Raster", R"doc(
phi constant on each pixel of `image` spanning `bounds`, 0 outside.

Raster(image, bounds): image (rows, columns) of values >= 0 (not all 0), row 0 at the top
(largest y), taken as phi itself; bounds [[x_min, y_min], [x_max, y_max]].)doc")
      .def(py::init(&make_raster), py::arg("image"), py::arg("bounds"));
  py::class_<FunctionDensity, Density, std::shared_ptr<FunctionDensity>>(m, "FunctionDensity", R"doc(
phi given by a vectorised Python callable: phi(q) with q an (m, 2) float64 array returns (m,)
values, finite and >= 0. evaluate() calls it in large batches; exceptions it raises propagate.)doc")
      .def(py::init([](py::function f) { return std::make_shared<FunctionDensity>(std::move(f)); }),
           py::arg("phi"))
      .def_property_readonly("phi", &FunctionDensity::phi);
}

}  // namespace

std::shared_ptr<const Density> to_density(const py::handle& object) {
  if (object.is_none()) return std::make_shared<UniformDensity>();
  if (!py::isinstance<Density>(object)) {
    throw py::type_error("density must be a hovcov Density (Uniform, GaussianMixture, Raster, "
                         "FunctionDensity), got " + std::string(py::str(py::type::of(object).attr("__name__"))));
  }
  return object.cast<std::shared_ptr<Density>>();
}

std::shared_ptr<const CostFunction> to_cost(const py::handle& object) {
  if (object.is_none()) return std::make_shared<SumSqCost>();
  if (!py::isinstance<CostFunction>(object)) {
    throw py::type_error("cost must be a hovcov Cost (SumSq, Sum, PNorm, Max, BistaticRadar), got " +
                         std::string(py::str(py::type::of(object).attr("__name__"))));
  }
  return object.cast<std::shared_ptr<CostFunction>>();
}

coverage::Evaluation evaluate_without_gil(const OrderKDiagram& diagram, const Density& phi,
                                          const CostFunction& cost,
                                          const coverage::EvaluateOptions& options) {
  const auto* f = dynamic_cast<const FunctionDensity*>(&phi);
  if (f == nullptr) return coverage::evaluate(diagram, phi, cost, options);
  BatchedDensity batched(*f);
  for (int pass = 0;; ++pass) {
    if (pass == max_batched_passes) batched.go_pointwise();
    coverage::Evaluation e = coverage::evaluate(diagram, batched, cost, options);
    py::gil_scoped_acquire gil;
    if (!batched.fetch_missing()) return e;
  }
}

bool is_function_density(const Density& phi) {
  return dynamic_cast<const FunctionDensity*>(&phi) != nullptr;
}

coverage::Evaluation evaluate_released(const OrderKDiagram& diagram, const py::handle& density,
                                       const CostFunction& cost, const coverage::EvaluateOptions& options) {
  const std::shared_ptr<const Density> phi = to_density(density);
  py::gil_scoped_release release;
  return evaluate_without_gil(diagram, *phi, cost, options);
}

void bind_coverage(py::module_& m) {
  bind_densities(m);
  bind_costs(m);
  py::class_<PyEvaluation>(m, "Evaluation", R"doc(
The coverage cost and its derivatives at one configuration (coverage::evaluate).
H; gradient (n, 2) dH/dp_i; mass_W (n,) and centroid_W (n, 2) of each agent's W_i; per cell
(aligned with the diagram's cells) cell_H, cell_mass, cell_mass_centroid; error (estimated
absolute errors), method ('polygon_moments', 'raster_moments', 'distance_moments' or 'adaptive'), converged;
diagram, the OrderKDiagram it was made on.)doc")
      .def_property_readonly("H", [](const PyEvaluation& e) { return e.value->H; })
      .def_property_readonly("gradient", [](const PyEvaluation& e) { return points_array(e.value->gradient); })
      .def_property_readonly("mass_W", [](const PyEvaluation& e) { return vector_array(e.value->mass_W); })
      .def_property_readonly("centroid_W", [](const PyEvaluation& e) { return points_array(e.value->centroid_W); })
      .def_property_readonly("cell_H", [](const PyEvaluation& e) { return vector_array(e.value->cell_H); })
      .def_property_readonly("cell_mass", [](const PyEvaluation& e) { return vector_array(e.value->cell_mass); })
      .def_property_readonly("cell_mass_centroid", [](const PyEvaluation& e) { return points_array(e.value->cell_mass_centroid); })
      .def_property_readonly("error", [](const PyEvaluation& e) { return error_dict(e.value->error); })
      .def_property_readonly("method", [](const PyEvaluation& e) { return coverage::to_string(e.value->stats.method); })
      .def_property_readonly("converged", [](const PyEvaluation& e) { return e.value->stats.converged(); })
      .def_property_readonly("diagram", [](const PyEvaluation& e) { return std::const_pointer_cast<OrderKDiagram>(e.diagram); })
      .def("__repr__", [](const PyEvaluation& e) {
        std::ostringstream s;
        s.precision(17);
        s << "Evaluation(H=" << e.value->H << ", n=" << e.value->gradient.size() << ")";
        return s.str();
      });
  m.def("evaluate", &evaluate_py, py::arg("diagram"), py::arg("density") = py::none(),
        py::arg("cost") = py::none(), py::arg("rel_tol") = py::none(), py::arg("threads") = 0,
        py::arg("closed_forms") = true, R"doc(
H, dH/dp_i, M_W and C_W of a diagram under a density (default Uniform()) and a cost (default
SumSq()); rel_tol is the adaptive quadrature's relative accuracy (default 1e-10); threads as for
OrderKDiagram (results bitwise the same for any value); closed_forms=False forces the adaptive
quadrature. The GIL is released while the library integrates.)doc");
}

}  // namespace hovcov::python
