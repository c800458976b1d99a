// BM_RenderPartition/cells: the partition picture (1024x1024, default style: 3x supersampled
// OSMesa canvas, box filter) of an order-2 diagram of about `cells` cells, beside
// BM_OrderKBuild/cells, the OrderKDiagram construction of the very same diagram (the target:
// rendering takes at most the time of building). BM_EncodePng/cells is the PNG encoding of that
// picture, which writing a file adds. The first render of a process (context creation, shader
// JIT) is done before timing.
#include <benchmark/benchmark.h>

#include <map>
#include <random>

#include "hovcov/render/figures.hpp"
#include "hovcov/voronoi/order_k_diagram.hpp"
#include "bench_sites.hpp"

namespace {

using hovcov::bench::uniform_sites;
using hovcov::bench::unit_square;

constexpr int kOrder = 2;

// An order-2 diagram of uniform sites has about 3n cells; n is chosen for ~`cells` cells.
int sites_for(int cells) { return std::max(3, (cells + 2) / 3); }

const hovcov::OrderKDiagram& diagram_for(int cells) {
  static std::map<int, hovcov::OrderKDiagram> cache;
  auto it = cache.find(cells);
  if (it == cache.end()) {
    it = cache.emplace(cells, hovcov::OrderKDiagram(uniform_sites(sites_for(cells)), unit_square(), kOrder)).first;
  }
  return it->second;
}

void BM_RenderPartition(benchmark::State& state) {
  const auto& d = diagram_for(static_cast<int>(state.range(0)));
  benchmark::DoNotOptimize(hovcov::render::render_partition(d));  // warm-up
  for (auto _ : state) {
    hovcov::render::Image im = hovcov::render::render_partition(d);
    benchmark::DoNotOptimize(im.pixels().data());
  }
  state.counters["cells"] = static_cast<double>(d.cells().size());
}

void BM_OrderKBuild(benchmark::State& state) {
  const auto& d = diagram_for(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    hovcov::OrderKDiagram built(d.sites(), unit_square(), kOrder);
    benchmark::DoNotOptimize(built.cells().size());
  }
  state.counters["cells"] = static_cast<double>(d.cells().size());
}

void BM_EncodePng(benchmark::State& state) {
  const auto& d = diagram_for(static_cast<int>(state.range(0)));
  const hovcov::render::Image im = hovcov::render::render_partition(d);
  std::size_t bytes = 0;
  for (auto _ : state) {
    const std::string png = hovcov::render::encode_png(im);
    bytes = png.size();
    benchmark::DoNotOptimize(png.data());
  }
  state.counters["bytes"] = static_cast<double>(bytes);
}

}  // namespace

BENCHMARK(BM_RenderPartition)->ArgName("cells")->Arg(100)->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OrderKBuild)->ArgName("cells")->Arg(100)->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EncodePng)->ArgName("cells")->Arg(100)->Arg(10000)->Unit(benchmark::kMillisecond);
