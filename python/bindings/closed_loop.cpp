// SPDX-License-Identifier: GPL-3.0-or-later
// The centralised closed loop for velocity fields from Python (closed_loop.hpp).
#include "closed_loop.hpp"

#include <algorithm>
#include <boost/numeric/odeint.hpp>
#include <boost/numeric/odeint/external/eigen/eigen.hpp>
#include <cmath>
#include <optional>
#include <string>

#include "hovcov/control/controller.hpp"
#include "hovcov/error.hpp"

namespace hovcov::python {

namespace {

namespace odeint = boost::numeric::odeint;
using State = Eigen::VectorXd;

Points to_points(const State& x) {
  Points p(static_cast<std::size_t>(x.size() / 2));
  for (std::size_t i = 0; i < p.size(); ++i) p[i] = Vec2(x[2 * i], x[2 * i + 1]);
  return p;
}
State to_state(const Points& p) {
  State x(2 * static_cast<Eigen::Index>(p.size()));
  for (std::size_t i = 0; i < p.size(); ++i) {
    x[2 * i] = p[i].x();
    x[2 * i + 1] = p[i].y();
  }
  return x;
}

void validate(const ConvexPolygon& region, const Points& initial, const control::IntegratorOptions& in) {
  if (initial.size() < 2) throw InvalidInput("simulate: at least 2 agents are needed");
  for (std::size_t i = 0; i < initial.size(); ++i) {
    if (!initial[i].allFinite() || !region.contains(initial[i])) {
      throw InvalidInput("simulate: initial agent " + std::to_string(i) + " is not inside the region");
    }
  }
  if (!(in.dt > 0.0) || !std::isfinite(in.dt)) throw InvalidInput("integrator: dt must be finite and > 0");
  if (!(in.t_end > 0.0) || !std::isfinite(in.t_end)) throw InvalidInput("integrator: t_end must be finite and > 0");
  if (!(in.tolerance > 0.0) || !std::isfinite(in.tolerance)) {
    throw InvalidInput("integrator: tolerance must be finite and > 0");
  }
  if (in.max_steps < 1) throw InvalidInput("integrator: max_steps must be >= 1");
}

// One right-hand side evaluation, kept with the state it was made at.
struct Record {
  State x;
  Points positions;
  StateDynamics dynamics;
  double gradient_norm = 0.0;
};

class Loop {
 public:
  explicit Loop(const RightHandSide& rhs) : rhs_(rhs) {}
  void operator()(const State& x, State& dxdt, double t) {
    last_ = compute(x, t);
    dxdt = to_state(last_->dynamics.velocities);
  }
  // The record at x: the latest evaluation if it was made at x, else a new one.
  const Record& at(const State& x, double t) {
    if (!last_ || last_->x.size() != x.size() || last_->x != x) last_ = compute(x, t);
    return *last_;
  }
  long evaluations() const { return evaluations_; }

 private:
  Record compute(const State& x, double t) {
    ++evaluations_;
    Record r;
    r.x = x;
    r.positions = to_points(x);
    r.dynamics = rhs_(t, r.positions);
    double g2 = 0.0;
    for (const auto& g : r.dynamics.evaluation->gradient) g2 += g.squaredNorm();
    r.gradient_norm = std::sqrt(g2);
    return r;
  }
  const RightHandSide& rhs_;
  std::optional<Record> last_;
  long evaluations_ = 0;
};

double max_speed(const Points& v) {
  double m = 0.0;
  for (const auto& vi : v) m = std::max(m, vi.norm());
  return m;
}

// One accepted step from (x, t) with the slope dxdt; returns the new time (fixed steps: t =
// (step + 1) dt, as simulation.cpp).
template <class Steppers>
double advance(Steppers& s, Loop& loop, const control::IntegratorOptions& in, long step, State& x,
               const State& dxdt, double t, double& dt, double t_eps, long& rejected) {
  const double h = std::min(dt, in.t_end - t);
  if (in.method != control::Method::dopri5) {
    if (in.method == control::Method::euler) {
      s.euler.do_step(std::ref(loop), x, dxdt, t, h);
    } else {
      s.rk4.do_step(std::ref(loop), x, dxdt, t, h);
    }
    double next = std::min(in.t_end, static_cast<double>(step + 1) * in.dt);
    if (in.t_end - next <= t_eps) next = in.t_end;
    return next;
  }
  State out(x.size()), dxdt_out(x.size());
  double trial = h;
  for (;;) {
    double tt = t;
    const auto res = s.dopri5.try_step(std::ref(loop), x, dxdt, tt, out, dxdt_out, trial);
    if (res == odeint::success) {
      dt = trial;
      x = out;
      return (in.t_end - tt <= t_eps) ? in.t_end : tt;
    }
    ++rejected;
    if (!(trial > 0.0) || trial < 1e-14 * std::max(1.0, in.t_end)) {
      throw InvalidInput("dopri5: step size underflow at t = " + std::to_string(t));
    }
  }
}

}  // namespace

control::SimulationResult integrate_closed_loop(const ConvexPolygon& region, const Points& initial,
                                                const control::IntegratorOptions& in,
                                                const RightHandSide& rhs,
                                                const control::Observer& observer) {
  validate(region, initial, in);
  using Algebra = odeint::vector_space_algebra;
  struct {
    odeint::euler<State, double, State, double, Algebra> euler;
    odeint::runge_kutta4<State, double, State, double, Algebra> rk4;
    decltype(odeint::make_controlled(1.0, 1.0, odeint::runge_kutta_dopri5<State, double, State, double, Algebra>()))
        dopri5;
  } steppers{{}, {}, odeint::make_controlled(in.tolerance, in.tolerance,
                                             odeint::runge_kutta_dopri5<State, double, State, double, Algebra>())};
  Loop loop(rhs);
  control::SimulationResult result;
  State x = to_state(initial);
  double t = 0.0, dt = in.dt;
  const double t_eps = 1e-12 * std::max(1.0, in.t_end);
  for (long step = 0;; ++step) {
    const Record& r = loop.at(x, t);
    const double speed = max_speed(r.dynamics.velocities);
    const double sep = control::min_separation(r.positions);
    if (step == 0) result.min_separation = sep;
    if (step == 0) result.H_initial = r.dynamics.evaluation->H;
    result.min_separation = std::min(result.min_separation, sep);
    result.H_final = r.dynamics.evaluation->H;
    result.max_speed_final = speed;
    result.t_final = t;
    result.steps = step;
    bool keep_going = true;
    if (observer) {
      const control::StepState s{step, t, r.positions, r.dynamics.velocities, r.dynamics.evaluation->H,
                                 r.gradient_norm, sep, speed, r.dynamics.diagram.get(),
                                 r.dynamics.evaluation.get(), nullptr};
      keep_going = observer(s);
    }
    if (speed < in.tolerance) {
      result.converged = true;
      break;
    }
    if (t >= in.t_end - t_eps) break;
    if (!keep_going) {
      result.interrupted = true;
      break;
    }
    if (step >= in.max_steps) break;
    const State dxdt = to_state(r.dynamics.velocities);
    t = advance(steppers, loop, in, step, x, dxdt, t, dt, t_eps, result.rejected_steps);
    for (Eigen::Index i = 0; i < x.size() / 2; ++i) {
      const Vec2 q = control::project_onto(region, Vec2(x[2 * i], x[2 * i + 1]));
      x[2 * i] = q.x();
      x[2 * i + 1] = q.y();
    }
  }
  result.final_positions = to_points(x);
  result.rhs_evaluations = loop.evaluations();
  return result;
}

}  // namespace hovcov::python
