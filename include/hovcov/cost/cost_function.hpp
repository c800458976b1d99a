// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The CostFunction concept and the polymorphic `hovcov::CostFunction` interface.
///
/// Concept (docs/mathematics.md, "Cost"). A cost is f(d_1, ..., d_k) of the distances d_t = |q - p_t| >= 0
/// from a point q to the k agents of its cell, with
///   - symmetry: f is unchanged by permuting the d_t (so the order of `d` does not matter);
///   - monotonicity: f is non-decreasing in every d_t (Lemma 1: then the minimising k-subset is
///     the k nearest agents, and H is the sum over order-k cells);
///   - a value and the partials df/dd_t at every d >= 0, finite (at kinks a documented
///     one-sided or averaged choice; at d_t = 0 a finite limit);
///   - a set of orders k it accepts (`check_order`), e.g. bistatic radar needs k = 2;
///   - immutability after construction: calls may run concurrently.
/// Arguments are not validated per call (the quadrature's hot path): d has k >= 1 finite
/// entries >= 0 and `df_dd` has the same length.
///
/// Models: `SumSqCost` (sum_sq), `SumCost` (sum), `PNormCost` (pnorm), `MaxCost` (max),
/// `BistaticRadarCost` (bistatic_radar), `AutoDiffCost<F>` (a user callable, derivatives by
/// automatic differentiation). `make_cost` builds the named ones from scenario keys.
/// Distances are in the region's units; f's unit is the user's.
#include <span>
#include <string>

namespace hovcov {

/// The cost interface (see the concept in the file comment). Derive from it for a cost with
/// hand-written partials, or use `AutoDiffCost` to have them derived.
class CostFunction {
 public:
  virtual ~CostFunction() = default;
  /// The scenario name ("sum_sq", ...).
  virtual std::string name() const = 0;
  /// Throws InvalidInput naming the cost if it cannot be used at order `k` (default: k >= 1).
  virtual void check_order(int k) const;
  /// f(d).  @param[in] d  k distances >= 0
  virtual double value(std::span<const double> d) const = 0;
  /// f(d) and df/dd_t.  @param[in] d  k distances  @param[out] df_dd  k partials
  virtual double value_and_gradient(std::span<const double> d, std::span<double> df_dd) const = 0;
  /// True for f = 1/2 sum d_t^2 (hook for the closed forms with polygon moments).
  virtual bool is_sum_sq() const { return false; }
  /// Where f is linear in the distances with constant partials (hook for the exact distance
  /// integrals, `distance_moments`): nowhere, everywhere (sum), or on each region where the
  /// order of the distances is fixed, i.e. between the bisectors of the sites (max).
  enum class LinearForm { none, everywhere, between_bisectors };
  /// @return how f is linear in the distances (default: not)
  virtual LinearForm linear_form() const { return LinearForm::none; }

 protected:
  /// @cond INTERNAL
  CostFunction() = default;
  CostFunction(const CostFunction&) = default;
  CostFunction& operator=(const CostFunction&) = default;
  /// @endcond
};

}  // namespace hovcov
