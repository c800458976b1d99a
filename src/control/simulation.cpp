// SPDX-License-Identifier: GPL-3.0-or-later
// simulate: the closed loop integrated with Boost.Odeint over an Eigen state (simulation.hpp).
#include "hovcov/control/simulation.hpp"

#include "hovcov/geometry/free_space_motion.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <boost/numeric/odeint.hpp>
#include <boost/numeric/odeint/external/eigen/eigen.hpp>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "hovcov/control/control_config.hpp"
#include "hovcov/control/decentralised.hpp"
#include "hovcov/error.hpp"
#include "../coverage/with_threads.hpp"

namespace hovcov::control {

namespace odeint = boost::numeric::odeint;
using State = Eigen::VectorXd;

namespace {

using hovcov::detail::with_threads;  // src/coverage/with_threads.hpp

// body(i) for every agent i < n (in parallel for many agents; each writes its own entries).
template <class Body>
void for_each_agent(int n, const Body& body) {
  auto run = [&](int begin, int end) {
    for (int i = begin; i < end; ++i) body(i);
  };
  if (n < config::control_parallel_min_agents) {
    run(0, n);
    return;
  }
  tbb::parallel_for(tbb::blocked_range<int>(0, n, config::control_parallel_grain),
                    [&](const tbb::blocked_range<int>& r) { run(r.begin(), r.end()); });
}

// Every agent's step from `before` kept in Q's free space (Q not convex; move_in_free_space),
// on the positions (the state's first 2n entries).
// A unicycle cannot move sideways: its step stops at the wall it meets (heading kept; it turns
// away on later steps) instead of sliding along it.
void move_state(const Region& q, const State& before, State& x, int n, bool slide) {
  for_each_agent(n, [&](int i) {
    const Vec2 from(before[2 * i], before[2 * i + 1]), to(x[2 * i], x[2 * i + 1]);
    const Vec2 p = slide ? move_in_free_space(q, from, to) : stop_in_free_space(q, from, to);
    x[2 * i] = p.x();
    x[2 * i + 1] = p.y();
  });
}

// Every agent's position (the first 2n entries) projected onto Q.
void project_state(const ConvexPolygon& region, State& x, int n) {
  for_each_agent(n, [&](int i) {
    const Vec2 q = project_onto(region, Vec2(x[2 * i], x[2 * i + 1]));
    x[2 * i] = q.x();
    x[2 * i + 1] = q.y();
  });
}

// The positions: the state's first 2n entries.
Points to_points(const State& x, int n) {
  Points p(static_cast<std::size_t>(n));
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

void validate(const Problem& problem, const Points& initial, const IntegratorOptions& in,
              const SimulationOptions& o) {
  if ((problem.density == nullptr && problem.density_over_time == nullptr) || problem.cost == nullptr) {
    throw InvalidInput("simulate: density and cost must be given");
  }
  if (o.mode == Mode::decentralised && problem.controller.law == Law::tracking) {
    throw InvalidInput("simulate: the tracking law runs in centralised mode only");
  }
  validate(problem.controller);
  problem.cost->check_order(problem.order);
  if (initial.size() < 2) throw InvalidInput("simulate: at least 2 agents are needed");
  validate(problem.dynamics, static_cast<int>(initial.size()));
  if (o.mode == Mode::decentralised && (problem.law != nullptr || o.evaluator)) {
    throw InvalidInput("simulate: a law of one's own or an evaluator runs in centralised mode only");
  }
  for (std::size_t i = 0; i < initial.size(); ++i) {
    const bool inside = problem.free_space ? problem.free_space->contains(initial[i]) : problem.region.contains(initial[i]);
    if (!initial[i].allFinite() || !inside) {
      throw InvalidInput("simulate: initial agent " + std::to_string(i) + " is not inside the region");
    }
  }
  if (!(in.dt > 0.0) || !std::isfinite(in.dt)) throw InvalidInput("integrator: dt must be finite and > 0");
  if (!(in.t_end > 0.0) || !std::isfinite(in.t_end)) throw InvalidInput("integrator: t_end must be finite and > 0");
  if (!(in.tolerance > 0.0) || !std::isfinite(in.tolerance)) {
    throw InvalidInput("integrator: tolerance must be finite and > 0");
  }
  if (in.max_steps < 1) throw InvalidInput("integrator: max_steps must be >= 1");
  if (in.stall_window < 0) throw InvalidInput("integrator: stall_window must be >= 0");
  if (!(in.stall_rel_change >= 0.0) || !std::isfinite(in.stall_rel_change)) {
    throw InvalidInput("integrator: stall_rel_change must be finite and >= 0");
  }
  if (o.threads < 0) throw InvalidInput("simulate: threads must be >= 0");
  if (const RunState* r = o.resume) {
    const bool decentralised = o.mode == Mode::decentralised;
    if (r->positions.size() != initial.size() || r->step < 0 || !(r->dt > 0.0) ||
        !std::isfinite(r->t) || r->t > in.t_end ||
        (decentralised && r->neighbour_sets.size() != initial.size()) ||
        (!decentralised && !r->neighbour_sets.empty()) ||
        r->H_window.size() > static_cast<std::size_t>(in.stall_window) ||
        r->extra_state.size() != static_cast<std::size_t>(extra_per_agent(problem.dynamics.model)) * initial.size()) {
      throw InvalidInput("simulate: the resume state does not belong to this problem");
    }
    for (const auto& p : r->positions) {
      if (!p.allFinite()) throw InvalidInput("simulate: the resume state has a non-finite position");
    }
    for (double e : r->extra_state) {
      if (!std::isfinite(e)) throw InvalidInput("simulate: the resume state has a non-finite model entry");
    }
    for (const auto& set : r->neighbour_sets) {
      for (int j : set) {
        if (j < 0 || j >= static_cast<int>(initial.size())) {
          throw InvalidInput("simulate: the resume state has a neighbour index out of range");
        }
      }
    }
  }
}

// The agent model's entries of the state as the law sees them (velocity_law.hpp, LawInput).
struct ModelState {
  std::vector<double> headings;  // unicycle
  Points agent_velocities;       // double integrator
};

ModelState model_state(const AgentDynamics& dynamics, const State& x, int n) {
  ModelState m;
  if (dynamics.model == AgentModel::unicycle) {
    m.headings.assign(x.data() + 2 * n, x.data() + 3 * n);
  } else if (dynamics.model == AgentModel::double_integrator) {
    m.agent_velocities.resize(n);
    for (int i = 0; i < n; ++i) m.agent_velocities[i] = Vec2(x[2 * n + 2 * i], x[2 * n + 2 * i + 1]);
  }
  return m;
}

// What one right-hand side needs besides the problem and the positions.
struct RhsContext {
  double t = 0.0;
  const Density* density = nullptr;      // phi at t
  const ModelState* model = nullptr;
  const Evaluator* evaluator = nullptr;  // empty or null: coverage::evaluate
  OrderKBuilder* builder = nullptr;      // null: a fresh diagram
  double rel_tol = 1e-10;                // the quadrature's tolerance
};

// The law's commands: a law of one's own, or the built-in law (velocity_law.hpp).
Points law_commands(const Problem& problem, const Points& positions, const OrderKDiagram& diagram,
                    const coverage::Evaluation& e, const RhsContext& c) {
  // The paper's laws on a fixed density: exactly the controller's velocities.
  if (problem.law == nullptr && problem.density_over_time == nullptr) {
    return velocities(problem.controller, positions, e);
  }
  static const ModelState none;
  const ModelState& m = c.model != nullptr ? *c.model : none;
  const LawInput in{c.t, positions, diagram, e, *c.density, *problem.cost, m.headings, m.agent_velocities,
                    problem.density_over_time, c.rel_tol};
  if (problem.law == nullptr) return builtin_velocities(problem.controller, in);
  Points w = problem.law->velocities(in);
  if (w.size() != positions.size()) {
    throw InvalidInput("control law: returned " + std::to_string(w.size()) + " commands for " +
                       std::to_string(positions.size()) + " agents");
  }
  for (std::size_t i = 0; i < w.size(); ++i) {
    if (!w[i].allFinite()) throw InvalidInput("control law: command " + std::to_string(i) + " is not finite");
  }
  return w;
}

// The diagram of Q (its free space when Q is not convex), from `builder` when given.
OrderKDiagram diagram_of(const Problem& problem, const Points& positions, OrderKBuilder* builder) {
  if (problem.free_space)
    return builder != nullptr ? builder->build(positions, *problem.free_space, problem.order)
                              : OrderKDiagram(positions, *problem.free_space, problem.order);
  return builder != nullptr ? builder->build(positions, problem.region, problem.order)
                            : OrderKDiagram(positions, problem.region, problem.order);
}

// The centroid law in a region that is not convex: a target C_{W_i} outside Q (inside an
// obstacle) becomes the nearest point of Q (docs/mathematics.md, "Regions with holes").
void steer_into(const Region& q, coverage::Evaluation& e) {
  for (Vec2& c : e.centroid_W) c = nearest_point_in(q, c);
}

// evaluate_dynamics with the diagram from `c.builder` when given (which reuses its last build's
// triangulations and recycled storage; the diagram is the same bits as a fresh one).
Dynamics evaluate_dynamics_with(const Problem& problem, const Points& positions,
                                const coverage::EvaluateOptions& options, const RhsContext& c) {
  if (options.threads < 0) throw InvalidInput("evaluate_dynamics: threads must be >= 0");
  std::optional<Dynamics> d;
  // One arena for the build, the evaluation and the controller (the build runs in the arena it
  // is called from, so `threads` must hold for it too).
  with_threads(options.threads, [&] {
    OrderKDiagram diagram = diagram_of(problem, positions, c.builder);
    coverage::Evaluation e = (c.evaluator != nullptr && *c.evaluator)
                                 ? (*c.evaluator)(diagram, *c.density, *problem.cost, options)
                                 : coverage::evaluate(diagram, *c.density, *problem.cost, options);
    if (problem.free_space && problem.controller.law == Law::centroid) steer_into(*problem.free_space, e);
    Points v = law_commands(problem, positions, diagram, e, c);
    d.emplace(Dynamics{std::move(diagram), std::move(e), std::move(v)});
  });
  return std::move(*d);
}

// Everything the right-hand side learnt at one state.
struct Record {
  State x;
  Points positions;
  Points velocities;  // dp_i/dt
  State rate;         // d/dt of the whole state
  Points inputs;      // the model's inputs (agent_dynamics.hpp, ModelRate)
  std::vector<double> headings;  // unicycle
  double max_rate = 0.0;         // the stop rule's speed
  double t = 0.0;                // the time it was made at
  std::shared_ptr<const Density> density;  // phi at t when the density moves
  double H = 0.0;
  double gradient_norm = 0.0;
  std::optional<Dynamics> dynamics;             // centralised
  std::vector<std::vector<int>> local_neighbours;  // decentralised: the local N_i
  std::vector<std::vector<int>> used_sets;         // decentralised: the S_i used
};

class ClosedLoop {
 public:
  ClosedLoop(const Problem& problem, const SimulationOptions& options, const Points& initial)
      : problem_(problem), options_(options), n_(static_cast<int>(initial.size())) {
    eval_options_ = options.evaluate;
    eval_options_.threads = options.threads;
    if (options.mode == Mode::decentralised && options.resume != nullptr) {
      sets_ = options.resume->neighbour_sets;  // the sets of the resumed step (RunState)
    } else if (options.mode == Mode::decentralised) {
      // Initial discovery: N_i of one global diagram at t = 0.
      const OrderKDiagram global = diagram_of(problem, initial, nullptr);
      std::vector<std::vector<int>> N(initial.size());
      for (int i = 0; i < global.num_sites(); ++i) N[i] = global.neighbors(i);
      sets_ = neighbour_sets(N, options.neighbours);
    }
  }

  // The odeint system: dxdt = model(law(x, t)). Every evaluation is kept as the latest record.
  void operator()(const State& x, State& dxdt, double t) {
    ++evaluations_;
    Record r = compute(x, t);
    dxdt = r.rate;
    replace_last(std::move(r));
  }

  // The record at x: the latest evaluation if it was at x with the current sets, else a new one.
  // A density that moves makes the time part of the state.
  const Record& at(const State& x, double t) {
    const bool moves = problem_.density_over_time != nullptr;
    if (!last_ || last_->x.size() != x.size() || last_->x != x || (moves && last_->t != t)) {
      ++evaluations_;
      replace_last(compute(x, t));
    }
    return *last_;
  }

  // Decentralised: the agents adopt the neighbour sets of the state `r` for the coming step.
  void adopt_neighbours(const Record& r) {
    if (options_.mode != Mode::decentralised) return;
    sets_ = neighbour_sets(r.local_neighbours, options_.neighbours);
    // `r` stays valid as the record of the step's start; it was computed with the old sets, so it
    // must not be reused for a later state.
    keep_ = std::move(*last_);
    last_.reset();
  }
  const Record& kept() const { return keep_; }
  long evaluations() const { return evaluations_; }

 private:
  // The latest record replaced; its diagram's storage goes to the next build.
  void replace_last(Record r) {
    if (last_ && last_->dynamics) builder_.recycle(std::move(last_->dynamics->diagram));
    last_ = std::move(r);
  }

  // The agent model turns the law's commands into the state's rate.
  void apply_model(Record& r, const Points& commands) const {
    ModelRate m = model_rate(problem_.dynamics, r.x, commands);
    r.rate = std::move(m.rate);
    r.velocities = std::move(m.velocities);
    r.inputs = std::move(m.inputs);
    r.max_rate = m.max_rate;
  }

  Record compute(const State& x, double t) {
    Record r;
    r.x = x;
    r.positions = to_points(x, n_);
    const int n = n_;
    ModelState model = model_state(problem_.dynamics, x, n);
    r.t = t;
    r.density = problem_.density_over_time != nullptr ? problem_.density_over_time->at(t) : nullptr;
    const Density* phi = r.density ? r.density.get() : problem_.density;
    if (options_.mode == Mode::centralised) {
      // The builder starts from the latest build's triangulations: consecutive states differ
      // little, so they mostly certify for this one; the diagram is the same bits either way.
      const RhsContext c{t, phi, &model, &options_.evaluator, &builder_, eval_options_.rel_tol};
      Dynamics d = evaluate_dynamics_with(problem_, r.positions, eval_options_, c);
      r.H = d.evaluation.H;
      double g2 = 0.0;
      for (const auto& g : d.evaluation.gradient) g2 += g.squaredNorm();
      r.gradient_norm = std::sqrt(g2);
      apply_model(r, d.velocities);
      r.headings = std::move(model.headings);
      r.dynamics.emplace(std::move(d));
      return r;
    }
    std::vector<LocalResult> local(n);
    coverage::EvaluateOptions one = eval_options_;
    one.threads = 1;
    Problem at_t = problem_;  // phi at this time for the agents' local diagrams
    at_t.density = phi;
    tbb::parallel_for(0, n, [&](int i) {
      local[i] = local_agent_step(at_t, r.positions, i, sets_[i], one);
    });
    Points commands(n);
    r.local_neighbours.resize(n);
    double g2 = 0.0;
    for (int i = 0; i < n; ++i) {
      commands[i] = local[i].velocity;
      r.H += local[i].H_share;
      g2 += local[i].gradient.squaredNorm();
      r.local_neighbours[i] = std::move(local[i].neighbours);
    }
    r.gradient_norm = std::sqrt(g2);
    apply_model(r, commands);
    r.headings = std::move(model.headings);
    r.used_sets = sets_;
    return r;
  }

  const Problem& problem_;
  const SimulationOptions& options_;
  int n_;
  coverage::EvaluateOptions eval_options_;
  std::vector<std::vector<int>> sets_;
  std::optional<Record> last_;
  OrderKBuilder builder_;  // one build's triangulations and storage handed to the next
  Record keep_;
  long evaluations_ = 0;
};

double max_speed(const Points& v) {
  double m = 0.0;
  for (const auto& vi : v) m = std::max(m, vi.norm());
  return m;
}

// The H-change stop rule: the last `stall_window` values of H, oldest first.
class StallWindow {
 public:
  StallWindow(const IntegratorOptions& in, std::vector<double> values)
      : window_(static_cast<std::size_t>(in.stall_window)), bound_(in.stall_rel_change),
        values_(std::move(values)) {}
  // Adds H of this step; true when it is within the bound of H `window` steps before.
  bool push(double H) {
    if (window_ == 0) return false;
    const bool full = values_.size() == window_;
    const bool stalled = full && std::abs(values_.front() - H) <= bound_ * std::abs(values_.front());
    if (full) values_.erase(values_.begin());
    values_.push_back(H);
    return stalled;
  }
  const std::vector<double>& values() const { return values_; }

 private:
  std::size_t window_;
  double bound_;
  std::vector<double> values_;
};

// The one place where an accepted step's new state becomes the agents' state: every position
// projected onto Q (the model's own entries, headings or velocities, are kept).
// The one place a step reaches the positions: kept in Q (projected onto a convex Q, or moved
// within a non-convex Q's free space from where the step began).
void apply_step(const Problem& problem, const State& before, State& x, int n) {
  if (problem.free_space) {
    move_state(*problem.free_space, before, x, n, problem.dynamics.model != AgentModel::unicycle);
  } else {
    project_state(problem.region, x, n);
  }
}

// The whole initial state: positions, then the model's entries (agent_dynamics.hpp).
State initial_state(const Problem& problem, const RunState& carried, bool resumed) {
  const int n = static_cast<int>(carried.positions.size());
  const State p = to_state(carried.positions);
  const State extra = resumed ? State(Eigen::Map<const State>(carried.extra_state.data(),
                                                              static_cast<Eigen::Index>(carried.extra_state.size())))
                              : initial_extra_state(problem.dynamics, n);
  if (extra.size() == 0) return p;
  State x(p.size() + extra.size());
  x << p, extra;
  return x;
}

SimulationResult run(const Problem& problem, const Points& initial, const IntegratorOptions& in,
                     const SimulationOptions& options, const Observer& observer) {
  using Algebra = odeint::vector_space_algebra;
  odeint::euler<State, double, State, double, Algebra> euler;
  odeint::runge_kutta4<State, double, State, double, Algebra> rk4;
  auto dopri5 = odeint::make_controlled(in.tolerance, in.tolerance,
                                        odeint::runge_kutta_dopri5<State, double, State, double, Algebra>());

  ClosedLoop loop(problem, options, initial);
  SimulationResult result;
  // The carried state (RunState): from t = 0, or from the resumed step.
  RunState carried;
  carried.dt = in.dt;
  carried.positions = initial;
  carried.min_separation = std::numeric_limits<double>::infinity();
  if (options.resume != nullptr) carried = *options.resume;
  const int n = static_cast<int>(initial.size());
  State x = initial_state(problem, carried, options.resume != nullptr);
  double t = carried.t, dt = carried.dt;
  result.rejected_steps = carried.rejected_steps;
  StallWindow stall(in, carried.H_window);
  // Ends within a relative rounding of t_end are t_end (fixed steps that do not divide it exactly).
  const double t_eps = 1e-12 * std::max(1.0, in.t_end);
  for (long step = carried.step;; ++step) {
    const Record* r = &loop.at(x, t);
    loop.adopt_neighbours(*r);
    if (options.mode == Mode::decentralised) r = &loop.kept();
    const double speed = max_speed(r->velocities);
    const bool unicycle = problem.dynamics.model == AgentModel::unicycle;
    const double sep = min_separation(r->positions);
    if (step == 0) carried.H_initial = r->H;
    result.H_initial = carried.H_initial;
    result.min_separation = std::min(carried.min_separation, sep);
    result.H_final = r->H;
    result.max_speed_final = speed;
    result.t_final = t;
    result.steps = step;
    bool keep_going = true;
    if (observer) {
      carried.step = step;
      carried.t = t;
      carried.dt = dt;
      carried.positions = r->positions;
      if (options.mode == Mode::decentralised) carried.neighbour_sets = r->used_sets;
      carried.rejected_steps = result.rejected_steps;
      carried.H_window = stall.values();
      carried.extra_state.assign(r->x.data() + 2 * n, r->x.data() + r->x.size());
      const StepState s{step, t, r->positions, r->velocities, r->H, r->gradient_norm, sep, speed,
                        r->dynamics ? &r->dynamics->diagram : nullptr,
                        r->dynamics ? &r->dynamics->evaluation : nullptr,
                        options.mode == Mode::decentralised ? &r->used_sets : nullptr, &carried,
                        unicycle ? &r->headings : nullptr, r->inputs.empty() ? nullptr : &r->inputs,
                        r->density ? r->density.get() : problem.density};
      keep_going = observer(s);
    }
    carried.min_separation = result.min_separation;
    const bool stalled = stall.push(r->H);
    if (r->max_rate < in.tolerance || stalled) {
      result.converged = true;
      result.stop_reason = r->max_rate < in.tolerance ? StopReason::speed : StopReason::stall;
      break;
    }
    if (t >= in.t_end - t_eps) break;
    if (!keep_going) {
      result.interrupted = true;
      result.stop_reason = StopReason::interrupted;
      break;
    }
    if (step >= in.max_steps) {
      result.stop_reason = StopReason::max_steps;
      break;
    }

    const State dxdt = r->rate;
    const State before = x;  // where each agent's step starts (free-space motion)
    const double h = std::min(dt, in.t_end - t);
    switch (in.method) {
      case Method::euler:
        euler.do_step(std::ref(loop), x, dxdt, t, h);
        // Fixed steps: t = (step + 1) dt, not a running sum (no drift in the written times).
        t = std::min(in.t_end, static_cast<double>(step + 1) * in.dt);
        if (in.t_end - t <= t_eps) t = in.t_end;
        break;
      case Method::rk4:
        rk4.do_step(std::ref(loop), x, dxdt, t, h);
        // Fixed steps: t = (step + 1) dt, not a running sum (no drift in the written times).
        t = std::min(in.t_end, static_cast<double>(step + 1) * in.dt);
        if (in.t_end - t <= t_eps) t = in.t_end;
        break;
      case Method::dopri5: {
        State out(x.size()), dxdt_out(x.size());
        double trial = h;
        for (;;) {
          double tt = t;
          const auto res = dopri5.try_step(std::ref(loop), x, dxdt, tt, out, dxdt_out, trial);
          if (res == odeint::success) {
            t = (in.t_end - tt <= t_eps) ? in.t_end : tt;
            dt = trial;  // the step odeint proposes next
            x = out;
            break;
          }
          ++result.rejected_steps;
          if (!(trial > 0.0) || trial < 1e-14 * std::max(1.0, in.t_end)) {
            throw InvalidInput("dopri5: step size underflow at t = " + std::to_string(t));
          }
        }
        break;
      }
    }
    apply_step(problem, before, x, n);
  }
  result.final_positions = to_points(x, n);
  result.rhs_evaluations = loop.evaluations();
  return result;
}

}  // namespace

std::string_view to_string(StopReason reason) {
  switch (reason) {
    case StopReason::speed: return "speed";
    case StopReason::stall: return "stall";
    case StopReason::t_end: return "t_end";
    case StopReason::interrupted: return "interrupted";
    case StopReason::max_steps: return "max_steps";
  }
  return "?";
}

Dynamics evaluate_dynamics(const Problem& problem, const Points& positions,
                           const coverage::EvaluateOptions& options) {
  const ModelState at_rest = model_state(problem.dynamics,
                                         State::Zero(static_cast<Eigen::Index>(positions.size()) *
                                                     (2 + extra_per_agent(problem.dynamics.model))),
                                         static_cast<int>(positions.size()));
  if (problem.density == nullptr && problem.density_over_time == nullptr) {
    throw InvalidInput("evaluate_dynamics: a density must be given");
  }
  const auto phi0 = problem.density_over_time != nullptr ? problem.density_over_time->at(0.0) : nullptr;
  const RhsContext c{0.0, phi0 ? phi0.get() : problem.density, &at_rest, nullptr, nullptr, options.rel_tol};
  return evaluate_dynamics_with(problem, positions, options, c);
}

SimulationResult simulate(const Problem& problem, const Points& initial,
                          const IntegratorOptions& integrator, const SimulationOptions& options,
                          const Observer& observer) {
  validate(problem, initial, integrator, options);
  SimulationResult result;
  with_threads(options.threads, [&] { result = run(problem, initial, integrator, options, observer); });
  return result;
}

}  // namespace hovcov::control
