// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The Density concept and the polymorphic `hovcov::Density` interface.
///
/// Concept (what every density provides). A density is a function phi: R^2 -> [0, inf) that
///   - is defined at every point of the plane (0 where it has no support, never NaN),
///   - is bounded on bounded sets, and measurable (piecewise continuous is enough),
///   - is immutable after construction, so `value` may be called concurrently,
/// and tells the quadrature what it may exploit:
///   - `is_uniform()`: phi is a constant c everywhere (then c = value(any point)); integrals
///     of polynomial costs have closed forms (`polygon_moments`).
///   - `raster_grid()`: phi is constant on each pixel of a grid and 0 outside its bounds; the
///     quadrature clips cells against the pixels (`for_each_raster_piece`) instead of
///     integrating across the jumps.
///   - otherwise phi is assumed smooth enough for adaptive Gauss rules.
/// phi need not integrate to 1 (the coverage cost scales with it).
///
/// Models: `UniformDensity`, `GaussianMixture`, `RasterDensity`, `FunctionDensity<F>` (any
/// callable). A C++20 concept `PointFunction` states what a callable must be to wrap.
#include <concepts>

#include "hovcov/density/raster_grid.hpp"
#include "hovcov/geometry/vec2.hpp"

namespace hovcov {

struct RasterRowSums;  // hovcov/quadrature/raster_row_sums.hpp

/// A callable phi(q) -> double, q a point of the plane.
template <class F>
concept PointFunction = std::invocable<const F&, const Vec2&> &&
    std::convertible_to<std::invoke_result_t<const F&, const Vec2&>, double>;

/// The density interface (see the concept in the file comment). Derive from it for a density
/// of your own, or wrap a callable with `make_function_density`.
class Density {
 public:
  virtual ~Density() = default;
  /// phi(q) >= 0.
  virtual double value(const Vec2& q) const = 0;
  /// True if phi is the same constant everywhere (hook for closed forms).
  virtual bool is_uniform() const { return false; }
  /// The pixel grid when phi is piecewise constant on it and 0 outside, else nullptr.
  virtual const RasterGrid* raster_grid() const { return nullptr; }
  /// With `raster_grid()`: its per-row prefix sums when the density keeps them (then the
  /// closed forms integrate whole pixels from them), else nullptr.
  virtual const RasterRowSums* raster_row_sums() const { return nullptr; }
  /// Same as `value(q)`.
  double operator()(const Vec2& q) const { return value(q); }

 protected:
  /// @cond INTERNAL
  Density() = default;
  Density(const Density&) = default;
  Density& operator=(const Density&) = default;
  /// @endcond
};

}  // namespace hovcov
