// SPDX-License-Identifier: GPL-3.0-or-later
// simulate with agents that leave or arrive: stretches of simulate between events (events.hpp).
#include "hovcov/control/events.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "hovcov/control/decentralised.hpp"
#include "hovcov/error.hpp"

namespace hovcov::control {
namespace {

// Applies one event to the state (positions, model entries) and the ids present.
void apply_event(const Problem& problem, const AgentEvent& ev, RunState& s, std::vector<int>& present,
                 int& next_id) {
  const int per = extra_per_agent(problem.dynamics.model);
  if (ev.kind == AgentEvent::Kind::leave) {
    const auto it = std::find(present.begin(), present.end(), ev.agent);
    if (it == present.end()) {
      throw InvalidInput("events: agent " + std::to_string(ev.agent) + " is not present at t = " + std::to_string(ev.t));
    }
    const auto slot = static_cast<std::size_t>(it - present.begin());
    present.erase(it);
    s.positions.erase(s.positions.begin() + static_cast<std::ptrdiff_t>(slot));
    // Model entries: headings theta_i (one each) or velocities (two each), agent by agent.
    const auto first = s.extra_state.begin() + static_cast<std::ptrdiff_t>(slot * per);
    s.extra_state.erase(first, first + per);
  } else {
    present.push_back(next_id++);
    s.positions.push_back(ev.position);
    s.extra_state.insert(s.extra_state.end(), static_cast<std::size_t>(per), 0.0);
  }
  s.H_window.clear();
}

void validate_events(const Problem& problem, const std::vector<AgentEvent>& events) {
  for (std::size_t e = 0; e < events.size(); ++e) {
    const AgentEvent& ev = events[e];
    if (!std::isfinite(ev.t)) throw InvalidInput("events: event " + std::to_string(e) + ": time is not finite");
    if (ev.kind == AgentEvent::Kind::arrive && (!ev.position.allFinite() || !problem.region.contains(ev.position))) {
      throw InvalidInput("events: event " + std::to_string(e) + ": the arrival lies outside the region");
    }
  }
}

// The decentralised agents' neighbour sets of a new team: one global diagram (the initial
// discovery, as simulate does at t = 0).
std::vector<std::vector<int>> discover(const Problem& problem, const Points& p, const SimulationOptions& o) {
  if (o.mode != Mode::decentralised) return {};
  const OrderKDiagram global(p, problem.region, problem.order);
  std::vector<std::vector<int>> N(p.size());
  for (int i = 0; i < global.num_sites(); ++i) N[static_cast<std::size_t>(i)] = global.neighbors(i);
  return neighbour_sets(N, o.neighbours);
}

// The ids present at a resume state: the events with t <= resume.t have taken effect (an event
// takes effect at the first step at or after its time, and every step is observed after them).
std::size_t replay_ids(const std::vector<AgentEvent>& events, const RunState& resume, std::vector<int>& present,
                       int& next_id) {
  std::size_t next = 0;
  for (; next < events.size() && events[next].t <= resume.t; ++next) {
    if (events[next].kind == AgentEvent::Kind::arrive) {
      present.push_back(next_id++);
    } else {
      const auto it = std::find(present.begin(), present.end(), events[next].agent);
      if (it == present.end()) throw InvalidInput("events: the resume state does not match the events");
      present.erase(it);
    }
  }
  if (present.size() != resume.positions.size()) {
    throw InvalidInput("events: the resume state has " + std::to_string(resume.positions.size()) +
                       " agents, the events leave " + std::to_string(present.size()));
  }
  return next;
}

}  // namespace

EventRunResult simulate_with_events(const Problem& problem, const Points& initial, const IntegratorOptions& in,
                                    const SimulationOptions& options, std::vector<AgentEvent> events,
                                    const EventObserver& observer) {
  validate_events(problem, events);
  std::stable_sort(events.begin(), events.end(), [](const AgentEvent& a, const AgentEvent& b) { return a.t < b.t; });
  EventRunResult out;
  RunState state;
  state.dt = in.dt;
  state.positions = initial;
  state.min_separation = std::numeric_limits<double>::infinity();
  validate(problem.dynamics, static_cast<int>(initial.size()));
  const Eigen::VectorXd extra = initial_extra_state(problem.dynamics, static_cast<int>(initial.size()));
  state.extra_state.assign(extra.data(), extra.data() + extra.size());
  for (int i = 0; i < static_cast<int>(initial.size()); ++i) out.present.push_back(i);
  int next_id = static_cast<int>(initial.size());
  std::size_t next = 0;
  if (options.resume != nullptr && options.resume->step > 0) {
    state = *options.resume;
    next = replay_ids(events, state, out.present, next_id);
    out.events_applied = static_cast<int>(next);
  }
  long evaluations = 0;
  for (;;) {
    const bool changed = next < events.size() && events[next].t <= state.t;
    while (next < events.size() && events[next].t <= state.t) {
      apply_event(problem, events[next++], state, out.present, next_id);
      ++out.events_applied;
    }
    if (static_cast<int>(state.positions.size()) < std::max(2, problem.order + 1)) {
      throw InvalidInput("events: " + std::to_string(state.positions.size()) + " agents left at t = " +
                         std::to_string(state.t) + ", order " + std::to_string(problem.order) + " needs at least " +
                         std::to_string(std::max(2, problem.order + 1)));
    }
    if (changed || state.step == 0) state.neighbour_sets = discover(problem, state.positions, options);
    const double next_t = next < events.size() ? events[next].t : std::numeric_limits<double>::infinity();
    bool at_event = false;
    RunState last = state;
    SimulationOptions o = options;
    o.resume = &state;
    const long first_step = state.step;
    const Points team = state.positions;
    const SimulationResult r = simulate(problem, team, in, o, [&](const StepState& s) {
      last = *s.state;
      if (s.step > first_step && s.t >= next_t) {
        at_event = true;  // not observed: the step is seen again with the event applied
        return false;
      }
      return observer ? observer(s, out.present) : true;
    });
    evaluations += r.rhs_evaluations;
    out.result = r;
    out.result.rhs_evaluations = evaluations;
    const bool waits = r.converged && next < events.size() && next_t <= in.t_end;
    if (!at_event && !waits) return out;
    state = last;
    if (waits) {  // at rest until the next event: time jumps to it
      if (in.method == Method::dopri5) {
        state.t = next_t;
      } else {
        state.step = std::max(state.step + 1, static_cast<long>(std::ceil(next_t / in.dt - 1e-9)));
        // The event's own time when the grid rounds just below it (later steps follow the grid).
        state.t = std::min(in.t_end, std::max(next_t, static_cast<double>(state.step) * in.dt));
      }
      state.H_window.clear();
    }
    out.result.interrupted = false;
  }
}

}  // namespace hovcov::control
