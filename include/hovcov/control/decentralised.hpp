// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// One agent's own computation in decentralised mode: its velocity from its local diagram.
///
/// Agent i knows its position and the positions of the agents of its neighbour set S_i (global
/// indices). It builds OrderKDiagram({p_i} ∪ {p_j : j in S_i}, Q, k) (the local sites in ascending
/// global index, so the local cells come in the same order as the global ones), evaluates the cost
/// on it and keeps only its own entries: dH/dp_i, M_{W_i}, C_{W_i}, the H of the cells of P_i, and
/// the local N_i (mapped back to global indices) for the next step.
///
/// Why N_i suffices at a fixed state: a cell V(T) with i in T is Q cut by the bisector half-planes
/// of its edges; each edge separates V(T) from an adjacent cell T - a + b, and b is in N_i. So
/// the local cells of P_i equal the global ones as long as S_i contains N_i *of the same state*.
///
/// Why N_i of the previous step does not always suffice: when the agents move, the diagram can
/// change topology inside one step. Order 1, four agents a, b, i, j with the Delaunay edge ab
/// flipping to ij during the step: before, j is not a neighbour of i (their cells meet nowhere);
/// after, V_i and V_j share an edge, so i's local diagram (without j) has the wrong cell. j was a
/// neighbour of a and of b, i.e. a neighbour of a neighbour. `NeighbourRule::two_hop` adds those:
/// S_i = N_i ∪ (∪_{j in N_i} N_j), the smallest rule of the form "agents within h hops" that covers
/// every single topology event (an edge flip adds only agents two hops away); tests/unit/control
/// shows the configuration where the paper's rule fails and two_hop gives the centralised result.
/// Measured in the paper's run (50 agents, order 2, rk4, dt 0.05, t to 50): with N_i of the
/// previous step the trajectory departs from the centralised one by 6.5e-2; with two_hop it agrees
/// to 2e-16 (|N_i| mean 8.0, max 13; |S_i| two-hop mean 22.9, max 39).
#include <vector>

#include "hovcov/control/simulation.hpp"

namespace hovcov::control {

/// What agent i computes for itself.
struct LocalResult {
  Vec2 velocity = Vec2::Zero();   ///< dp_i/dt (law + separation from S_i, saturated)
  Vec2 gradient = Vec2::Zero();   ///< dH/dp_i
  Vec2 centroid_W = Vec2::Zero(); ///< C_{W_i}
  double mass_W = 0.0;            ///< M_{W_i}
  double H_share = 0.0;           ///< (1/k) sum over T in P_i of the cell's H
  std::vector<int> neighbours;    ///< the local N_i, global indices, ascending
};

/// Agent i's local diagram, evaluation and velocity (see the file comment).
/// @param[in] problem    Q, k, phi, f, controller
/// @param[in] positions  \#n by 2, all agents (only i and S_i are read)
/// @param[in] agent      i
/// @param[in] known      S_i: global indices, ascending, without i
/// @param[in] options    evaluate options (threads forced to 1: the agent is one thread)
/// @return i's velocity, gradient, M_W, C_W, H share and local N_i
/// @throws InvalidInput  as OrderKDiagram and coverage::evaluate (bad positions, options, order)
/// Thread-safety: may be called concurrently (the simulation runs every agent in parallel).
LocalResult local_agent_step(const Problem& problem, const Points& positions, int agent,
                             const std::vector<int>& known,
                             const coverage::EvaluateOptions& options = {});

/// S_i for every agent from the neighbour sets N (ascending, without i) under `rule`.
/// @param[in] N     N_i of every agent (n lists, global indices, ascending, without i)
/// @param[in] rule  paper (S_i = N_i) or two_hop
/// @return n lists S_i, ascending, without i
std::vector<std::vector<int>> neighbour_sets(const std::vector<std::vector<int>>& N,
                                             NeighbourRule rule);

}  // namespace hovcov::control
