// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Shared fixtures of the coverage tests: the densities and costs under test, random agents, and
// an independent reference integrator that never looks at the diagram.
#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <numeric>
#include <string>
#include <thread>
#include <vector>

#include "support/parallel_jobs.hpp"
#include "support/test_budget.hpp"
#include "hovcov/cost/bistatic_radar.hpp"
#include "hovcov/cost/cost_function.hpp"
#include "hovcov/cost/max.hpp"
#include "hovcov/cost/pnorm.hpp"
#include "hovcov/cost/sum.hpp"
#include "hovcov/cost/sum_sq.hpp"
#include "hovcov/density/function_density.hpp"
#include "hovcov/density/gaussian_mixture.hpp"
#include "hovcov/density/raster_density.hpp"
#include "hovcov/density/uniform_density.hpp"
#include "hovcov/geometry/convex_polygon.hpp"
#include "support/configurations.hpp"

namespace hovcov::test {

inline const Points& unit_square_outline() {
  static const Points q{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  return q;
}
inline ConvexPolygon unit_square() { return ConvexPolygon(unit_square_outline()); }

/// Agents uniform in the unit square.
inline Points random_agents(int n, std::uint64_t seed) {
  return random_sites_in(unit_square_outline(), n, seed);
}

// ---- densities -----------------------------------------------------------------------------

enum class DensityKind { uniform, gaussian, raster, function };
inline const std::vector<DensityKind>& all_density_kinds() {
  static const std::vector<DensityKind> v{DensityKind::uniform, DensityKind::gaussian,
                                          DensityKind::raster, DensityKind::function};
  return v;
}
inline std::string to_string(DensityKind d) {
  switch (d) {
    case DensityKind::uniform: return "uniform";
    case DensityKind::gaussian: return "gaussian";
    case DensityKind::raster: return "raster";
    case DensityKind::function: return "function";
  }
  return "?";
}

/// A two-component mixture inside the unit square.
inline GaussianMixture test_mixture() {
  GaussianComponent a, b;
  a.weight = 0.6;
  a.mean = Vec2(0.3, 0.4);
  a.cov << 0.04, 0.01, 0.01, 0.03;
  b.weight = 0.4;
  b.mean = Vec2(0.7, 0.75);
  b.cov << 0.02, 0.0, 0.0, 0.05;
  return GaussianMixture({a, b});
}

/// 8 x 8 pixels over the unit square (power-of-two edges, so a dyadic grid aligns with them),
/// values in [0.5, 1.36], all different in neighbouring pixels.
inline RasterGrid test_raster_grid() {
  RasterGrid g;
  g.width = g.height = 8;
  g.lower = Vec2(0, 0);
  g.upper = Vec2(1, 1);
  g.values.resize(64);
  for (int r = 0; r < 8; ++r)
    for (int c = 0; c < 8; ++c) g.values[static_cast<std::size_t>(r * 8 + c)] = 0.5 + ((r * 5 + c * 3) % 7) / 7.0;
  return g;
}

inline double smooth_function(const Vec2& q) { return 1.0 + q.x() * q.y() + 0.5 * std::sin(3 * q.x()); }

inline std::unique_ptr<Density> make_density(DensityKind kind) {
  switch (kind) {
    case DensityKind::uniform: return std::make_unique<UniformDensity>();
    case DensityKind::gaussian: return std::make_unique<GaussianMixture>(test_mixture());
    case DensityKind::raster: return std::make_unique<RasterDensity>(test_raster_grid());
    case DensityKind::function:
      return std::make_unique<FunctionDensity<double (*)(const Vec2&)>>(&smooth_function);
  }
  return nullptr;
}

// ---- costs ---------------------------------------------------------------------------------

enum class CostKind { sum_sq, sum, pnorm, max, bistatic_radar };
inline const std::vector<CostKind>& all_cost_kinds() {
  static const std::vector<CostKind> v{CostKind::sum_sq, CostKind::sum, CostKind::pnorm,
                                       CostKind::max, CostKind::bistatic_radar};
  return v;
}
inline std::string to_string(CostKind c) {
  switch (c) {
    case CostKind::sum_sq: return "sum_sq";
    case CostKind::sum: return "sum";
    case CostKind::pnorm: return "pnorm3";
    case CostKind::max: return "max";
    case CostKind::bistatic_radar: return "bistatic_radar";
  }
  return "?";
}
/// Radar parameters: the transition P_D ~ 1/2 lies at d_1 d_2 ~ sqrt(K / v_t) ~ 0.05, well
/// inside the cells of a handful of agents in the unit square.
inline constexpr double radar_K = 0.05;
inline constexpr double radar_pfa = 1e-4;

inline std::unique_ptr<CostFunction> make_test_cost(CostKind kind) {
  switch (kind) {
    case CostKind::sum_sq: return std::make_unique<SumSqCost>();
    case CostKind::sum: return std::make_unique<SumCost>();
    case CostKind::pnorm: return std::make_unique<PNormCost>(3.0);
    case CostKind::max: return std::make_unique<MaxCost>();
    case CostKind::bistatic_radar: return std::make_unique<BistaticRadarCost>(radar_K, radar_pfa);
  }
  return nullptr;
}
inline bool cost_accepts(CostKind c, int k) { return c != CostKind::bistatic_radar || k == 2; }

/// Whether a (cost, density, k) case of the all-combinations suites runs its body in this build.
/// Release: all of them. Sanitizer builds (support/test_budget.hpp): one order per cost x density,
/// rotating through 1, 2, 3, so every cost, density and order still runs; the radar (k = 2
/// only, and the slowest) with the uniform and raster densities.
inline bool runs_in_this_build(CostKind c, DensityKind d, int k) {
  if (!kSanitizedBuild) return true;
  if (c == CostKind::bistatic_radar) return static_cast<int>(d) % 2 == 0;
  return k == 1 + (static_cast<int>(c) + static_cast<int>(d)) % 3;
}

// ---- independent reference -----------------------------------------------------------------

/// What the reference integrates.
struct Reference {
  double H = 0;
  std::vector<double> mass_W;
  Points first_W;
  Points gradient;
  long leaves = 0;
};

/// Integrates over an axis-aligned box with tensor Gauss-Legendre (4 x 4) on a dyadic quadtree,
/// finding each node's k nearest agents directly (distance, then index: docs/mathematics.md's tie rule).
/// A square is refined (to `max_depth` below the `base` x `base` grid) when its sample points
/// (nodes, corners, edge midpoints) disagree on the ordered k-nearest list, or when an agent
/// lies within two square sizes of it (cone singularity). Knows nothing of OrderKDiagram.
/// Accuracy: squares crossed by a kink (cell edge, or a bisector within T for max) keep an
/// O(h^3) error, so about (edge length) h_min^2 in total; elsewhere the integrand is analytic.
/// phi must be constant on the base squares' subsquares where it jumps (rasters aligned with
/// the dyadic grid).
inline Reference reference_integration(const Points& sites, int k, const std::function<double(const Vec2&)>& phi,
                                       const CostFunction& cost, Vec2 lower = Vec2(0, 0),
                                       Vec2 upper = Vec2(1, 1), int base = 32, int max_depth = 9) {
  const int n = static_cast<int>(sites.size());
  Reference ref;
  ref.mass_W.assign(static_cast<std::size_t>(n), 0.0);
  ref.first_W.assign(static_cast<std::size_t>(n), Vec2::Zero());
  ref.gradient.assign(static_cast<std::size_t>(n), Vec2::Zero());
  // 4-point Gauss-Legendre on [-1, 1].
  const double x4[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563, 0.8611363115940526};
  const double w4[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461, 0.3478548451374538};
  std::vector<int> order(static_cast<std::size_t>(n));
  auto k_nearest = [&](const Vec2& q, std::vector<int>& out) {
    std::iota(order.begin(), order.end(), 0);
    std::partial_sort(order.begin(), order.begin() + k, order.end(), [&](int a, int b) {
      const double da = (q - sites[static_cast<std::size_t>(a)]).squaredNorm();
      const double db = (q - sites[static_cast<std::size_t>(b)]).squaredNorm();
      return da < db || (da == db && a < b);
    });
    out.assign(order.begin(), order.begin() + k);
  };
  std::vector<double> d(static_cast<std::size_t>(k)), df(static_cast<std::size_t>(k));
  std::vector<std::vector<int>> node_knn(16);
  std::vector<int> probe;
  std::function<void(Vec2, double, double, int)> square = [&](Vec2 lo, double hx, double hy, int depth) {
    std::array<Vec2, 16> nodes;  // no allocation per square: the sanitizer builds run millions
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j)
        nodes[static_cast<std::size_t>(4 * i + j)] = Vec2(lo.x() + 0.5 * hx * (1 + x4[i]), lo.y() + 0.5 * hy * (1 + x4[j]));
    bool smooth = true;
    if (depth < max_depth) {
      const double size = std::max(hx, hy);
      for (const Vec2& p : sites) {
        const Vec2 c = p.cwiseMax(lo).cwiseMin(lo + Vec2(hx, hy));
        if ((p - c).norm() <= 2 * size) smooth = false;
      }
    }
    for (int i = 0; i < 16; ++i) k_nearest(nodes[static_cast<std::size_t>(i)], node_knn[static_cast<std::size_t>(i)]);
    if (smooth && depth < max_depth) {
      for (int i = 1; i < 16 && smooth; ++i) smooth = node_knn[static_cast<std::size_t>(i)] == node_knn[0];
      for (int a = 0; a <= 2 && smooth; ++a)
        for (int b = 0; b <= 2 && smooth; ++b) {
          k_nearest(Vec2(lo.x() + 0.5 * a * hx, lo.y() + 0.5 * b * hy), probe);
          smooth = probe == node_knn[0];
        }
    }
    if (!smooth && depth < max_depth) {
      for (int a = 0; a < 2; ++a)
        for (int b = 0; b < 2; ++b) square(lo + Vec2(0.5 * a * hx, 0.5 * b * hy), 0.5 * hx, 0.5 * hy, depth + 1);
      return;
    }
    ++ref.leaves;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) {
        const Vec2& q = nodes[static_cast<std::size_t>(4 * i + j)];
        const std::vector<int>& T = node_knn[static_cast<std::size_t>(4 * i + j)];
        const double w = 0.25 * hx * hy * w4[i] * w4[j] * phi(q);
        if (w == 0) continue;
        for (int t = 0; t < k; ++t) d[static_cast<std::size_t>(t)] = (q - sites[static_cast<std::size_t>(T[static_cast<std::size_t>(t)])]).norm();
        const double f = cost.value_and_gradient(d, df);
        ref.H += w * f;
        for (int t = 0; t < k; ++t) {
          const auto a = static_cast<std::size_t>(T[static_cast<std::size_t>(t)]);
          ref.mass_W[a] += w;
          ref.first_W[a] += w * q;
          if (d[static_cast<std::size_t>(t)] > 0)
            ref.gradient[a] += (w * df[static_cast<std::size_t>(t)] / d[static_cast<std::size_t>(t)]) * (sites[a] - q);
        }
      }
  };
  const double hx = (upper.x() - lower.x()) / base, hy = (upper.y() - lower.y()) / base;
  for (int a = 0; a < base; ++a)
    for (int b = 0; b < base; ++b) square(lower + Vec2(a * hx, b * hy), hx, hy, 0);
  return ref;
}


/// Largest |a_i - b_i| over the coordinates of two point lists.
inline double max_abs_diff(const Points& a, const Points& b) {
  double m = 0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, (a[i] - b[i]).cwiseAbs().maxCoeff());
  return m;
}
inline double max_abs(const Points& a) {
  double m = 0;
  for (const Vec2& v : a) m = std::max(m, v.cwiseAbs().maxCoeff());
  return m;
}

}  // namespace hovcov::test
