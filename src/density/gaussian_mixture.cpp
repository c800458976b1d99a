// SPDX-License-Identifier: GPL-3.0-or-later
#include "hovcov/density/gaussian_mixture.hpp"

#include <cmath>
#include <numbers>
#include <sstream>
#include <string>

#include "hovcov/error.hpp"

namespace hovcov {
namespace {

[[noreturn]] void fail(std::size_t c, const std::string& what) {
  throw InvalidInput("gaussian_mixture: component " + std::to_string(c) + ": " + what);
}

std::string matrix_text(const Eigen::Matrix2d& m) {
  std::ostringstream s;
  s.precision(17);
  s << "[[" << m(0, 0) << ", " << m(0, 1) << "], [" << m(1, 0) << ", " << m(1, 1) << "]]";
  return s.str();
}

}  // namespace

GaussianMixture::GaussianMixture(std::vector<GaussianComponent> components)
    : components_(std::move(components)) {
  if (components_.empty()) throw InvalidInput("gaussian_mixture: needs at least one component");
  for (std::size_t c = 0; c < components_.size(); ++c) {
    const auto& g = components_[c];
    if (!std::isfinite(g.weight)) fail(c, "weight " + std::to_string(g.weight) + " is not finite");
    if (g.weight < 0) fail(c, "weight " + std::to_string(g.weight) + " is negative");
    if (!g.mean.allFinite()) fail(c, "mean is not finite");
    if (!g.cov.allFinite()) fail(c, "covariance " + matrix_text(g.cov) + " is not finite");
    const double scale = g.cov.cwiseAbs().maxCoeff();
    if (std::abs(g.cov(0, 1) - g.cov(1, 0)) > config::covariance_symmetry_rel_tol * scale)
      fail(c, "covariance " + matrix_text(g.cov) + " is not symmetric");
    const double off = 0.5 * (g.cov(0, 1) + g.cov(1, 0));
    const double det = g.cov(0, 0) * g.cov(1, 1) - off * off;
    if (!(g.cov(0, 0) > 0) || !(det > 0))
      fail(c, "covariance " + matrix_text(g.cov) + " is not positive definite");
    Eigen::Matrix2d precision;
    precision << g.cov(1, 1), -off, -off, g.cov(0, 0);
    precision /= det;
    prepared_.push_back({g.mean, precision, g.weight / (2.0 * std::numbers::pi * std::sqrt(det))});
    total_weight_ += g.weight;
  }
  if (!(total_weight_ > 0)) throw InvalidInput("gaussian_mixture: all weights are zero");
}

double GaussianMixture::value(const Vec2& q) const {
  double sum = 0.0;
  for (const auto& g : prepared_) {
    const Vec2 d = q - g.mean;
    sum += g.scale * std::exp(-0.5 * d.dot(g.precision * d));
  }
  return sum;
}

}  // namespace hovcov
