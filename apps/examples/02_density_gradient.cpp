// SPDX-License-Identifier: GPL-3.0-or-later
// Example 02: the coverage cost H and its gradient dH/dp_i under a density of your own.
//
// Shows: a density from a lambda (make_function_density), coverage::evaluate (H, dH/dp_i, the
// masses M_{W_i} and centroids C_{W_i}). It checks the gradient against central finite
// differences of H, and sum_i M_{W_i} against k times the integral of phi over Q, which for
// this density has a closed form (erf). Exit status 1 if a check fails.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include <hovcov/hovcov.hpp>

int main() {
  using namespace hovcov;
  const ConvexPolygon Q({Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)});
  const int k = 2;
  const Points agents = {Vec2(0.12, 0.20), Vec2(0.85, 0.15), Vec2(0.50, 0.55), Vec2(0.30, 0.80),
                         Vec2(0.75, 0.70), Vec2(0.55, 0.25), Vec2(0.90, 0.90), Vec2(0.15, 0.55)};

  // phi(q) = 1 + a exp(-|q - c|^2 / s): a hot spot at c on a uniform background.
  const Vec2 c(0.6, 0.4);
  const double a = 4.0, s = 0.05;
  const auto phi = make_function_density(
      [=](const Vec2& q) { return 1.0 + a * std::exp(-(q - c).squaredNorm() / s); });
  const SumSqCost f;  // f = 1/2 sum_t |q - p_t|^2

  const auto H_at = [&](const Points& p) {
    return coverage::evaluate(OrderKDiagram(p, Q, k), phi, f).H;
  };
  const coverage::Evaluation e = coverage::evaluate(OrderKDiagram(agents, Q, k), phi, f);
  std::printf("H = %.12f  (quadrature: %s, estimated error %.1e)\n", e.H,
              coverage::to_string(e.stats.method), e.error.H);

  // Central differences of H, step h: truncation ~h^2, quadrature noise ~rel_tol H / h.
  const double h = 1e-4;
  double worst = 0.0, scale = 0.0, mass_sum = 0.0;
  std::printf("%-6s %-30s %-30s %s\n", "agent", "dH/dp_i", "finite difference", "M_W_i");
  for (std::size_t i = 0; i < agents.size(); ++i) {
    Vec2 fd;
    for (int d = 0; d < 2; ++d) {
      Points plus = agents, minus = agents;
      plus[i][d] += h;
      minus[i][d] -= h;
      fd[d] = (H_at(plus) - H_at(minus)) / (2 * h);
    }
    std::printf("%-6zu (%12.8f, %12.8f)  (%12.8f, %12.8f)  %.8f\n", i, e.gradient[i].x(),
                e.gradient[i].y(), fd.x(), fd.y(), e.mass_W[i]);
    worst = std::max(worst, (e.gradient[i] - fd).cwiseAbs().maxCoeff());
    scale = std::max(scale, e.gradient[i].cwiseAbs().maxCoeff());
    mass_sum += e.mass_W[i];
  }

  // Integral of phi over the unit square: 1 + a (sqrt(pi s)/2)^2 prod_x,y (erf((1-c)/sqrt s) + erf(c/sqrt s)).
  const double r = std::sqrt(s);
  const double one_d_x = std::erf((1 - c.x()) / r) + std::erf(c.x() / r);
  const double one_d_y = std::erf((1 - c.y()) / r) + std::erf(c.y() / r);
  const double phi_integral = 1.0 + a * (std::numbers::pi * s / 4) * one_d_x * one_d_y;

  const bool gradient_ok = worst <= 1e-5 * scale;
  const bool mass_ok = std::abs(mass_sum - k * phi_integral) <= 1e-9 * k * phi_integral;
  std::printf("\nlargest |dH/dp - finite difference| = %.2e (largest |dH/dp| %.3f)\n", worst, scale);
  std::printf("sum of M_W_i = %.12f, k * integral of phi over Q = %.12f\n", mass_sum,
              k * phi_integral);
  std::printf("%s\n", gradient_ok && mass_ok ? "checks passed" : "CHECK FAILED");
  return gradient_ok && mass_ok ? 0 : 1;
}
