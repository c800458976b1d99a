// SPDX-License-Identifier: GPL-3.0-or-later
// Writes the partition JSON of a fixed set of layouts (random, grids, circles, collinear,
// coincident, corner and outside sites, on four regions, k = 1..5; and split and whole builds of
// several thousand sites) into one file each, named after the layout, for `sha256sum -c`
// against tests/regression/partitions.sha256: the values were recorded before the order-k core
// was restructured (the digests were taken again when the JSON writer moved to std::to_chars,
// after checking that every number parses to the same double, and again when edges were named
// independently of the heap (canonical_edges.hpp: 5 files changed, the same cells and
// adjacency, corners within 2e-12), so a change of the construction's bits fails this test.
// Usage: write_partitions OUT_DIR
#include <cstdio>
#include <fstream>
#include <string>

#include "hovcov/io/partition_json.hpp"
#include "hovcov/voronoi/order_k_diagram.hpp"
#include "support/configurations.hpp"

namespace {

using namespace hovcov;

void write(const std::string& dir, const std::string& name, const Points& sites, const Points& region, int k) {
  const OrderKDiagram diagram(sites, ConvexPolygon(region), k);
  std::ofstream out(dir + "/" + name + ".json", std::ios::binary);
  out << io::partition_json(diagram);
  if (!out) throw std::runtime_error("cannot write " + name);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: write_partitions OUT_DIR\n");
    return 2;
  }
  const std::string dir = argv[1];
  int files = 0;
  for (const test::RegionKind kind : test::all_region_kinds()) {
    const Points region = test::region_outline(kind);
    const std::string r = test::to_string(kind);
    std::vector<test::Layout> layouts = test::degenerate_layouts(region, 7);
    layouts.push_back({"random60", test::random_sites_in(region, 60, 11)});
    for (const test::Layout& layout : layouts) {
      const int n = static_cast<int>(layout.sites.size());
      for (int k = 1; k <= 5 && k < n; ++k) {
        std::string name = r + "." + layout.name + ".k" + std::to_string(k);
        for (char& c : name)
          if (c == '+' || c == ' ' || c == '/') c = '_';
        write(dir, name, layout.sites, region, k);
        ++files;
      }
    }
  }
  // Large builds: split into two parts (square, hexagon) and whole (triangle: no chord with
  // exact ends; sliver: too narrow).
  const std::pair<test::RegionKind, int> large[] = {
      {test::RegionKind::square, 1}, {test::RegionKind::square, 2}, {test::RegionKind::square, 3},
      {test::RegionKind::hexagon, 2}, {test::RegionKind::triangle, 2}, {test::RegionKind::sliver, 2}};
  for (const auto& [kind, k] : large) {
    const Points region = test::region_outline(kind);
    write(dir, test::to_string(kind) + ".random5000.k" + std::to_string(k), test::random_sites_in(region, 5000, 5),
          region, k);
    ++files;
  }
  std::printf("write_partitions: %d files in %s\n", files, dir.c_str());
  return 0;
}
