// SPDX-License-Identifier: GPL-3.0-or-later
// hovcov-icount MODE N K REPS [THREADS]: builds the benchmark sites' diagram REPS times, for
// instruction counts under callgrind (scripts/count-instructions.sh subtracts a REPS = 0 run).
// On a shared machine instruction counts are the figure that does not move with the load.
//   MODE dt     CGAL's plain Delaunay triangulation of the n sites (the peer of BM_OrderK)
//        ok     OrderKDiagram(sites, unit square, k, {threads})
//        warm   OrderKDiagram warm-started from a diagram of the same sites built before the
//               repetitions (every level certifies the kept triangulation: the best case of a
//               simulation step), keeping its own structure as a simulation does
//        sim    warm, and built in the storage of the previous repetition's diagram
//               (OrderKBuilder::recycle), as a simulation step is
//        brute  all k-subsets in one regular triangulation (BM_BruteForceOrderK)
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <utility>

#include "../bench_sites.hpp"
#include "../brute_force_build.hpp"
#include "../../../src/voronoi/k_set_construction.hpp"
#include "hovcov/voronoi/order_k_diagram.hpp"

int main(int argc, char** argv) {
  if (argc < 5) {
    std::fprintf(stderr, "usage: hovcov-icount dt|ok|warm|sim|brute N K REPS [THREADS]\n");
    return 2;
  }
  const char* mode = argv[1];
  const int n = std::atoi(argv[2]), k = std::atoi(argv[3]), reps = std::atoi(argv[4]);
  const int threads = argc > 5 ? std::atoi(argv[5]) : 1;
  const auto sites = hovcov::bench::uniform_sites(n);
  const auto& square = hovcov::bench::unit_square();
  std::vector<CGAL::Epick::Point_2> points;
  for (const auto& p : sites) points.emplace_back(p.x(), p.y());
  const auto brute = std::strcmp(mode, "brute") == 0 ? hovcov::bench::all_k_subsets(sites, k)
                                                     : hovcov::bench::BruteForceInput{};
  hovcov::OrderKBuilder builder({threads});
  const bool warm = std::strcmp(mode, "warm") == 0 || std::strcmp(mode, "sim") == 0;
  if (warm) (void)builder.build(sites, square, k);  // every later build starts from this one's triangulations
  std::optional<hovcov::OrderKDiagram> spare;  // sim: the previous repetition's diagram
  std::size_t out = 0;
  for (int r = 0; r < reps; ++r) {
    if (std::strcmp(mode, "dt") == 0) {
      const CGAL::Delaunay_triangulation_2<CGAL::Epick> dt(points.begin(), points.end());
      out = dt.number_of_faces();
    } else if (std::strcmp(mode, "ok") == 0) {
      out = hovcov::OrderKDiagram(sites, square, k, {threads}).cells().size();
    } else if (std::strcmp(mode, "warm") == 0) {
      out = builder.build(sites, square, k).cells().size();
    } else if (std::strcmp(mode, "sim") == 0) {
      if (spare) builder.recycle(std::move(*spare));
      hovcov::OrderKDiagram d = builder.build(sites, square, k);
      out = d.cells().size();
      spare.emplace(std::move(d));
    } else if (std::strcmp(mode, "brute") == 0) {
      out = hovcov::bench::brute_force_cells(brute, square);
    } else {
      std::fprintf(stderr, "hovcov-icount: unknown mode '%s'\n", mode);
      return 2;
    }
  }
  std::printf("%s n=%d k=%d reps=%d threads=%d: %zu cells/faces\n", mode, n, k, reps, threads, out);
  // Valgrind runs the SSE unit in round-to-nearest whatever the program sets, so interval
  // arithmetic is not conservative under it and a certificate can fail that does not fail
  // natively (from order 3 at 10^4 sites): the level then takes the exact path, and the count is
  // not the native build's. Said here so that the script can refuse the figure.
  // (The "ok" mode's stats come from one more build, in every run, so the counts subtract it.)
  const bool diagram_mode = std::strcmp(mode, "dt") != 0 && std::strcmp(mode, "brute") != 0;
  if (diagram_mode && !warm) (void)builder.build(sites, square, k);
  const auto& stats = builder.last_stats();
  if (reps > 0 && diagram_mode && stats.exact_levels > 0)
    std::printf("exact levels: %d (%s)\n", stats.exact_levels, stats.fallback_reason);
  return 0;
}
