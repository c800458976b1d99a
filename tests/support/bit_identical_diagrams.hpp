// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Test helper: two order-k diagrams are the same bits (cells in order with the same T, the same
// corner, area and centroid doubles, the same adjacency, P_i and N_i). For the tests that a
// warm-started, multithreaded or decentralised build is exactly the fresh serial one.
#include <gtest/gtest.h>

#include <cstring>

#include "hovcov/voronoi/order_k_diagram.hpp"

namespace hovcov::test {

inline bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

inline ::testing::AssertionResult bit_identical(const OrderKDiagram& a, const OrderKDiagram& b) {
  if (a.cells().size() != b.cells().size()) return ::testing::AssertionFailure() << "cell counts differ";
  for (std::size_t c = 0; c < a.cells().size(); ++c) {
    const OrderKCell &x = a.cells()[c], &y = b.cells()[c];
    if (x.sites != y.sites) return ::testing::AssertionFailure() << "cell " << c << ": T differs";
    if (x.polygon.size() != y.polygon.size()) return ::testing::AssertionFailure() << "cell " << c << ": corners";
    for (std::size_t i = 0; i < x.polygon.size(); ++i)
      if (!same_bits(x.polygon[i].x(), y.polygon[i].x()) || !same_bits(x.polygon[i].y(), y.polygon[i].y()))
        return ::testing::AssertionFailure() << "cell " << c << ": corner " << i << " differs";
    if (!same_bits(x.area, y.area) || !same_bits(x.centroid.x(), y.centroid.x()) ||
        !same_bits(x.centroid.y(), y.centroid.y()))
      return ::testing::AssertionFailure() << "cell " << c << ": area or centroid differs";
  }
  if (a.adjacency() != b.adjacency()) return ::testing::AssertionFailure() << "adjacency differs";
  for (int i = 0; i < a.num_sites(); ++i)
    if (a.cells_of(i) != b.cells_of(i) || a.neighbors(i) != b.neighbors(i))
      return ::testing::AssertionFailure() << "P_i or N_i differs for agent " << i;
  return ::testing::AssertionSuccess();
}

}  // namespace hovcov::test
