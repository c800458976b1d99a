// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// AutoDiffCost: a user-defined cost from one callable, derivatives by the library.
///
/// In: a callable f templated on the scalar type S, called as f(d) with
/// d an `Eigen::Matrix<S, Eigen::Dynamic, 1>` of the k distances, returning exactly S. The
/// library calls it with S = double for values and with S = `hovcov::AutoDiffScalar`
/// (`Eigen::AutoDiffScalar<Eigen::VectorXd>`, forward mode, unsupported/Eigen/AutoDiff) for
/// df/dd_t, so write it once generically, e.g.
/// @code
///   auto f = []<class S>(const Eigen::Matrix<S, Eigen::Dynamic, 1>& d) -> S {
///     return d.maxCoeff() + 0.1 * d.sum();
///   };
///   AutoDiffCost cost("max_plus_sum", f);
/// @endcode
/// The return type must be spelled S (not `auto`): an AutoDiff expression such as
/// `0.5 * d.squaredNorm()` refers to temporaries of the callable's body and would dangle once
/// it returns. The concept `ScalarGenericCost` rejects such callables at compile time.
/// Use Eigen/ADL-friendly math (`using std::sqrt; sqrt(x)`, `d.sum()`, `d.norm()`); the
/// AutoDiff module overloads sqrt, exp, log, pow, abs, min, max, ... for AutoDiffScalar.
/// Symmetry and monotonicity (the `CostFunction` concept) are the user's promise; they are not
/// checked. `required_order` = 0 accepts every k >= 1, otherwise only that k.
/// Thread-safety: as safe as the callable's const call (a stateless lambda is).
#include <concepts>
#include <string>
#include <utility>

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include "hovcov/cost/cost_function.hpp"
#include "hovcov/error.hpp"

namespace hovcov {

/// The scalar the library differentiates with.
using AutoDiffScalar = Eigen::AutoDiffScalar<Eigen::VectorXd>;

/// A cost callable usable with both scalars.
template <class F>
concept ScalarGenericCost =
    requires(const F& f, const Eigen::VectorXd& v, const Eigen::Matrix<AutoDiffScalar, Eigen::Dynamic, 1>& a) {
      { f(v) } -> std::same_as<double>;
      { f(a) } -> std::same_as<AutoDiffScalar>;
    };

/// A cost from one generic callable; value by S = double, partials by forward-mode AutoDiff.
template <ScalarGenericCost F>
class AutoDiffCost final : public CostFunction {
 public:
  /// @param[in] name            reported by `name()` and in errors
  /// @param[in] f               the generic callable (see the file comment)
  /// @param[in] required_order  0 for any k, else the only k allowed
  AutoDiffCost(std::string name, F f, int required_order = 0)
      : name_(std::move(name)), f_(std::move(f)), required_order_(required_order) {}

  std::string name() const override { return name_; }
  void check_order(int k) const override {
    CostFunction::check_order(k);
    if (required_order_ != 0 && k != required_order_)
      throw InvalidInput("cost '" + name_ + "' needs order k = " + std::to_string(required_order_) +
                         ", got k = " + std::to_string(k));
  }
  double value(std::span<const double> d) const override {
    const Eigen::VectorXd v = Eigen::Map<const Eigen::VectorXd>(d.data(), static_cast<Eigen::Index>(d.size()));
    return static_cast<double>(f_(v));
  }
  double value_and_gradient(std::span<const double> d, std::span<double> df_dd) const override {
    const auto k = static_cast<Eigen::Index>(d.size());
    Eigen::Matrix<AutoDiffScalar, Eigen::Dynamic, 1> x(k);
    for (Eigen::Index t = 0; t < k; ++t) x[t] = AutoDiffScalar(d[static_cast<std::size_t>(t)], k, t);
    const AutoDiffScalar y = f_(x);
    // A result independent of d carries no derivative vector: its partials are 0.
    for (Eigen::Index t = 0; t < k; ++t)
      df_dd[static_cast<std::size_t>(t)] = t < y.derivatives().size() ? y.derivatives()[t] : 0.0;
    return y.value();
  }

 private:
  std::string name_;
  F f_;
  int required_order_;
};

}  // namespace hovcov
