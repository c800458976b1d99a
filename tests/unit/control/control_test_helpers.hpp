#pragma once
// Shared fixtures of the control tests: the paper's scenario and a recording observer.
#include <algorithm>
#include <atomic>
#include <cstdint>
#include <functional>
#include <thread>
#include <vector>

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

/// Runs job(0) .. job(count - 1) on up to hardware_concurrency threads (each job on one thread;
/// jobs must write only their own results). For tests whose independent cases are serial code
/// (the reference integrator, order-2 runs of 50 agents): it makes them use every core.
inline void run_jobs_in_parallel(int count, const std::function<void(int)>& job) {
  std::atomic<int> next{0};
  auto worker = [&] {
    for (int j = next++; j < count; j = next++) job(j);
  };
  const int threads = std::max(1, std::min<int>(count, static_cast<int>(std::thread::hardware_concurrency())));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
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
