// BM_OrderK/n/k against its peers in the same run: BM_Delaunay/n (CGAL's plain Delaunay
// triangulation of the same sites, the cost floor) and BM_BruteForceOrderK/n/k (every k-subset
// inserted into one regular triangulation). `per_cell` / `per_site` are seconds per output cell
// / per site, the figures the targets compare.
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <benchmark/benchmark.h>

#include <numeric>
#include <random>

#include "../../src/voronoi/level.hpp"
#include "hovcov/voronoi/order_k_diagram.hpp"
#include "bench_sites.hpp"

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
  using namespace hovcov::detail;
  const int n = static_cast<int>(state.range(0)), k = static_cast<int>(state.range(1));
  Locations loc;
  loc.position = uniform_sites(n);
  for (int i = 0; i < n; ++i) loc.members.push_back({i});
  Candidates cand;
  cand.j = k;
  std::vector<int> t(k);
  std::iota(t.begin(), t.end(), 0);
  while (true) {
    cand.flat.insert(cand.flat.end(), t.begin(), t.end());
    int i = k - 1;
    while (i >= 0 && t[i] == n - k + i) --i;
    if (i < 0) break;
    ++t[i];
    for (int r = i + 1; r < k; ++r) t[r] = t[r - 1] + 1;
  }
  std::size_t cells = 0;
  for (auto _ : state) {
    const char* reason = "";
    const LevelInput in{loc, cand, unit_square().vertices(), true};
    auto level = certified_level(in, reason);
    const LevelCells result = level ? std::move(*level) : exact_level(in);
    cells = static_cast<std::size_t>(std::count(result.has_cell.begin(), result.has_cell.end(), 1));
    benchmark::DoNotOptimize(cells);
  }
  state.counters["cells"] = static_cast<double>(cells);
  state.counters["candidates"] = static_cast<double>(cand.size());
}

}  // namespace

BENCHMARK(BM_Delaunay)->Arg(100)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OrderK)
    ->ArgsProduct({{100, 1000, 10000, 100000}, {1, 2, 3, 5}})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BruteForceOrderK)->Args({20, 2})->Args({20, 3})->Args({60, 3})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OrderK)->Args({20, 2})->Args({20, 3})->Args({60, 3})->Unit(benchmark::kMillisecond);
// The build that BM_Evaluate (bench_coverage.cpp) is compared with.
BENCHMARK(BM_OrderK)->Args({50, 2})->Unit(benchmark::kMillisecond);
