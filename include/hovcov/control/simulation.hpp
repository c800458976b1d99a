// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// simulate: integrate the closed loop dP/dt = controller(P) with Boost.Odeint and report every
/// step to an observer. No I/O: observers decide what to keep.
///
/// In: the problem (region Q, order k, density phi, cost f, controller), the initial positions
/// (\#n by 2, inside Q), `IntegratorOptions`, `SimulationOptions`, an observer. Out: `SimulationResult`.
///
/// The state is an Eigen::VectorXd of 2n entries (x_0, y_0, x_1, y_1, ...), followed by the
/// agent model's own entries (headings, velocities: agent_dynamics.hpp). Right-hand side at
/// (state, t): the diagram of the positions, the coverage evaluation, the control law's commands
/// w (`Problem::law`, else the built-in law of `Problem::controller`: velocity_law.hpp), and the
/// agent model's rate (`Problem::dynamics`). Steppers
/// (boost::numeric::odeint, vector_space_algebra over Eigen):
///   - euler:  fixed step dt (explicit Euler);
///   - rk4:    fixed step dt (classical Runge-Kutta 4);
///   - dopri5: controlled Dormand-Prince 5(4), absolute and relative error tolerance `tolerance`,
///             first trial step dt; rejected trials are retried with the step odeint proposes.
/// Every step ends exactly at t_end at the latest (the last step is shortened). After each
/// accepted step every agent's position is projected onto Q (controller.hpp, `project_onto`):
/// this is the one place where a step's new state becomes the agents' positions
/// (`apply_step` in simulation.cpp).
///
/// Stop rule: at every step (t = 0 included) the right-hand side is evaluated at the current state
/// (it is also the first Runge-Kutta stage of the next step, so it costs nothing extra); the run
/// stops as `converged` when the largest agent speed max_i |dp_i/dt| is below `tolerance` (for a
/// unicycle or double integrator the rate of its whole state, agent_dynamics.hpp), or
/// (when `stall_window` > 0) when H changed by at most `stall_rel_change` |H| over the last
/// `stall_window` steps, |H(s - w) - H(s)| <= stall_rel_change |H(s - w)|; else at t_end, else when
/// the observer returns false (`interrupted`), else after `max_steps`.
///
/// Resume: the observer sees, with every step, the `RunState` the step starts from; passing it
/// back as `SimulationOptions::resume` continues the run from that step bit for bit (the same
/// later steps, H and positions as the uninterrupted run): a checkpoint needs nothing else.
///
/// Observer: called once per step, step 0 being the initial state, with t, positions, H, the
/// gradient norm (Euclidean norm of all 2n entries of dH/dp), the minimum separation, the largest
/// speed, and (centralised mode) the diagram and evaluation at that state.
///
/// Decentralised mode (`Mode::decentralised`): every agent i computes its own velocity from its own
/// local OrderKDiagram of {p_i} and the positions of its neighbour set only, taking from it only the
/// cells of P_i (its gradient, or M_{W_i} and C_{W_i}), and its separation term from the same set.
/// The neighbour sets are those the agents' local diagrams gave at the start of the current step
/// (the previous step's N_i for the states inside the step), and the t = 0 sets come from one
/// global diagram (the initial discovery). `NeighbourRule::paper` uses N_i (docs/mathematics.md,
/// "Order-k cells"); `NeighbourRule::two_hop` uses N_i ∪ (union over j in N_i of N_j), which is what
/// a step that changes the diagram's topology needs (see decentralised.hpp). H and the gradient
/// norm reported to the observer are then sums of the agents' local shares (each cell's H over its
/// k owners), so they match the centralised values up to rounding; positions match exactly when
/// the neighbour sets suffice.
///
/// Determinism: the diagram is deterministic; `coverage::evaluate` is bitwise the same for any
/// thread count; the controller and the decentralised agents write per-agent slots. So the whole
/// trajectory is bit for bit the same for any `threads`.
#include <functional>
#include <limits>
#include <string_view>
#include <optional>
#include <vector>

#include "hovcov/control/agent_dynamics.hpp"
#include "hovcov/control/controller.hpp"
#include "hovcov/control/velocity_law.hpp"
#include "hovcov/cost/cost_function.hpp"
#include "hovcov/coverage/evaluate.hpp"
#include "hovcov/density/density.hpp"
#include "hovcov/density/density_over_time.hpp"
#include "hovcov/geometry/convex_polygon.hpp"
#include "hovcov/geometry/region.hpp"
#include "hovcov/voronoi/order_k_diagram.hpp"

