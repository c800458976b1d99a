// SPDX-License-Identifier: GPL-3.0-or-later
// BM_Evaluate/n/k/cost/density: one coverage::evaluate on the configuration of BM_OrderK/n/k
// (same site generator and seed, unit square), beside BM_OrderK/n/k itself (registered here for
// the configurations below). BM_Evaluate runs on one thread (threads = 1), like the build, and
// both are compared in CPU time. cost: 0 sum_sq, 1 sum, 2 pnorm(3), 3 max, 4 bistatic_radar;
// density: 0 uniform, 1 gaussian mixture, 2 raster (64 x 64). rel_tol = 1e-8 (the target's
// "Gaussian mixture at 1e-8"); closed forms need none. Counters: `x_build` = evaluation time /
// CPU time of building the same diagram (measured beside the benchmark loop, median of 5),
// `elements`, `evaluations` (integrand calls), `cells`.
// cost 5: the radar through its reference series (hovcov's cost before the Chebyshev fits of
// P_D), the same-run peer of cost 4.
// BM_EvaluateRaster/n/size: n agents, order 1, sum_sq, on a size x size raster of four Gaussian
// bumps (the field of the CoverageControl comparison, docs/performance.md), image already loaded
// (the density and its prefix sums are built outside the loop); one thread, beside
// BM_OrderK/n/1. `pieces` counts the exactly clipped pixels plus the whole-pixel runs.
// BM_EvaluateThreads/n/k/cost/density/threads: the same with a fixed thread count (task_arena),
// in real (wall) time; its x_build compares wall time with the build's CPU time. Every cost and
// density at n = 10^4, the 1- and 2-thread runs of a configuration one after the other, so that
// their ratio (the speedup) is taken from back-to-back runs on a machine whose load drifts. Its
// counter `offered` is the speedup the machine offered at that moment: a fixed loop of exp() calls
// (no shared memory) on `threads` std::threads against one, timed right after the benchmark loop;
// a speedup is only evidence about the code where `offered` is close to the thread count.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <memory>
#include <random>
#include <thread>
#include <vector>

#include "hovcov/hovcov.hpp"
#include "bench_sites.hpp"

namespace {

using hovcov::bench::uniform_sites;
using hovcov::bench::unit_square;

// The radar cost through its reference series (the cost before the Chebyshev fits): the peer of
// cost 4 in the same run.
class RadarSeries final : public hovcov::CostFunction {
 public:
  std::string name() const override { return "bistatic_radar_series"; }
  double value(std::span<const double> d) const override {
    return -radar_.detection_series(lambda(d)).p_d;
  }
  double value_and_gradient(std::span<const double> d, std::span<double> df) const override {
    const double l = lambda(d);
    const auto pd = radar_.detection_series(l);
    for (std::size_t t = 0; t < 2; ++t)
      df[t] = pd.dp_dlambda == 0 ? 0.0 : std::min(2.0 * pd.dp_dlambda * (l / d[t]), 1.7e308);
    return -pd.p_d;
  }

