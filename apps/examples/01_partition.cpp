// SPDX-License-Identifier: GPL-3.0-or-later
// Example 01: the order-2 Voronoi partition of 12 random agents in the unit square, as text.
//
// Shows: ConvexPolygon (the region Q), OrderKDiagram (cells V(T), their areas and centroids,
// P_i, |W_i|, the neighbour sets N_i). It then checks what defines an order-k cell: the k
// agents nearest to any point of V(T) are T, tested at every cell's centroid by brute force.
// Exit status 1 if a check fails.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <random>
#include <vector>

#include <hovcov/hovcov.hpp>

int main() {
  using namespace hovcov;
  const ConvexPolygon Q({Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)});
  const int n = 12, k = 2;

  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Points agents(n);
  for (Vec2& p : agents) p = Vec2(u(rng), u(rng));

  const OrderKDiagram diagram(agents, Q, k);

  std::printf("order-%d partition of %d agents: %zu cells\n", k, n, diagram.cells().size());
  std::printf("%-8s %-10s %-21s %s\n", "T", "area", "centroid", "corners");
  double area_sum = 0.0;
  for (const OrderKCell& cell : diagram.cells()) {
    std::printf("{%2d,%2d}  %.8f (%.6f, %.6f) %zu\n", cell.sites[0], cell.sites[1], cell.area,
                cell.centroid.x(), cell.centroid.y(), cell.polygon.size());
    area_sum += cell.area;
  }
  std::printf("\n%-6s %-10s %s\n", "agent", "|W_i|", "neighbours N_i");
  double w_sum = 0.0;
  for (int i = 0; i < n; ++i) {
    std::printf("%-6d %.8f ", i, diagram.area_W(i));
    for (int j : diagram.neighbors(i)) std::printf(" %d", j);
    std::printf("\n");
    w_sum += diagram.area_W(i);
  }

  // The checks: the cells tile Q, every point of Q lies in k of the W_i, and each cell's
  // centroid has exactly T as its k nearest agents.
  bool ok = diagram.is_valid();
  ok = ok && std::abs(area_sum - Q.area()) <= 1e-12 * Q.area();
  ok = ok && std::abs(w_sum - k * Q.area()) <= 1e-12 * Q.area();
  for (const OrderKCell& cell : diagram.cells()) {
    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int a, int b) {
      return (agents[a] - cell.centroid).squaredNorm() < (agents[b] - cell.centroid).squaredNorm();
    });
    std::vector<int> nearest(order.begin(), order.begin() + k);
    std::sort(nearest.begin(), nearest.end());
    ok = ok && nearest == cell.sites;
  }
  std::printf("\nsum of cell areas %.15f (|Q| = %.15f), sum of |W_i| %.15f (k|Q|)\n", area_sum,
              Q.area(), w_sum);
  std::printf("%s\n", ok ? "checks passed" : "CHECK FAILED");
  return ok ? 0 : 1;
}