namespace hovcov::control {

/// The ODE stepper (see the file comment).
enum class Method {
  euler,   ///< explicit Euler, fixed step dt
  rk4,     ///< classical Runge-Kutta 4, fixed step dt
  dopri5,  ///< controlled Dormand-Prince 5(4), first trial step dt
};

/// How the closed loop is integrated and when it stops.
struct IntegratorOptions {
  Method method = Method::rk4;  ///< the stepper
  double dt = 0.05;          ///< step (first trial step for dopri5), > 0, in time units
  double t_end = 50.0;       ///< end time, > 0
  double tolerance = 1e-8;   ///< dopri5 error tolerance; stop when max speed < it; > 0
  long max_steps = std::numeric_limits<long>::max();  ///< safety limit, >= 1
  long stall_window = 0;          ///< steps w of the H-change rule; 0 = rule off
  double stall_rel_change = 0.0;  ///< the rule's bound on |H(s - w) - H(s)| / |H(s - w)|, >= 0
};

/// Why a run stopped.
enum class StopReason {
  speed,        ///< max_i |dp_i/dt| < tolerance (converged)
  stall,        ///< H changed by at most stall_rel_change over stall_window steps (converged)
  t_end,        ///< reached t_end
  interrupted,  ///< the observer returned false
  max_steps,    ///< reached max_steps
};

/// "speed", "stall", "t_end", "interrupted", "max_steps" (as summary.json writes them).
std::string_view to_string(StopReason reason);

/// Where a run stands at the start of a step: everything `simulate` carries from one step to the
/// next, so that a run continued from it is the uninterrupted run bit for bit (file comment).
struct RunState {
  long step = 0;        ///< the step about to be observed (0 = the initial state)
  double t = 0.0;       ///< its time
  double dt = 0.0;      ///< the step the integrator tries next (dopri5's proposal; dt otherwise)
  Points positions;     ///< \#n by 2, exactly the state
  /// Decentralised mode: the neighbour set S_i each agent uses at this state; centralised: empty.
  std::vector<std::vector<int>> neighbour_sets;
  double H_initial = 0.0;       ///< H at t = 0
  double min_separation = 0.0;  ///< smallest over the steps before this one (+inf at step 0)
  long rejected_steps = 0;      ///< dopri5 trials rejected so far
  std::vector<double> H_window; ///< H of the last stall_window steps before this one, oldest first
  /// The agent model's entries of the state (agent_dynamics.hpp's layout); empty for the single
  /// integrator.
  std::vector<double> extra_state;
};

/// Who computes the velocities.
enum class Mode {
  centralised,    ///< one diagram of all agents per right-hand side
  decentralised,  ///< every agent its own local diagram of its neighbour set
};
/// The neighbour set S_i of an agent in decentralised mode.
enum class NeighbourRule {
  paper,    ///< S_i = N_i of the step's start (docs/mathematics.md, "Order-k cells")
  two_hop,  ///< S_i = N_i and the N_j of its neighbours (decentralised.hpp)
};

/// coverage::evaluate or a replacement of the same contract (e.g. one that calls a Python phi in
/// batches); empty = coverage::evaluate.
using Evaluator = std::function<coverage::Evaluation(const OrderKDiagram&, const Density&,
                                                     const CostFunction&, const coverage::EvaluateOptions&)>;

/// How `simulate` runs (speed and mode; the trajectory does not depend on `threads`).
struct SimulationOptions {
  /// Worker threads: 0 = oneTBB's default, n >= 1 a task_arena of n threads. Speed only.
  int threads = 0;
  Mode mode = Mode::centralised;                       ///< centralised or decentralised
  NeighbourRule neighbours = NeighbourRule::two_hop;   ///< decentralised mode's S_i
  /// Options of coverage::evaluate (its `threads` is overridden by `threads` above).
  coverage::EvaluateOptions evaluate;
  /// Continue from this state (an observer's `StepState::state` of an earlier run of the same
  /// problem, initial positions and options) instead of t = 0; borrowed for the call. null: start.
  const RunState* resume = nullptr;
  /// Centralised mode: what evaluates the cost on each diagram (empty: coverage::evaluate).
  Evaluator evaluator;
};

/// What the closed loop is: Q, k, phi, f, the control law and the agent model. phi, f and a
/// law of one's own are borrowed.
struct Problem {
  ConvexPolygon region;                ///< Q
  int order = 1;                       ///< k, 1 <= k <= n-1
  const Density* density = nullptr;    ///< phi (borrowed, must outlive the call)
  const CostFunction* cost = nullptr;  ///< f (borrowed, must outlive the call)
  ControllerOptions controller;        ///< the built-in law and its options (when `law` is null)
  /// A control law of one's own (velocity_law.hpp; borrowed; centralised mode only); null: the
  /// built-in law of `controller`.
  const VelocityLaw* law = nullptr;
  AgentDynamics dynamics{};            ///< the agent model (default: single integrator)
  /// A density that moves (borrowed): when set, phi(., t) is taken from it at every state and
  /// `density` is not used (may be null).
  const DensityOverTime* density_over_time = nullptr;
  /// Q when it is not convex (holes, or a non-convex outer ring); `region` is then its convex
  /// hull. The diagram is built in it, each step of an agent is kept in its free space
  /// (move_in_free_space: it stops where its path first meets the boundary and slides along
  /// it), and the centroid law steers to the nearest point of Q when C_{W_i} is outside it.
  /// Empty: Q = region (convex).
  std::optional<Region> free_space{};
};

/// One step as the observer sees it. References are valid during the call only.
struct StepState {
  long step = 0;                 ///< 0 = the initial state
  double t = 0.0;                ///< time of this state
  const Points& positions;       ///< \#n by 2
  const Points& velocities;      ///< \#n by 2: dp_i/dt at this state
  double H = 0.0;                ///< the coverage cost at this state
  double gradient_norm = 0.0;    ///< sqrt(sum_i |dH/dp_i|^2)
  double min_separation = 0.0;   ///< smallest distance between two agents
  double max_speed = 0.0;        ///< max_i |dp_i/dt|
  /// Centralised mode: the diagram at this state; decentralised: nullptr.
  const OrderKDiagram* diagram = nullptr;
  /// Centralised mode: the evaluation at this state; decentralised: nullptr.
  const coverage::Evaluation* evaluation = nullptr;
  /// Decentralised mode: the neighbour set each agent used for this state (global indices,
  /// ascending, without the agent); centralised: nullptr.
  const std::vector<std::vector<int>>* neighbour_sets = nullptr;
  /// The state this step starts from: SimulationOptions::resume with it repeats this call and
  /// continues (file comment, "Resume").
  const RunState* state = nullptr;
  /// Unicycles: the headings theta_i (\#n); else nullptr.
  const std::vector<double>* headings = nullptr;
  /// Unicycles: (v_i, omega_i); double integrators: the accelerations u_i; single: nullptr.
  const Points* inputs = nullptr;
  /// phi at this state's time (Problem::density, or Problem::density_over_time at t).
  const Density* density = nullptr;
};

/// Return false to stop the run (reported as interrupted). Called on the thread that called
/// `simulate`, once per step, never concurrently.
using Observer = std::function<bool(const StepState&)>;

/// What a run ended with.
struct SimulationResult {
  Points final_positions;     ///< \#n by 2, the last state (projected onto Q)
  double t_final = 0.0;       ///< its time
  long steps = 0;             ///< accepted steps
  long rejected_steps = 0;    ///< dopri5 trials rejected
  long rhs_evaluations = 0;   ///< diagram builds + evaluations (centralised) / rounds (decentralised)
  bool converged = false;     ///< stopped because max speed < tolerance
  bool interrupted = false;   ///< stopped because the observer returned false
  StopReason stop_reason = StopReason::t_end;  ///< why it stopped (converged: speed or stall)
  double H_initial = 0.0;     ///< H at t = 0
  double H_final = 0.0;       ///< H at t_final
  double max_speed_final = 0.0; ///< max_i |dp_i/dt| at t_final
  double min_separation = 0.0; ///< smallest over all steps
};

/// Integrates the closed loop (see the file comment).
/// @param[in] problem     Q, k, phi, f, controller
/// @param[in] initial     \#n by 2 positions inside Q, n >= 2
/// @param[in] integrator  stepper, dt, t_end, tolerance
/// @param[in] options     threads, mode, neighbour rule, evaluate options
/// @param[in] observer    called once per step (may be empty)
/// @return the final state and counts
/// @throws InvalidInput  bad options, null density/cost, a cost rejecting k, fewer than 2 agents,
///                       an initial agent outside Q, a resume state of another size or mode,
///                       bad agent dynamics, a law of one's own or an evaluator in decentralised
///                       mode, a law returning the wrong number of commands;
///                       whatever the observer throws is passed on.
/// Thread-safety: may be called concurrently (it only reads `problem`; phi and f must allow
/// concurrent calls, as their concepts require).
SimulationResult simulate(const Problem& problem, const Points& initial,
                          const IntegratorOptions& integrator, const SimulationOptions& options = {},
                          const Observer& observer = {});

/// The control law's commands at `positions` (centralised), with the diagram and evaluation.
struct Dynamics {
  OrderKDiagram diagram;            ///< the order-k diagram of the positions
  coverage::Evaluation evaluation;  ///< H, gradient, M_W, C_W on it
  Points velocities;                ///< \#n by 2: the law's w_i (dp_i/dt of single integrators)
};

/// One centralised right-hand side at t = 0 (agents at rest, heading 0): build, evaluate, the law
/// (`problem.law` or the built-in one), all with `options.threads`
/// worker threads (0: the current arena or oneTBB's default; n: a task_arena of n, unless the
/// caller already runs in one of that size).
/// @param[in] problem    Q, k, phi, f, controller
/// @param[in] positions  \#n by 2
/// @param[in] options    evaluate options, `threads` included
/// @return the diagram, the evaluation and the velocities
/// @throws InvalidInput  threads < 0, bad evaluate options, a cost rejecting k, a bad diagram input
Dynamics evaluate_dynamics(const Problem& problem, const Points& positions,
                           const coverage::EvaluateOptions& options = {});

}  // namespace hovcov::control
