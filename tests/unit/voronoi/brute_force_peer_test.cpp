// SPDX-License-Identifier: GPL-3.0-or-later
// The benchmarks' all-subsets peer (tests/bench/brute_force_build.hpp) computes the same diagram
// as the k-set construction: the same number of cells, so that BM_BruteForcePaired compares
// like with like.
#include <gtest/gtest.h>

#include "../../bench/brute_force_build.hpp"
#include "hovcov/voronoi/order_k_diagram.hpp"

namespace hovcov {
namespace {

TEST(BruteForcePeer, SameNumberOfCellsAsTheConstruction) {
  for (int n : {12, 30, 60})
    for (int k : {1, 2, 3}) {
      const Points sites = bench::uniform_sites(n);
      const OrderKDiagram diagram(sites, bench::unit_square(), k);
      EXPECT_EQ(bench::brute_force_cells(bench::all_k_subsets(sites, k), bench::unit_square()), diagram.cells().size())
          << "n = " << n << ", k = " << k;
    }
}

}  // namespace
}  // namespace hovcov
