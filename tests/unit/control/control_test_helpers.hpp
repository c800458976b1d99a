// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Shared fixtures of the control tests: the paper's scenario and a recording observer.
#include <algorithm>
#include <atomic>
#include <cstdint>
#include <functional>
#include <thread>
#include <vector>

#include "support/parallel_jobs.hpp"
#include "hovcov/control/simulation.hpp"
#include "hovcov/cost/sum_sq.hpp"
#include "hovcov/density/uniform_density.hpp"
#include "hovcov/io/random_agents.hpp"

namespace hovcov::test {

inline ConvexPolygon control_unit_square() {
  return ConvexPolygon(Points{{0, 0}, {1, 0}, {1, 1}, {0, 1}});
}

/// data/scenarios/paper_order2_50.yaml: 50 agents, seed 20150701, order 2, sum_sq, phi = 1.
inline constexpr std::uint64_t paper_seed = 20150701;

inline const UniformDensity& uniform_phi() {
  static const UniformDensity phi;
  return phi;
}
inline const SumSqCost& sum_sq_cost() {
  static const SumSqCost f;
  return f;
}

inline control::Problem paper_problem(int order = 2) {
  control::Problem p{control_unit_square(), order, &uniform_phi(), &sum_sq_cost(), {}};
  p.controller.law = control::Law::gradient;
  p.controller.gain = 1.0;
  return p;
}

inline Points paper_agents(std::uint64_t seed = paper_seed, int n = 50) {
  return io::random_points_in(control_unit_square(), n, seed);
}

inline control::IntegratorOptions paper_integrator() {
  control::IntegratorOptions in;
  in.method = control::Method::rk4;
  in.dt = 0.05;
  in.t_end = 50.0;
  in.tolerance = 1e-8;
  return in;
}


/// Everything the observer saw.
struct Recording {
  std::vector<double> t, H, grad, sep, speed;
  std::vector<Points> positions;
  std::vector<std::vector<std::vector<int>>> sets;
  control::Observer observer() {
    return [this](const control::StepState& s) {
      t.push_back(s.t);
      H.push_back(s.H);
      grad.push_back(s.gradient_norm);
      sep.push_back(s.min_separation);
      speed.push_back(s.max_speed);
      positions.push_back(s.positions);
      if (s.neighbour_sets) sets.push_back(*s.neighbour_sets);
      return true;
    };
  }
};

}  // namespace hovcov::test
