// SPDX-License-Identifier: GPL-3.0-or-later
// Example 03: a cost function of your own, its derivatives derived by the library.
//
// Shows: AutoDiffCost. You write f(d_1..d_k) once, generic in its scalar type; hovcov evaluates
// it with doubles for H and with forward-mode automatic differentiation for df/dd_t, which the
// gradient dH/dp_i needs. Two costs:
//   1. 1/2 sum_t d_t^2 written by hand: H and dH/dp_i must equal the built-in SumSqCost, which
//      hovcov integrates in closed form (polygon moments), not by quadrature.
//   2. A smooth maximum tau log sum_t exp(d_t / tau) (the supermarket cost `max`, softened):
//      max <= f <= max + tau ln k, so H lies between H_max and H_max + tau ln k |Q|; its
//      gradient is checked against finite differences of H.
// Exit status 1 if a check fails.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <hovcov/hovcov.hpp>

int main() {
  using namespace hovcov;
  const ConvexPolygon Q({Vec2(0, 0), Vec2(2, 0), Vec2(2, 1), Vec2(0, 1)});
  const int k = 2;
  const Points agents = {Vec2(0.2, 0.3), Vec2(1.7, 0.2), Vec2(1.0, 0.5), Vec2(0.6, 0.8),
                         Vec2(1.5, 0.8), Vec2(0.3, 0.7)};
  const OrderKDiagram diagram(agents, Q, k);
  const UniformDensity phi;

  // 1. The paper's cost, as a user would write it. The return type must be spelled S.
  const auto half_sum_sq = []<class S>(const Eigen::Matrix<S, Eigen::Dynamic, 1>& d) -> S {
    return 0.5 * d.squaredNorm();
  };
  const AutoDiffCost mine("half_sum_sq", half_sum_sq);
  const coverage::Evaluation by_autodiff = coverage::evaluate(diagram, phi, mine);
  const coverage::Evaluation closed_form = coverage::evaluate(diagram, phi, SumSqCost());
  double gradient_gap = 0.0;
  for (std::size_t i = 0; i < agents.size(); ++i)
    gradient_gap = std::max(gradient_gap, (by_autodiff.gradient[i] - closed_form.gradient[i]).norm());
  std::printf("1/2 sum d^2 by autodiff + %s: H = %.12f\n",
              coverage::to_string(by_autodiff.stats.method), by_autodiff.H);
  std::printf("built-in sum_sq by %s:        H = %.12f\n",
              coverage::to_string(closed_form.stats.method), closed_form.H);
  std::printf("largest |dH/dp_i| difference: %.2e\n\n", gradient_gap);
  const bool same_as_builtin = std::abs(by_autodiff.H - closed_form.H) <= 1e-9 * closed_form.H &&
                               gradient_gap <= 1e-8;

  // 2. A smooth maximum; shifting by the largest d keeps exp from overflowing.
  const double tau = 0.1;
  const auto smooth_max = [tau]<class S>(const Eigen::Matrix<S, Eigen::Dynamic, 1>& d) -> S {
    using std::exp;
    using std::log;
    S m = d[0];
    for (Eigen::Index t = 1; t < d.size(); ++t)
      if (d[t] > m) m = d[t];
    S sum = exp((d[0] - m) / tau);
    for (Eigen::Index t = 1; t < d.size(); ++t) sum += exp((d[t] - m) / tau);
    return m + tau * log(sum);
  };
  const AutoDiffCost soft("smooth_max", smooth_max);
  const coverage::Evaluation e = coverage::evaluate(diagram, phi, soft);
  const double H_max = coverage::evaluate(diagram, phi, MaxCost()).H;
  std::printf("smooth max, tau = %.2f: H = %.10f, H of max = %.10f, bound H_max + tau ln(k)|Q| = %.10f\n",
              tau, e.H, H_max, H_max + tau * std::log(k) * Q.area());
  const bool bounded = H_max < e.H && e.H < H_max + tau * std::log(k) * Q.area();

  const double h = 1e-4;
  double worst = 0.0, scale = 0.0;
  for (std::size_t i = 0; i < agents.size(); ++i) {
    for (int c = 0; c < 2; ++c) {
      Points plus = agents, minus = agents;
      plus[i][c] += h;
      minus[i][c] -= h;
      const double fd = (coverage::evaluate(OrderKDiagram(plus, Q, k), phi, soft).H -
                         coverage::evaluate(OrderKDiagram(minus, Q, k), phi, soft).H) / (2 * h);
      worst = std::max(worst, std::abs(e.gradient[i][c] - fd));
      scale = std::max(scale, std::abs(e.gradient[i][c]));
    }
    std::printf("agent %zu: dH/dp = (%11.8f, %11.8f)\n", i, e.gradient[i].x(), e.gradient[i].y());
  }
  std::printf("largest |dH/dp - finite difference| = %.2e (largest |dH/dp| %.3f)\n", worst, scale);
  const bool gradient_ok = worst <= 1e-5 * scale;

  const bool ok = same_as_builtin && bounded && gradient_ok;
  std::printf("%s\n", ok ? "checks passed" : "CHECK FAILED");
  return ok ? 0 : 1;
}
