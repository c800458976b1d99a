// SPDX-License-Identifier: GPL-3.0-or-later
// BM_RenderPartition/cells: the partition picture of an order-2 diagram of about `cells` cells
// as a 1024x1024 PNG in memory (render_partition, then encode_png; the default style: 2x
// supersampled canvas, box filter), beside BM_OrderKBuild/cells, the OrderKDiagram
// construction of the very same diagram (the target: rendering takes at most the time of
// building). Writing the file would add only the operating system's copy. Both use every core:
// the build oneTBB's default threads, the render oneTBB for the cells' fills, the canvas's row
// blocks (clearing, painting, box filter) and the PNG's pieces (an opaque partition has no
// triangles and does not use OpenGL: see src/render/gl_canvas.hpp); pictures with lines use
// llvmpipe's default rasterisers too (one per core, LP_NUM_THREADS unset). Callgrind counts
// every thread's instructions; LP_NUM_THREADS=0 keeps llvmpipe's work in the calling thread.
//
// The phases, so that the reason for what stays is visible:
//   BM_RenderPixels/cells  render_partition alone (scene, painting, box filter);
//   BM_EncodePng/cells     encode_png of that picture;
//   BM_RenderCanvas        a picture of next to nothing drawn with OpenGL (one agent, one step
//                          of render_trajectories: the outline's triangles): binding, clearing
//                          and reading back the 2048x2048 canvas and the box filter, the floor
//                          of every picture with lines;
//   BM_EncodeBlank         a blank 1024x1024 picture made and encoded: the floor of any PNG
//                          picture at these settings.
// Animations (issue 22):
//   BM_AnimationFrame/cells  one 1280x720 frame of an animation: render_partition and
//                            AnimationWriter::add_frame (libx264, MP4), two slightly different
//                            diagrams in turn so that no frame repeats the one before;
//   BM_PngFrame/cells        the same frames written as PNG (render_partition, encode_png): the
//                            peer; the target is at most 2x its time.
// The first render of a process (context creation, shader JIT) is done before timing.
#include <benchmark/benchmark.h>

#include <map>

#include "hovcov/render/animation.hpp"
#include "hovcov/render/figures.hpp"
#include "hovcov/voronoi/order_k_diagram.hpp"
#include "bench_sites.hpp"

namespace {

using hovcov::bench::uniform_sites;
using hovcov::bench::unit_square;

constexpr int kOrder = 2;

// An order-2 diagram of uniform sites has about 2.4n cells; n is chosen as (cells + 2) / 3,
// which gives 82 cells for 100 and 9799 for 10^4 (the `cells` counter says how many).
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
  std::size_t bytes = 0;
  for (auto _ : state) {
    const std::string png = hovcov::render::encode_png(hovcov::render::render_partition(d));
    bytes = png.size();
    benchmark::DoNotOptimize(png.data());
  }
  state.counters["cells"] = static_cast<double>(d.cells().size());
  state.counters["bytes"] = static_cast<double>(bytes);
}

void BM_OrderKBuild(benchmark::State& state) {
  const auto& d = diagram_for(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    hovcov::OrderKDiagram built(d.sites(), unit_square(), kOrder);
    benchmark::DoNotOptimize(built.cells().size());
  }
  state.counters["cells"] = static_cast<double>(d.cells().size());
}

void BM_RenderPixels(benchmark::State& state) {
  const auto& d = diagram_for(static_cast<int>(state.range(0)));
  benchmark::DoNotOptimize(hovcov::render::render_partition(d));  // warm-up
  for (auto _ : state) {
    hovcov::render::Image im = hovcov::render::render_partition(d);
    benchmark::DoNotOptimize(im.pixels().data());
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

void BM_RenderCanvas(benchmark::State& state) {
  hovcov::render::Trajectories one;
  one.times = {0.0};
  one.positions = {{hovcov::Vec2(0.5, 0.5)}};
  benchmark::DoNotOptimize(hovcov::render::render_trajectories(unit_square(), one));  // warm-up
  for (auto _ : state) {
    hovcov::render::Image im = hovcov::render::render_trajectories(unit_square(), one);
    benchmark::DoNotOptimize(im.pixels().data());
  }
}

void BM_EncodeBlank(benchmark::State& state) {
  std::size_t bytes = 0;
  for (auto _ : state) {
    const hovcov::render::Image blank(1024, 1024, {255, 255, 255});
    const std::string png = hovcov::render::encode_png(blank);
    bytes = png.size();
    benchmark::DoNotOptimize(png.data());
  }
  state.counters["bytes"] = static_cast<double>(bytes);
}

// The diagram for `cells` and a copy with every site moved by 0.002: consecutive frames differ.
const hovcov::OrderKDiagram& moved_diagram_for(int cells) {
  static std::map<int, hovcov::OrderKDiagram> cache;
  auto it = cache.find(cells);
  if (it == cache.end()) {
    hovcov::Points p = diagram_for(cells).sites();
    for (hovcov::Vec2& q : p) q = (q + hovcov::Vec2(0.002, 0.001)).cwiseMin(hovcov::Vec2(0.999, 0.999));
    it = cache.emplace(cells, hovcov::OrderKDiagram(p, unit_square(), kOrder)).first;
  }
  return it->second;
}

hovcov::render::FigureStyle frame_style() {
  hovcov::render::FigureStyle style;
  style.width = 1280;
  style.height = 720;
  return style;
}

void BM_AnimationFrame(benchmark::State& state) {
  const int cells = static_cast<int>(state.range(0));
  const hovcov::OrderKDiagram* d[2] = {&diagram_for(cells), &moved_diagram_for(cells)};
  const auto style = frame_style();
  hovcov::render::AnimationWriter writer("bench.mp4", 1280, 720, 25);
  writer.add_frame(hovcov::render::render_partition(*d[1], style));  // warm-up
  long frame = 0;
  for (auto _ : state) writer.add_frame(hovcov::render::render_partition(*d[frame++ % 2], style));
  state.counters["cells"] = static_cast<double>(d[0]->cells().size());
}

void BM_PngFrame(benchmark::State& state) {
  const int cells = static_cast<int>(state.range(0));
  const hovcov::OrderKDiagram* d[2] = {&diagram_for(cells), &moved_diagram_for(cells)};
  const auto style = frame_style();
  benchmark::DoNotOptimize(hovcov::render::render_partition(*d[1], style));  // warm-up
  long frame = 0;
  for (auto _ : state) {
    const std::string png = hovcov::render::encode_png(hovcov::render::render_partition(*d[frame++ % 2], style));
    benchmark::DoNotOptimize(png.data());
  }
  state.counters["cells"] = static_cast<double>(d[0]->cells().size());
}

}  // namespace

BENCHMARK(BM_AnimationFrame)->ArgName("cells")->Arg(100)->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PngFrame)->ArgName("cells")->Arg(100)->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RenderPartition)->ArgName("cells")->Arg(100)->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OrderKBuild)->ArgName("cells")->Arg(100)->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RenderPixels)->ArgName("cells")->Arg(100)->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EncodePng)->ArgName("cells")->Arg(100)->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RenderCanvas)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EncodeBlank)->Unit(benchmark::kMillisecond);
