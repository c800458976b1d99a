// SPDX-License-Identifier: GPL-3.0-or-later
// BM_OrderK/n/k against its peers in the same run: BM_Delaunay/n (CGAL's plain Delaunay
// triangulation of the same sites, the cost floor) and BM_BruteForceOrderK/n/k (every k-subset
// inserted into one regular triangulation). `per_cell` / `per_site` are seconds per output cell
// / per site, the figures the targets compare; BM_OrderKPaired and BM_BruteForcePaired give
// their ratios from pairs of builds run back to back.
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <benchmark/benchmark.h>

#include <cmath>
#include <numeric>
#include <random>

#include "hovcov/voronoi/order_k_diagram.hpp"
#include "bench_sites.hpp"
#include "brute_force_build.hpp"
#include "paired_timing.hpp"

namespace {

using hovcov::bench::uniform_sites;
using hovcov::bench::unit_square;

void BM_OrderK(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0)), k = static_cast<int>(state.range(1));
  const auto sites = uniform_sites(n);
  std::size_t cells = 0;
  for (auto _ : state) {
    hovcov::OrderKDiagram d(sites, unit_square(), k);
    cells = d.cells().size();
    benchmark::DoNotOptimize(cells);
  }
  state.counters["cells"] = static_cast<double>(cells);
  state.counters["per_cell"] = benchmark::Counter(static_cast<double>(cells),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// 50 obstacles of 4 to 8 vertices (regular polygons of radius 0.03, turned at random) on a
// jittered 10 x 5 grid in the unit square.
const hovcov::Region& square_with_obstacles() {
  static const hovcov::Region q = [] {
    std::mt19937_64 rng(50);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<hovcov::Points> holes;
    for (int h = 0; h < 50; ++h) {
      const int m = 4 + h % 5;
      const hovcov::Vec2 c((h % 10 + 0.5 + 0.4 * (u(rng) - 0.5)) / 10.0, (h / 10 + 0.5 + 0.4 * (u(rng) - 0.5)) / 5.0);
      const double turn = 6.283185307179586 * u(rng);
      hovcov::Points ring;
      for (int i = 0; i < m; ++i) {
        const double a = turn + 6.283185307179586 * i / m;
        ring.emplace_back(c.x() + 0.03 * std::cos(a), c.y() + 0.03 * std::sin(a));
      }
      holes.push_back(std::move(ring));
    }
    return hovcov::Region({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, holes);
  }();
  return q;
}

// BM_OrderKHoles/n/k: the same sites as BM_OrderK/n/k, in the unit square with 50 obstacles (the
// diagram of the square, then cut exactly to Q: issue 20's target is 1.5x BM_OrderK's time).
void BM_OrderKHoles(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0)), k = static_cast<int>(state.range(1));
  const auto sites = uniform_sites(n);
  const hovcov::Region& q = square_with_obstacles();
  std::size_t cells = 0;
  for (auto _ : state) {
    hovcov::OrderKDiagram d(sites, q, k);
    cells = d.cells().size();
    benchmark::DoNotOptimize(cells);
  }
  state.counters["cells"] = static_cast<double>(cells);
  state.counters["per_cell"] = benchmark::Counter(static_cast<double>(cells),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// BM_OrderKWarm/n/k: an OrderKBuilder's build after one of the same sites (every level
// certifies the last build's triangulation: a simulation step's best case).
void BM_OrderKWarm(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0)), k = static_cast<int>(state.range(1));
  const auto sites = uniform_sites(n);
  hovcov::OrderKBuilder builder;
  (void)builder.build(sites, unit_square(), k);
  std::size_t cells = 0;
  for (auto _ : state) {
    hovcov::OrderKDiagram d = builder.build(sites, unit_square(), k);
    cells = d.cells().size();
    benchmark::DoNotOptimize(cells);
  }
  state.counters["cells"] = static_cast<double>(cells);
}

// BM_OrderKThreads/n/k/threads: the same build with OrderKOptions{threads} (BM_OrderK takes
// oneTBB's default); wall time, since the work is spread over threads.
void BM_OrderKThreads(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0)), k = static_cast<int>(state.range(1));
  const int threads = static_cast<int>(state.range(2));
  const auto sites = uniform_sites(n);
  std::size_t cells = 0;
  for (auto _ : state) {
    hovcov::OrderKDiagram d(sites, unit_square(), k, {threads});
    cells = d.cells().size();
    benchmark::DoNotOptimize(cells);
  }
  state.counters["cells"] = static_cast<double>(cells);
}

