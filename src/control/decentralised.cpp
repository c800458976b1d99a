// SPDX-License-Identifier: GPL-3.0-or-later
// One agent's own step in decentralised mode (decentralised.hpp).
#include "hovcov/control/decentralised.hpp"

#include <algorithm>

namespace hovcov::control {

LocalResult local_agent_step(const Problem& problem, const Points& positions, int agent,
                             const std::vector<int>& known,
                             const coverage::EvaluateOptions& options) {
  // Local sites: i and S_i in ascending global index, so local cell order = global cell order.
  std::vector<int> ids(known);
  ids.push_back(agent);
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  const int k = problem.order;
  if (static_cast<int>(ids.size()) <= k) {
    // Too few known agents for an order-k diagram: fall back to everyone (documented).
    ids.resize(positions.size());
    for (int j = 0; j < static_cast<int>(ids.size()); ++j) ids[j] = j;
  }
  Points local_sites(ids.size());
  for (std::size_t a = 0; a < ids.size(); ++a) local_sites[a] = positions[ids[a]];
  const int me = static_cast<int>(std::lower_bound(ids.begin(), ids.end(), agent) - ids.begin());

  const OrderKDiagram diagram = problem.free_space ? OrderKDiagram(local_sites, *problem.free_space, k)
                                                   : OrderKDiagram(local_sites, problem.region, k);
  coverage::EvaluateOptions one = options;
  one.threads = 1;
  const coverage::Evaluation e = coverage::evaluate(diagram, *problem.density, *problem.cost, one);

  LocalResult r;
  r.gradient = e.gradient[me];
  r.centroid_W = e.centroid_W[me];
  r.mass_W = e.mass_W[me];
  double h = 0.0;
  for (int c : diagram.cells_of(me)) h += e.cell_H[c];
  r.H_share = h / k;
  for (int j : diagram.neighbors(me)) r.neighbours.push_back(ids[j]);

  Vec2 v = law_velocity(problem.controller, positions[agent], r.gradient, r.centroid_W);
  if (problem.controller.separation) {
    // The same formula as separation_term, over the known agents (ascending j).
    const Points u = separation_term(local_sites, *problem.controller.separation);
    v += u[me];
  }
  r.velocity = saturate(v, problem.controller.max_speed);
  return r;
}

std::vector<std::vector<int>> neighbour_sets(const std::vector<std::vector<int>>& N,
                                             NeighbourRule rule) {
  if (rule == NeighbourRule::paper) return N;
  const int n = static_cast<int>(N.size());
  std::vector<std::vector<int>> S(n);
  for (int i = 0; i < n; ++i) {
    std::vector<int> s = N[i];
    for (int j : N[i]) s.insert(s.end(), N[j].begin(), N[j].end());
    std::sort(s.begin(), s.end());
    s.erase(std::unique(s.begin(), s.end()), s.end());
    s.erase(std::remove(s.begin(), s.end(), i), s.end());
    S[i] = std::move(s);
  }
  return S;
}

}  // namespace hovcov::control