 private:
  static double lambda(std::span<const double> d) {
    const double p = d[0] * d[1];
    return 1e-3 / (p * p);
  }
  hovcov::BistaticRadarCost radar_{1e-3, 1e-4};
};

std::unique_ptr<hovcov::CostFunction> bench_cost(int id) {
  switch (id) {
    case 5: return std::make_unique<RadarSeries>();
    case 0: return std::make_unique<hovcov::SumSqCost>();
    case 1: return std::make_unique<hovcov::SumCost>();
    case 2: return std::make_unique<hovcov::PNormCost>(3.0);
    case 3: return std::make_unique<hovcov::MaxCost>();
    default: return std::make_unique<hovcov::BistaticRadarCost>(1e-3, 1e-4);
  }
}

std::unique_ptr<hovcov::Density> bench_density(int id) {
  using namespace hovcov;
  if (id == 0) return std::make_unique<UniformDensity>();
  if (id == 1) {
    GaussianComponent a, b, c;
    a.weight = 0.5; a.mean = Vec2(0.3, 0.35); a.cov << 0.02, 0.005, 0.005, 0.03;
    b.weight = 0.3; b.mean = Vec2(0.75, 0.7); b.cov << 0.01, 0.0, 0.0, 0.02;
    c.weight = 0.2; c.mean = Vec2(0.5, 0.9); c.cov << 0.05, -0.01, -0.01, 0.01;
    return std::make_unique<GaussianMixture>(std::vector<GaussianComponent>{a, b, c});
  }
  RasterGrid g;
  g.width = g.height = 64;
  g.lower = Vec2(0, 0);
  g.upper = Vec2(1, 1);
  for (int r = 0; r < 64; ++r)
    for (int col = 0; col < 64; ++col)
      g.values.push_back(1.0 + 0.5 * std::sin(0.2 * r) * std::cos(0.15 * col));
  return std::make_unique<RasterDensity>(g);
}

double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// CPU seconds of one build (the build is single-threaded), median of 5.
double build_seconds(const hovcov::Points& sites, int k) {
  std::vector<double> t;
  for (int rep = 0; rep < 5; ++rep) {
    const double t0 = thread_cpu_seconds();
    hovcov::OrderKDiagram d(sites, unit_square(), k);
    benchmark::DoNotOptimize(d.cells().size());
    t.push_back(thread_cpu_seconds() - t0);
  }
  std::sort(t.begin(), t.end());
  return t[2];
}

void run_evaluate(benchmark::State& state, int threads) {
  const int n = static_cast<int>(state.range(0)), k = static_cast<int>(state.range(1));
  const auto cost = bench_cost(static_cast<int>(state.range(2)));
  const auto density = bench_density(static_cast<int>(state.range(3)));
  const auto sites = uniform_sites(n);
  const hovcov::OrderKDiagram diagram(sites, unit_square(), k);
  hovcov::coverage::EvaluateOptions o;
  o.rel_tol = 1e-8;
  o.threads = threads;
  long elements = 0, evaluations = 0;
  for (auto _ : state) {
    const auto ev = hovcov::coverage::evaluate(diagram, *density, *cost, o);
    elements = ev.stats.elements;
    evaluations = ev.stats.evaluations;
    benchmark::DoNotOptimize(ev.H);
  }
  state.counters["evaluations"] = static_cast<double>(evaluations);
  state.counters["cells"] = static_cast<double>(diagram.cells().size());
  state.counters["elements"] = static_cast<double>(elements);
  // build / (seconds per iteration), inverted: seconds per iteration / build seconds.
  state.counters["x_build"] = benchmark::Counter(build_seconds(sites, k),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// Wall seconds of a fixed amount of exp() (~0.15 s on one core) split over `threads` threads.
double exp_loop_seconds(int threads) {
  constexpr long kCalls = 20000000;
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<std::thread> pool;
  std::vector<double> sums(static_cast<std::size_t>(threads));
  for (int t = 0; t < threads; ++t)
    pool.emplace_back([&sums, t, threads] {
      double s = 0, x = 0.1 + t;
      for (long i = 0; i < kCalls / threads; ++i, x += 1e-9) s += std::exp(-x);
      sums[static_cast<std::size_t>(t)] = s;
    });
  for (auto& p : pool) p.join();
  benchmark::DoNotOptimize(sums.data());
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void BM_Evaluate(benchmark::State& state) { run_evaluate(state, 1); }

hovcov::RasterGrid four_bumps(int size) {
  hovcov::RasterGrid g;
  g.width = g.height = size;
  g.lower = hovcov::Vec2(0, 0);
  g.upper = hovcov::Vec2(1, 1);
  const double bumps[4][3] = {{0.25, 0.25, 0.08}, {0.75, 0.3, 0.1}, {0.3, 0.75, 0.12}, {0.7, 0.7, 0.06}};
  g.values.resize(static_cast<std::size_t>(size) * static_cast<std::size_t>(size));
  for (int r = 0; r < size; ++r)
    for (int c = 0; c < size; ++c) {
      const double x = (c + 0.5) / size, y = 1.0 - (r + 0.5) / size;
      double v = 0;
      for (const auto& b : bumps)
        v += std::exp(-((x - b[0]) * (x - b[0]) + (y - b[1]) * (y - b[1])) / (2 * b[2] * b[2]));
      g.values[static_cast<std::size_t>(r) * static_cast<std::size_t>(size) + static_cast<std::size_t>(c)] = v;
    }
  return g;
}

// The same raster without its prefix sums: evaluate clips every covered pixel (the method before
// the prefix sums), the same-run peer of BM_EvaluateRaster.
class PixelByPixel final : public hovcov::Density {
 public:
  explicit PixelByPixel(const hovcov::RasterDensity& r) : r_(r) {}
  double value(const hovcov::Vec2& q) const override { return r_.value(q); }
  const hovcov::RasterGrid* raster_grid() const override { return r_.raster_grid(); }

 private:
  const hovcov::RasterDensity& r_;
};

void run_evaluate_raster(benchmark::State& state, bool prefix_sums) {
  const int n = static_cast<int>(state.range(0)), size = static_cast<int>(state.range(1));
  const hovcov::RasterDensity raster(four_bumps(size));
  const PixelByPixel pixels(raster);
  const hovcov::Density& density = prefix_sums ? static_cast<const hovcov::Density&>(raster) : pixels;
  const hovcov::SumSqCost cost;
  const auto sites = uniform_sites(n);
  const hovcov::OrderKDiagram diagram(sites, unit_square(), 1);
  hovcov::coverage::EvaluateOptions o;
  o.threads = 1;
  long pieces = 0;
  for (auto _ : state) {
    const auto ev = hovcov::coverage::evaluate(diagram, density, cost, o);
    pieces = ev.stats.pieces;
    benchmark::DoNotOptimize(ev.H);
  }
  state.counters["pieces"] = static_cast<double>(pieces);
  state.counters["x_build"] = benchmark::Counter(build_seconds(sites, 1),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
void BM_EvaluateRaster(benchmark::State& state) { run_evaluate_raster(state, true); }
void BM_EvaluateRasterPixels(benchmark::State& state) { run_evaluate_raster(state, false); }
void BM_EvaluateThreads(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(4));
  run_evaluate(state, threads);
  state.counters["offered"] = exp_loop_seconds(1) / exp_loop_seconds(threads);
}

// Every cost and density at n = 10^4, order 2; threads 1 and 2 adjacent.
void thread_configurations(benchmark::internal::Benchmark* b) {
  for (int density : {0, 1, 2})
    for (int cost : {0, 1, 2, 3, 4})
      for (int threads : {1, 2}) b->Args({10000, 2, cost, density, threads});
}

}  // namespace

// BM_OrderK/50/2, /1000/2, /10000/2 of the same sites are registered in bench_order_k.cpp.
BENCHMARK(BM_Evaluate)
    ->ArgsProduct({{50}, {2}, {0, 1, 2, 3, 4, 5}, {0, 1, 2}})
    ->ArgsProduct({{1000}, {1, 2, 3}, {0, 3}, {0, 1}})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EvaluateRaster)->Args({100, 1024})->Args({1000, 1024})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EvaluateRasterPixels)->Args({100, 1024})->Args({1000, 1024})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EvaluateThreads)
    ->Apply(thread_configurations)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
