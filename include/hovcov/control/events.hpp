// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Agents that fail or arrive: simulate with events (docs/mathematics.md, "Agents that fail or
/// arrive").
///
/// In: the problem, the initial positions (agents with ids 0..n-1), integrator and simulation
/// options, events, an observer. Out: the run's result and who is present at the end.
///   leave (t, agent id):      the agent stops and leaves the team;
///   arrive (t, position):     a new agent (the next unused id: n, n+1, ... in event order)
///                             appears at the position, at rest (heading 0 for a unicycle).
/// An event takes effect at the first step whose time is >= its t (a step boundary; t <= 0:
/// before the start), before that step is observed; the run then goes on with the agents
/// present, its H and gradient those of the new team. The observer sees every step with the ids of
/// the agents present (`present[i]` is the id of slot i; ascending). A run that comes to rest
/// (speed below the tolerance) with events still to come waits at rest until the next one: the
/// time jumps to it (for fixed steps, to the first step of the dt grid at or after it) and the
/// run continues. The stall window restarts after every event.
///
/// Determinism and resume: each stretch between events is one `simulate` continued from the
/// previous stretch's RunState (with the event applied), so a run is the same for any threads.
/// `options.resume` (a RunState the observer saw, step > 0, of a run of the same problem, initial
/// positions and events) continues that run bit for bit: the events with t <= its time have taken
/// effect, the others follow; `initial` must still be the run's initial positions (the ids).
#include <functional>
#include <vector>

#include "hovcov/control/simulation.hpp"

namespace hovcov::control {

/// One event (see the file comment).
struct AgentEvent {
  enum class Kind { leave, arrive };
  double t = 0.0;                ///< when, in the run's time
  Kind kind = Kind::leave;       ///< leave or arrive
  int agent = 0;                 ///< leave: the id of the agent that leaves
  Vec2 position = Vec2::Zero();  ///< arrive: where the new agent appears, inside Q
};

/// Called once per step with the step and the ids of the agents present (slot i has id
/// present[i]); return false to stop the run.
using EventObserver = std::function<bool(const StepState&, const std::vector<int>& present)>;

/// What a run with events ended with.
struct EventRunResult {
  SimulationResult result;   ///< as simulate's (final positions of the agents present)
  std::vector<int> present;  ///< ids of the agents present at the end, ascending
  int events_applied = 0;    ///< events that took effect before the run ended
};

/// simulate with events (see the file comment).
/// @throws InvalidInput  as simulate; an event time not finite; a leave of an id not present
///                       when it takes effect; an arrival outside Q; fewer than k + 1 agents
///                       left; a resume state whose agents do not match the events.
EventRunResult simulate_with_events(const Problem& problem, const Points& initial,
                                    const IntegratorOptions& integrator, const SimulationOptions& options,
                                    std::vector<AgentEvent> events, const EventObserver& observer = {});

}  // namespace hovcov::control