void BM_Delaunay(benchmark::State& state) {
  using K = CGAL::Epick;
  const int n = static_cast<int>(state.range(0));
  std::vector<K::Point_2> pts;
  for (const auto& p : uniform_sites(n)) pts.emplace_back(p.x(), p.y());
  for (auto _ : state) {
    CGAL::Delaunay_triangulation_2<K> dt(pts.begin(), pts.end());
    benchmark::DoNotOptimize(dt.number_of_faces());
  }
  state.counters["per_site"] = benchmark::Counter(static_cast<double>(n),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// Every k-subset as a candidate of one final level: what the k-set construction avoids.
void BM_BruteForceOrderK(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0)), k = static_cast<int>(state.range(1));
  const auto input = hovcov::bench::all_k_subsets(uniform_sites(n), k);
  std::size_t cells = 0;
  for (auto _ : state) {
    cells = hovcov::bench::brute_force_cells(input, unit_square());
    benchmark::DoNotOptimize(cells);
  }
  state.counters["cells"] = static_cast<double>(cells);
  state.counters["candidates"] = static_cast<double>(input.candidates.size());
}

// BM_OrderKPaired/n/k: BM_OrderK's build and BM_Delaunay's, one after the other in each
// iteration (which goes first alternates), in wall time. Counters: each one's median time, and
// `ratio`, the median per pair of (order-k time per cell) / (Delaunay time per site): the
// figure of the diagram's targets, robust to the machine's drift.
void BM_OrderKPaired(benchmark::State& state) {
  using K = CGAL::Epick;
  const int n = static_cast<int>(state.range(0)), k = static_cast<int>(state.range(1));
  const auto sites = uniform_sites(n);
  std::vector<K::Point_2> pts;
  for (const auto& p : sites) pts.emplace_back(p.x(), p.y());
  std::size_t cells = 0;
  auto order_k = [&] {
    return hovcov::bench::wall_ms([&] {
      hovcov::OrderKDiagram d(sites, unit_square(), k);
      cells = d.cells().size();
      benchmark::DoNotOptimize(cells);
    });
  };
  auto delaunay = [&] {
    return hovcov::bench::wall_ms([&] {
      CGAL::Delaunay_triangulation_2<K> dt(pts.begin(), pts.end());
      benchmark::DoNotOptimize(dt.number_of_faces());
    });
  };
  std::vector<double> ok_ms, dt_ms, ratio;
  for (auto _ : state) {
    const bool first = ok_ms.size() % 2 == 0;
    const double a = first ? order_k() : delaunay(), b = first ? delaunay() : order_k();
    ok_ms.push_back(first ? a : b), dt_ms.push_back(first ? b : a);
    ratio.push_back((ok_ms.back() / static_cast<double>(cells)) / (dt_ms.back() / n));
  }
  using hovcov::bench::median;
  state.counters["order_k_ms"] = median(ok_ms);
  state.counters["delaunay_ms"] = median(dt_ms);
  state.counters["cells"] = static_cast<double>(cells);
  state.counters["ratio"] = median(ratio);
}

// BM_BruteForcePaired/n/k: BM_BruteForceOrderK's build and BM_OrderK's likewise; `speedup` is
// the median per pair of brute-force time / order-k time.
void BM_BruteForcePaired(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0)), k = static_cast<int>(state.range(1));
  const auto sites = uniform_sites(n);
  const auto input = hovcov::bench::all_k_subsets(sites, k);
  auto order_k = [&] {
    return hovcov::bench::wall_ms([&] { benchmark::DoNotOptimize(hovcov::OrderKDiagram(sites, unit_square(), k).cells().size()); });
  };
  auto brute = [&] {
    return hovcov::bench::wall_ms([&] { benchmark::DoNotOptimize(hovcov::bench::brute_force_cells(input, unit_square())); });
  };
  std::vector<double> ok_ms, bf_ms, speedup;
  for (auto _ : state) {
    const bool first = ok_ms.size() % 2 == 0;
    const double a = first ? order_k() : brute(), b = first ? brute() : order_k();
    ok_ms.push_back(first ? a : b), bf_ms.push_back(first ? b : a);
    speedup.push_back(bf_ms.back() / ok_ms.back());
  }
  using hovcov::bench::median;
  state.counters["order_k_ms"] = median(ok_ms);
  state.counters["brute_ms"] = median(bf_ms);
  state.counters["speedup"] = median(speedup);
}

}  // namespace

BENCHMARK(BM_OrderKPaired)->Args({10000, 2})->Args({10000, 5})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_BruteForcePaired)->Args({60, 3})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Delaunay)->Arg(100)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OrderK)
    ->ArgsProduct({{100, 1000, 10000, 100000}, {1, 2, 3, 5}})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OrderKHoles)->Args({1000, 2})->Args({10000, 2})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BruteForceOrderK)->Args({20, 2})->Args({20, 3})->Args({60, 3})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OrderK)->Args({20, 2})->Args({20, 3})->Args({60, 3})->Unit(benchmark::kMillisecond);
// The build that BM_Evaluate (bench_coverage.cpp) is compared with.
BENCHMARK(BM_OrderK)->Args({50, 2})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OrderKWarm)->Args({50, 2})->Args({10000, 2})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OrderKThreads)
    ->Args({50, 2, 1})
    ->Args({10000, 2, 1})
    ->Args({10000, 2, 2})
    ->Args({100000, 2, 1})
    ->Args({100000, 2, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
