// SPDX-License-Identifier: GPL-3.0-or-later
// BM_OrderKRandomAgents/n/k: the C++ side of python/bench/bench_python.py's diagram figure. The
// sites are io::random_points_in(unit square, n, seed 1), which the Python side gets bit for bit
// from a scenario's `agents.random: {count: n, seed: 1}`, so both time the same build.
#include <benchmark/benchmark.h>

#include "bench_sites.hpp"
#include "hovcov/io/random_agents.hpp"
#include "hovcov/voronoi/order_k_diagram.hpp"

namespace {

void BM_OrderKRandomAgents(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0)), k = static_cast<int>(state.range(1));
  const hovcov::Points sites = hovcov::io::random_points_in(hovcov::bench::unit_square(), n, 1);
  for (auto _ : state) {
    hovcov::OrderKDiagram d(sites, hovcov::bench::unit_square(), k);
    benchmark::DoNotOptimize(d.cells().size());
  }
}

}  // namespace

BENCHMARK(BM_OrderKRandomAgents)->Args({50, 2})->Args({10000, 2})->Unit(benchmark::kMillisecond)->UseRealTime();
