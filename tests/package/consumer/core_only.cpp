// SPDX-License-Identifier: GPL-3.0-or-later
// Links hovcov::core only: a diagram, a custom density and an automatically differentiated cost.
// Checks values that follow from geometry alone. Exit status 1 if one is off.
#include <cmath>
#include <cstdio>

#include <hovcov/hovcov.hpp>

int main() {
  using namespace hovcov;
  // Four agents at the corners of a centred square in [-1, 1]^2: by symmetry each order-1 cell
  // is a quadrant of area 1 whose centroid is (+-0.5, +-0.5).
  const ConvexPolygon Q({Vec2(-1, -1), Vec2(1, -1), Vec2(1, 1), Vec2(-1, 1)});
  const Points agents = {Vec2(-0.5, -0.5), Vec2(0.5, -0.5), Vec2(0.5, 0.5), Vec2(-0.5, 0.5)};
  const OrderKDiagram diagram(agents, Q, 1);
  bool ok = diagram.is_valid() && diagram.cells().size() == 4;
  for (const OrderKCell& cell : diagram.cells())
    ok = ok && std::abs(cell.area - 1.0) < 1e-14 &&
         (cell.centroid - agents[static_cast<std::size_t>(cell.sites[0])]).norm() < 1e-14;

  // Agents at the centroids of their cells: H = 4 * integral over a unit square of
  // 1/2 |q - centre|^2 = 4 * 1/12 = 1/3, and the gradient vanishes.
  const auto phi = make_function_density([](const Vec2&) { return 1.0; });
  const auto half_sq = []<class S>(const Eigen::Matrix<S, Eigen::Dynamic, 1>& d) -> S {
    return 0.5 * d.squaredNorm();
  };
  const coverage::Evaluation e = coverage::evaluate(diagram, phi, AutoDiffCost("half_sq", half_sq));
  ok = ok && std::abs(e.H - 1.0 / 3.0) < 1e-9;
  for (const Vec2& g : e.gradient) ok = ok && g.norm() < 1e-9;

  // Bad input is reported, not crashed on.
  try {
    OrderKDiagram(agents, Q, 4);
    ok = false;
  } catch (const InvalidInput&) {
  }
  std::printf("core_only: H = %.12f (1/3 expected), %s\n", e.H, ok ? "ok" : "FAILED");
  return ok ? 0 : 1;
}
