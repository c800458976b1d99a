// SPDX-License-Identifier: GPL-3.0-or-later
// Agent models: single integrator, unicycle (point ahead), double integrator (agent_dynamics.hpp).
#include "hovcov/control/agent_dynamics.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "hovcov/error.hpp"

namespace hovcov::control {

std::string_view to_string(AgentModel model) {
  switch (model) {
    case AgentModel::single_integrator: return "single_integrator";
    case AgentModel::unicycle: return "unicycle";
    case AgentModel::double_integrator: return "double_integrator";
  }
  return "?";
}

namespace {

void check_limit(double value, const char* name) {
  // +inf is "no limit"; NaN, 0 and negatives are errors.
  if (!(value > 0.0)) {
    throw InvalidInput(std::string("agents.dynamics: ") + name + " must be > 0, got " + std::to_string(value));
  }
}

}  // namespace

void validate(const AgentDynamics& d, int n) {
  switch (d.model) {
    case AgentModel::single_integrator: return;
    case AgentModel::unicycle:
      check_limit(d.max_speed, "max_speed");
      check_limit(d.max_turn_rate, "max_turn_rate");
      if (!(d.lookahead > 0.0) || !std::isfinite(d.lookahead)) {
        throw InvalidInput("agents.dynamics: lookahead must be finite and > 0");
      }
      if (d.initial_headings.size() > 1 && d.initial_headings.size() != static_cast<std::size_t>(n)) {
        throw InvalidInput("agents.dynamics: headings: expected 1 or " + std::to_string(n) + " values, got " +
                           std::to_string(d.initial_headings.size()));
      }
      for (double theta : d.initial_headings) {
        if (!std::isfinite(theta)) throw InvalidInput("agents.dynamics: headings must be finite");
      }
      return;
    case AgentModel::double_integrator:
      check_limit(d.max_accel, "max_accel");
      if (!(d.damping >= 0.0) || !std::isfinite(d.damping)) {
        throw InvalidInput("agents.dynamics: damping must be finite and >= 0");
      }
      if (!d.initial_velocities.empty() && d.initial_velocities.size() != static_cast<std::size_t>(n)) {
        throw InvalidInput("agents.dynamics: velocities: expected " + std::to_string(n) + " values, got " +
                           std::to_string(d.initial_velocities.size()));
      }
      for (const Vec2& v : d.initial_velocities) {
        if (!v.allFinite()) throw InvalidInput("agents.dynamics: velocities must be finite");
      }
      return;
  }
}

int extra_per_agent(AgentModel model) {
  switch (model) {
    case AgentModel::single_integrator: return 0;
    case AgentModel::unicycle: return 1;
    case AgentModel::double_integrator: return 2;
  }
  return 0;
}

Eigen::VectorXd initial_extra_state(const AgentDynamics& d, int n) {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(extra_per_agent(d.model)) * n);
  if (d.model == AgentModel::unicycle && !d.initial_headings.empty()) {
    for (int i = 0; i < n; ++i) x[i] = d.initial_headings.size() == 1 ? d.initial_headings[0] : d.initial_headings[i];
  }
  if (d.model == AgentModel::double_integrator && !d.initial_velocities.empty()) {
    for (int i = 0; i < n; ++i) {
      x[2 * i] = d.initial_velocities[i].x();
      x[2 * i + 1] = d.initial_velocities[i].y();
    }
  }
  return x;
}

namespace {

void unicycle_rate(const AgentDynamics& d, const Eigen::VectorXd& x, const Points& w, ModelRate& out) {
  const auto n = static_cast<Eigen::Index>(w.size());
  for (Eigen::Index i = 0; i < n; ++i) {
    const double theta = x[2 * n + i];
    const double c = std::cos(theta), s = std::sin(theta);
    const Vec2& wi = w[i];
    // Point ahead: [v, l omega] = R(theta)^T w, then each input clamped to its limit.
    const double v = std::clamp(c * wi.x() + s * wi.y(), -d.max_speed, d.max_speed);
    const double omega = std::clamp((-s * wi.x() + c * wi.y()) / d.lookahead, -d.max_turn_rate, d.max_turn_rate);
    out.velocities[i] = Vec2(v * c, v * s);
    out.inputs[i] = Vec2(v, omega);
    out.rate[2 * i] = v * c;
    out.rate[2 * i + 1] = v * s;
    out.rate[2 * n + i] = omega;
    out.max_rate = std::max(out.max_rate, std::hypot(v, d.lookahead * omega));
  }
}

void double_integrator_rate(const AgentDynamics& d, const Eigen::VectorXd& x, const Points& w, ModelRate& out) {
  const auto n = static_cast<Eigen::Index>(w.size());
  for (Eigen::Index i = 0; i < n; ++i) {
    const Vec2 v(x[2 * n + 2 * i], x[2 * n + 2 * i + 1]);
    Vec2 u = w[i] - d.damping * v;
    const double a = u.norm();
    if (a > d.max_accel) u *= d.max_accel / a;
    out.velocities[i] = v;
    out.inputs[i] = u;
    out.rate[2 * i] = v.x();
    out.rate[2 * i + 1] = v.y();
    out.rate[2 * n + 2 * i] = u.x();
    out.rate[2 * n + 2 * i + 1] = u.y();
    out.max_rate = std::max(out.max_rate, std::sqrt(v.squaredNorm() + u.squaredNorm()));
  }
}

}  // namespace

ModelRate model_rate(const AgentDynamics& d, const Eigen::VectorXd& x, const Points& w) {
  ModelRate out;
  const auto n = static_cast<Eigen::Index>(w.size());
  out.rate.resize(x.size());
  if (d.model == AgentModel::single_integrator) {
    for (Eigen::Index i = 0; i < n; ++i) {
      out.rate[2 * i] = w[i].x();
      out.rate[2 * i + 1] = w[i].y();
      out.max_rate = std::max(out.max_rate, w[i].norm());
    }
    out.velocities = w;  // inputs stay empty: the commands are the velocities
    return out;
  }
  out.velocities.resize(w.size());
  out.inputs.resize(w.size());
  if (d.model == AgentModel::unicycle) {
    unicycle_rate(d, x, w, out);
  } else {
    double_integrator_rate(d, x, w, out);
  }
  return out;
}

}  // namespace hovcov::control
