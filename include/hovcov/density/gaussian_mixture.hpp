// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// GaussianMixture: phi(q) = sum_c weight_c N(q; mean_c, cov_c), normalised bivariate normals.
///
/// In: c >= 1 components, each a weight >= 0, a mean (2) and a covariance (2 by 2, symmetric
/// positive definite). The weights need not sum to 1 (phi integrates to their sum over the
/// plane); at least one must be positive.
/// @throws InvalidInput naming the component (0-based) for: no components, NaN or infinite
/// entries, a negative weight, a covariance that is not symmetric (beyond
/// `config::covariance_symmetry_rel_tol` of its largest entry) or not positive definite; and
/// for all weights zero.
#include <vector>

#include <Eigen/Core>

#include "hovcov/density/density.hpp"

namespace hovcov {

namespace config {
/// |cov(0,1) - cov(1,0)| allowed, relative to the largest |entry| of the covariance.
inline constexpr double covariance_symmetry_rel_tol = 1e-12;
}  // namespace config

/// One normal component.
struct GaussianComponent {
  double weight = 1.0;                                 ///< >= 0
  Vec2 mean = Vec2::Zero();                            ///< in the region's units
  Eigen::Matrix2d cov = Eigen::Matrix2d::Identity();  ///< 2 by 2, symmetric positive definite
};

/// The mixture density (see the file comment). Thread-safety: immutable, const calls concurrent.
class GaussianMixture final : public Density {
 public:
  /// @param[in] components  c components (see the file comment)
  /// @throws InvalidInput  as listed in the file comment
  explicit GaussianMixture(std::vector<GaussianComponent> components);
  double value(const Vec2& q) const override;
  /// The components as given.
  const std::vector<GaussianComponent>& components() const { return components_; }
  /// Sum of the weights: the integral of phi over the plane.
  double total_weight() const { return total_weight_; }

 private:
  struct Prepared {
    Vec2 mean;
    Eigen::Matrix2d precision;  // cov^-1
    double scale;               // weight / (2 pi sqrt(det cov))
  };
  std::vector<GaussianComponent> components_;
  std::vector<Prepared> prepared_;
  double total_weight_ = 0.0;
};

}  // namespace hovcov
