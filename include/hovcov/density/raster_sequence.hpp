// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// RasterSequence: a density that moves given as images with times (docs/mathematics.md,
/// "Densities that move").
///
/// In: frames (t_j, grid_j), j = 0..m-1, m >= 2, times strictly increasing, every grid of the
/// same width, height and bounds (values >= 0, not all zero: as RasterDensity).
/// Out: phi(q, t) linear in time between frames, pixel by pixel:
///   phi(., t) = (1 - s) phi_j + s phi_{j+1},  s = (t - t_j) / (t_{j+1} - t_j),  t_j <= t < t_{j+1};
/// held at the first frame before t_0 and at the last after t_{m-1}. So dphi/dt is exact and
/// piecewise constant in time: (phi_{j+1} - phi_j) / (t_{j+1} - t_j) on [t_j, t_{j+1}) (the
/// segment that starts at a frame time), 0 before t_0 and from t_{m-1} on. It is constant on each
/// pixel too, and `rate_grid` hands it to the tracking law as pixels, which integrates it
/// exactly over the cells (raster_moments).
/// Thread-safety: immutable after construction; const calls may run concurrently.
#include <memory>
#include <vector>

#include "hovcov/density/density_over_time.hpp"
#include "hovcov/density/raster_density.hpp"
#include "hovcov/density/raster_grid.hpp"

namespace hovcov {

/// One image of a sequence and its time.
struct RasterFrame {
  double t = 0.0;   ///< time, strictly increasing along the frames
  RasterGrid grid;  ///< phi at t (as RasterDensity's grid)
};

/// phi(q, t) from frames (see the file comment).
class RasterSequence final : public DensityOverTime {
 public:
  /// @throws InvalidInput  fewer than 2 frames; a time not finite or not after the previous one;
  ///                       a grid of another size or bounds than frame 0's; what RasterDensity
  ///                       throws for a grid (each message names the frame)
  explicit RasterSequence(std::vector<RasterFrame> frames);
  std::shared_ptr<const Density> at(double t) const override;
  double rate(const Vec2& q, double t) const override;
  const RasterGrid* rate_grid(double t) const override;
  /// The frames' densities, in order.
  const std::vector<std::shared_ptr<const RasterDensity>>& frames() const { return frames_; }
  /// The frames' times.
  const std::vector<double>& times() const { return times_; }

 private:
  // The segment j with t_j <= t < t_{j+1}; -1 before t_0, m - 1 from t_{m-1} on.
  int segment(double t) const;
  std::vector<double> times_;
  std::vector<std::shared_ptr<const RasterDensity>> frames_;
  std::vector<RasterGrid> rates_;  // per segment: (phi_{j+1} - phi_j) / (t_{j+1} - t_j)
  RasterGrid zero_;                // the rate outside [t_0, t_{m-1})
};

}  // namespace hovcov
