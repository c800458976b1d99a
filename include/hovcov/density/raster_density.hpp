// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// RasterDensity: phi constant on each pixel of an image spanning given bounds, 0 outside.
///
/// In: a `RasterGrid` (values >= 0, row 0 at the top), or an image file (PGM P2/P5, 8 or 16 bit;
/// greyscale PNG) with phi = sample / maxval, and the bounds lower < upper it spans.
/// Out: phi(q) = the value of the pixel containing q for q in the closed bounds (on a shared
/// pixel edge the pixel to the right / below; the last column and the bottom row own the upper
/// and lower bound), 0 outside. `raster_grid()` exposes the pixels to the quadrature, with their
/// per-row prefix sums (`raster_row_sums()`, 3 doubles per pixel, built once at construction).
/// @throws InvalidInput for: bounds not finite or not lower < upper in both coordinates, a grid
/// whose size does not match its values, a negative, NaN or infinite value, every value zero;
/// for files, also what `read_grey_image` throws (the message names the path).
#include <filesystem>
#include <memory>

#include "hovcov/density/density.hpp"
#include "hovcov/density/grey_image.hpp"
#include "hovcov/density/raster_grid.hpp"
#include "hovcov/quadrature/raster_row_sums.hpp"

namespace hovcov {

/// phi from a pixel grid (see the file comment). Thread-safety: immutable, const calls concurrent.
class RasterDensity final : public Density {
 public:
  /// @param[in] grid  width*height values (row-major, row 0 at the top) and bounds
  /// @throws InvalidInput  as listed in the file comment
  explicit RasterDensity(RasterGrid grid);
  /// phi = sample / maxval over the bounds [lower, upper] (region units).
  /// @throws InvalidInput  as listed in the file comment
  RasterDensity(const GreyImage& image, const Vec2& lower, const Vec2& upper);
  /// Loads a PGM or PNG file (see grey_image.hpp) spanning [lower, upper].
  /// @throws FileReadError, InvalidInput  naming the path
  static RasterDensity from_file(const std::filesystem::path& path, const Vec2& lower,
                                 const Vec2& upper);

  double value(const Vec2& q) const override;
  const RasterGrid* raster_grid() const override { return &grid_; }
  /// The grid's per-row prefix sums, built once by the constructor (copies share them).
  const RasterRowSums* raster_row_sums() const override { return sums_.get(); }
  /// The validated pixel grid.
  const RasterGrid& grid() const { return grid_; }

 private:
  RasterGrid grid_;
  std::shared_ptr<const RasterRowSums> sums_;
};

}  // namespace hovcov
