// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// FunctionDensity: wraps any user callable phi(q) as a `Density`.
///
/// In: a callable `const F&` with `double(const Vec2&)` semantics (`PointFunction`), which must
/// return values >= 0 and be safe to call concurrently. Not checked per call (it is on the
/// quadrature's hot path); a negative value makes the coverage cost meaningless.
#include <utility>

#include "hovcov/density/density.hpp"

namespace hovcov {

/// phi(q) = f(q) for a user callable f (see the file comment). Not uniform, not a raster: the
/// quadrature integrates it adaptively. Thread-safety: as safe as `f`'s const call.
template <PointFunction F>
class FunctionDensity final : public Density {
 public:
  /// @param[in] f  the callable, copied or moved in; no exceptions of its own
  explicit FunctionDensity(F f) : f_(std::move(f)) {}
  double value(const Vec2& q) const override { return static_cast<double>(f_(q)); }

 private:
  F f_;
};

/// Deduction helper: `auto phi = make_function_density([](const Vec2& q) { ... });`
template <PointFunction F>
FunctionDensity<std::decay_t<F>> make_function_density(F&& f) {
  return FunctionDensity<std::decay_t<F>>(std::forward<F>(f));
}

}  // namespace hovcov
