// SPDX-License-Identifier: GPL-3.0-or-later
// dC_W/dt at fixed positions for a density that moves (tracking.hpp).
#include "hovcov/control/tracking.hpp"

#include <tbb/parallel_for.h>

#include <Eigen/Core>
#include <algorithm>
#include <utility>
#include <vector>

#include "hovcov/control/control_config.hpp"

#include "hovcov/quadrature/adaptive_integration.hpp"
#include "hovcov/quadrature/raster_clipping.hpp"

namespace hovcov::control {

Points centroid_rates(const OrderKDiagram& diagram, const coverage::Evaluation& e,
                      const DensityOverTime& density, double t, double rel_tol) {
  const auto& cells = diagram.cells();
  // Per cell: (integral of dphi/dt, of x dphi/dt, of y dphi/dt).
  std::vector<Eigen::Vector3d> moments(cells.size(), Eigen::Vector3d::Zero());
  tbb::parallel_for(std::size_t{0}, cells.size(), [&](std::size_t c) {
    const OrderKCell& cell = cells[c];
    if (cell.polygon.size() < 3) return;  // narrower than the rounding: nothing to integrate
    if (const RasterGrid* pixels = density.rate_grid(t)) {  // piecewise constant: exact
      const PolygonMoments m = raster_moments(*pixels, cell.polygon);
      moments[c] = Eigen::Vector3d(m.area, m.first.x(), m.first.y());
      return;
    }
    AdaptiveOptions o;
    o.rel_tol = rel_tol;
    o.abs_tol = rel_tol * (c < e.cell_mass.size() ? e.cell_mass[c] : 0.0);
    const auto r = integrate_convex_polygon(cell.polygon, cell.centroid, [&](const Vec2& q) {
      const double d = density.rate(q, t);
      return Eigen::Vector3d(d, q.x() * d, q.y() * d);
    }, o);
    moments[c] = r.value;
  });
  const int n = diagram.num_sites();
  Points rates(static_cast<std::size_t>(n), Vec2::Zero());
  tbb::parallel_for(0, n, [&](int i) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (int c : diagram.cells_of(i)) sum += moments[static_cast<std::size_t>(c)];
    const double M = e.mass_W[static_cast<std::size_t>(i)];
    if (M > 0.0) {
      const Vec2& C = e.centroid_W[static_cast<std::size_t>(i)];
      rates[static_cast<std::size_t>(i)] = (Vec2(sum[1], sum[2]) - C * sum[0]) / M;
    }
  });
  return rates;
}

namespace {

// C_W of the agents at P + h x.
Points centroids_at(const OrderKDiagram& d, const Points& x, double h, const Density& phi, const CostFunction& f,
                    double rel_tol) {
  Points p = d.sites();
  for (std::size_t i = 0; i < p.size(); ++i) p[i] += h * x[i];
  coverage::EvaluateOptions o;
  o.rel_tol = rel_tol;
  return coverage::evaluate(OrderKDiagram(std::move(p), d.region(), d.order()), phi, f, o).centroid_W;
}

double diameter(const ConvexPolygon& q) {
  Vec2 lo = q.vertices()[0], hi = lo;
  for (const Vec2& v : q.vertices()) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  return (hi - lo).norm();
}

}  // namespace

Points tracking_feedforward(const ControllerOptions& o, const OrderKDiagram& d, const coverage::Evaluation& e,
                            const Density& phi_t, const CostFunction& f, const DensityOverTime& density, double t,
                            double rel_tol) {
  const Points rates = centroid_rates(d, e, density, t, rel_tol);
  const std::size_t n = rates.size();
  Points b(n), x;
  for (std::size_t i = 0; i < n; ++i) b[i] = o.gain * (e.centroid_W[i] - d.sites()[i]) + rates[i];
  x = b;
  // x_{j+1} = b + J x_j, J x by central differences of C_W along x.
  for (int term = 0; term < o.tracking_terms; ++term) {
    double largest = 0.0;
    for (const Vec2& xi : x) largest = std::max(largest, xi.norm());
    if (largest == 0.0) break;
    const double h = config::tracking_jacobian_step * diameter(d.region()) / largest;
    const Points plus = centroids_at(d, x, h, phi_t, f, rel_tol);
    const Points minus = centroids_at(d, x, -h, phi_t, f, rel_tol);
    for (std::size_t i = 0; i < n; ++i) x[i] = b[i] + (plus[i] - minus[i]) / (2.0 * h);
  }
  Points feedforward(n);
  for (std::size_t i = 0; i < n; ++i) feedforward[i] = x[i] - o.gain * (e.centroid_W[i] - d.sites()[i]);
  return feedforward;
}

}  // namespace hovcov::control
