// SPDX-License-Identifier: GPL-3.0-or-later
// Time-varying densities: moving Gaussian mixtures and callables (density_over_time.hpp).
#include "hovcov/density/density_over_time.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <utility>

#include "hovcov/density/function_density.hpp"
#include "hovcov/error.hpp"

namespace hovcov {
namespace {

[[noreturn]] void fail(std::size_t c, const std::string& what) {
  throw InvalidInput("gaussian_mixture: component " + std::to_string(c) + ": " + what);
}

void check_motion(std::size_t c, const MovingGaussianComponent& m) {
  if (!m.velocity.allFinite()) fail(c, "velocity is not finite");
  if (m.waypoints.size() == 1) fail(c, "waypoints: need at least 2 (or none)");
  for (std::size_t j = 0; j < m.waypoints.size(); ++j) {
    const GaussianWaypoint& w = m.waypoints[j];
    if (!std::isfinite(w.t) || !w.mean.allFinite() || !std::isfinite(w.weight)) {
      fail(c, "waypoint " + std::to_string(j) + " is not finite");
    }
    if (w.weight < 0) fail(c, "waypoint " + std::to_string(j) + ": weight is negative");
    if (j > 0 && !(w.t > m.waypoints[j - 1].t)) fail(c, "waypoint times must increase");
  }
}

}  // namespace

MovingGaussianMixture::MovingGaussianMixture(std::vector<MovingGaussianComponent> components)
    : components_(std::move(components)) {
  std::vector<GaussianComponent> at_zero;
  for (std::size_t c = 0; c < components_.size(); ++c) {
    check_motion(c, components_[c]);
    at_zero.push_back(components_[c].start);
  }
  const GaussianMixture checked(at_zero);  // the covariances and weights at t = 0
  // All weights zero at some waypoint time would leave phi = 0 there.
  for (const auto& m : components_) {
    for (const auto& w : m.waypoints) (void)GaussianMixture(components_at(w.t));
  }
  for (const auto& m : components_) {
    const Eigen::Matrix2d& cov = m.start.cov;
    const double off = 0.5 * (cov(0, 1) + cov(1, 0));
    const double det = cov(0, 0) * cov(1, 1) - off * off;
    Eigen::Matrix2d precision;
    precision << cov(1, 1), -off, -off, cov(0, 0);
    precision_.push_back(precision / det);
    normaliser_.push_back(1.0 / (2.0 * std::numbers::pi * std::sqrt(det)));
  }
}

MovingGaussianMixture::Motion MovingGaussianMixture::motion(std::size_t c, double t) const {
  const MovingGaussianComponent& m = components_[c];
  if (m.waypoints.empty()) return {m.start.mean + t * m.velocity, m.velocity, m.start.weight, 0.0};
  const auto& w = m.waypoints;
  if (t < w.front().t) return {w.front().mean, Vec2::Zero(), w.front().weight, 0.0};
  if (t >= w.back().t) return {w.back().mean, Vec2::Zero(), w.back().weight, 0.0};
  // The segment [t_j, t_{j+1}) holding t.
  const auto next = std::upper_bound(w.begin(), w.end(), t, [](double x, const GaussianWaypoint& p) { return x < p.t; });
  const GaussianWaypoint& a = *(next - 1);
  const GaussianWaypoint& b = *next;
  const double span = b.t - a.t, s = (t - a.t) / span;
  return {a.mean + s * (b.mean - a.mean), (b.mean - a.mean) / span, a.weight + s * (b.weight - a.weight),
          (b.weight - a.weight) / span};
}

std::vector<GaussianComponent> MovingGaussianMixture::components_at(double t) const {
  std::vector<GaussianComponent> out;
  for (std::size_t c = 0; c < components_.size(); ++c) {
    const Motion m = motion(c, t);
    out.push_back(GaussianComponent{m.weight, m.mean, components_[c].start.cov});
  }
  return out;
}

std::shared_ptr<const Density> MovingGaussianMixture::at(double t) const {
  return std::make_shared<const GaussianMixture>(components_at(t));
}

double MovingGaussianMixture::rate(const Vec2& q, double t) const {
  double sum = 0.0;
  for (std::size_t c = 0; c < components_.size(); ++c) {
    const Motion m = motion(c, t);
    const Vec2 d = q - m.mean;
    const Vec2 Pd = precision_[c] * d;
    const double N = normaliser_[c] * std::exp(-0.5 * d.dot(Pd));
    sum += N * (m.weight_rate + m.weight * Pd.dot(m.mean_rate));
  }
  return sum;
}

FunctionDensityOverTime::FunctionDensityOverTime(Function f, Function df)
    : f_(std::make_shared<const Function>(std::move(f))), df_(std::move(df)) {
  if (!*f_) throw InvalidInput("function density over time: no function given");
}

std::shared_ptr<const Density> FunctionDensityOverTime::at(double t) const {
  auto f = f_;
  return std::make_shared<const FunctionDensity<std::function<double(const Vec2&)>>>(
      std::function<double(const Vec2&)>([f, t](const Vec2& q) { return (*f)(q, t); }));
}

double FunctionDensityOverTime::rate(const Vec2& q, double t) const {
  if (df_) return df_(q, t);
  const double h = config::density_time_step * std::max(1.0, std::abs(t));
  return ((*f_)(q, t + h) - (*f_)(q, t - h)) / (2.0 * h);
}

}  // namespace hovcov
