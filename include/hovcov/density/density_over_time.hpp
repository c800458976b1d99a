// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Time-varying densities phi(q, t) (docs/mathematics.md, "Densities that move").
///
/// Concept: a `DensityOverTime` gives, for every time t, the density phi(., t) as an ordinary
/// `Density` (so every closed form and quadrature of coverage::evaluate applies at that instant)
/// and the time derivative dphi/dt(q, t), which the tracking law integrates over the cells
/// (control/tracking.hpp). Immutable after construction; const calls may run concurrently.
///
/// Models:
///   - `MovingGaussianMixture`: components whose mean moves at a constant velocity, or whose
///     mean and weight move piecewise linearly between waypoints (t_j, mean_j, weight_j), held at
///     the first / last waypoint outside their time span. dphi/dt is exact:
///       dphi/dt = sum_c [ dw_c/dt N_c(q) + w_c N_c(q) (q - m_c)^T Sigma_c^-1 dm_c/dt ],
///     taking at a waypoint time the derivative of the segment that starts there.
///   - `RasterSequence` (raster_sequence.hpp): images with times, linear in time between them.
///   - `FunctionDensityOverTime`: any callable phi(q, t) (C++), with its derivative given, or
///     taken by central differences in t (step `config::density_time_step`).
#include <functional>
#include <memory>
#include <vector>

#include "hovcov/density/density.hpp"
#include "hovcov/density/gaussian_mixture.hpp"
#include "hovcov/density/raster_grid.hpp"
#include "hovcov/geometry/vec2.hpp"

namespace hovcov {

namespace config {
/// Central-difference step in t (times max(1, |t|)) of FunctionDensityOverTime without a rate.
inline constexpr double density_time_step = 1e-5;
}  // namespace config

/// phi(q, t) (see the file comment).
class DensityOverTime {
 public:
  virtual ~DensityOverTime() = default;
  /// phi(., t), valid while the returned pointer lives.
  virtual std::shared_ptr<const Density> at(double t) const = 0;
  /// dphi/dt at (q, t).
  virtual double rate(const Vec2& q, double t) const = 0;
  /// dphi/dt(., t) as pixels when it is constant on each pixel of a grid (RasterSequence), else
  /// null: the tracking law then integrates it exactly (raster_moments) instead of by quadrature.
  /// Valid while the model lives.
  virtual const RasterGrid* rate_grid(double t) const {
    (void)t;
    return nullptr;
  }

 protected:
  /// @cond INTERNAL
  DensityOverTime() = default;
  DensityOverTime(const DensityOverTime&) = default;
  DensityOverTime& operator=(const DensityOverTime&) = default;
  /// @endcond
};

/// A point a Gaussian's mean (and weight) passes at time t.
struct GaussianWaypoint {
  double t = 0.0;            ///< time, strictly increasing along a component's waypoints
  Vec2 mean = Vec2::Zero();  ///< the mean at t
  double weight = 1.0;       ///< the weight at t, >= 0
};

/// One moving component: `start` at t = 0 moving at `velocity`, or along `waypoints` when given
/// (then `start`'s mean and weight are unused; its covariance is the component's).
struct MovingGaussianComponent {
  GaussianComponent start;                ///< weight, mean and covariance at t = 0
  Vec2 velocity = Vec2::Zero();           ///< dm/dt (constant) when there are no waypoints
  std::vector<GaussianWaypoint> waypoints;  ///< none, or >= 2 with increasing times
};

/// A Gaussian mixture whose means and weights move (see the file comment).
/// @throws InvalidInput naming the component: as GaussianMixture, a non-finite velocity, one
///         waypoint, waypoint times not increasing or not finite, a negative weight; all
///         weights zero at some waypoint time.
class MovingGaussianMixture final : public DensityOverTime {
 public:
  explicit MovingGaussianMixture(std::vector<MovingGaussianComponent> components);
  std::shared_ptr<const Density> at(double t) const override;
  double rate(const Vec2& q, double t) const override;
  /// The components at time t (weights, means; covariances as given).
  std::vector<GaussianComponent> components_at(double t) const;
  /// The components as given.
  const std::vector<MovingGaussianComponent>& components() const { return components_; }

 private:
  struct Motion {
    Vec2 mean, mean_rate;
    double weight, weight_rate;
  };
  Motion motion(std::size_t c, double t) const;
  std::vector<MovingGaussianComponent> components_;
  std::vector<Eigen::Matrix2d> precision_;
  std::vector<double> normaliser_;  // 1 / (2 pi sqrt(det cov))
};

/// phi(q, t) = f(q, t) for a callable f, with dphi/dt = df(q, t) when given, else central
/// differences. f must return values >= 0 and be safe to call concurrently.
class FunctionDensityOverTime final : public DensityOverTime {
 public:
  using Function = std::function<double(const Vec2&, double)>;
  /// @param[in] f   phi(q, t)
  /// @param[in] df  dphi/dt(q, t), or empty
  explicit FunctionDensityOverTime(Function f, Function df = {});
  std::shared_ptr<const Density> at(double t) const override;
  double rate(const Vec2& q, double t) const override;

 private:
  std::shared_ptr<const Function> f_;
  Function df_;
};

}  // namespace hovcov
