// SPDX-License-Identifier: GPL-3.0-or-later
// Control laws, separation term, saturation, projection onto Q, min separation.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "control_test_helpers.hpp"
#include "hovcov/control/controller.hpp"
#include "hovcov/coverage/evaluate.hpp"
#include "hovcov/error.hpp"

namespace hovcov::test {
namespace {

using control::ControllerOptions;
using control::Law;

TEST(Controller, GradientAndCentroidLawsAgreeForSumSq) {
  // sum_sq: dH/dp_i = M_W (p_i - C_W), so -kappa grad = kappa M_W (C_W - p_i).
  const Points p = paper_agents(3, 30);
  const OrderKDiagram d(p, control_unit_square(), 2);
  const auto e = coverage::evaluate(d, uniform_phi(), sum_sq_cost());
  ControllerOptions g{Law::gradient, 2.0, {}, {}}, c{Law::centroid, 2.0, {}, {}};
  const Points vg = control::velocities(g, p, e), vc = control::velocities(c, p, e);
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_LT((vg[i] - e.mass_W[i] * vc[i]).norm(), 1e-14);
    EXPECT_LT((vc[i] - 2.0 * (e.centroid_W[i] - p[i])).norm(), 1e-15);
  }
}

TEST(Controller, SaturationKeepsDirectionAndCapsSpeed) {
  const Vec2 v(3.0, 4.0);
  EXPECT_EQ(control::saturate(v, std::nullopt), v);
  const Vec2 s = control::saturate(v, 0.5);
  EXPECT_NEAR(s.norm(), 0.5, 1e-15);
  EXPECT_NEAR(s.x() / s.y(), 0.75, 1e-15);
  EXPECT_EQ(control::saturate(Vec2(0.1, 0.0), 0.5), Vec2(0.1, 0.0));
}

TEST(Separation, SmoothRepulsionBelowRadius) {
  const control::Separation s{0.1, 2.0};
  // Beyond and at the radius: nothing.
  auto u = control::separation_term({{0.0, 0.0}, {0.1, 0.0}, {0.5, 0.5}}, s);
  for (const auto& ui : u) EXPECT_EQ(ui, Vec2::Zero());
  // d = 0.05: magnitude g (1 - d/r)^2 = 0.5, opposite directions (Newton's third law).
  u = control::separation_term({{0.0, 0.0}, {0.05, 0.0}}, s);
  EXPECT_NEAR(u[0].x(), -0.5, 1e-15);
  EXPECT_NEAR(u[1].x(), 0.5, 1e-15);
  EXPECT_EQ(u[0] + u[1], Vec2::Zero());
  // Coincident: lower index along -x, higher along +x, full strength.
  u = control::separation_term({{0.3, 0.3}, {0.3, 0.3}}, s);
  EXPECT_EQ(u[0], Vec2(-2.0, 0.0));
  EXPECT_EQ(u[1], Vec2(2.0, 0.0));
  // u = -grad Psi, Psi = g r/3 (1 - d/r)^3: central finite differences.
  const Points p{{0.2, 0.2}, {0.24, 0.23}, {0.26, 0.18}};
  auto psi = [&](const Points& q) {
    double total = 0.0;
    for (int i = 0; i < 3; ++i)
      for (int j = i + 1; j < 3; ++j) {
        const double d = (q[i] - q[j]).norm();
        if (d < s.radius) total += s.gain * s.radius / 3.0 * std::pow(1.0 - d / s.radius, 3);
      }
    return total;
  };
  u = control::separation_term(p, s);
  for (int i = 0; i < 3; ++i)
    for (int c = 0; c < 2; ++c) {
      Points a = p, b = p;
      const double h = 1e-6;
      a[i][c] += h;
      b[i][c] -= h;
      EXPECT_NEAR(u[i][c], -(psi(a) - psi(b)) / (2 * h), 1e-8);
    }
}

TEST(Separation, GridMatchesAllPairs) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  // 400 agents: the serial loop; 5000 (above config::control_parallel_min_agents): in chunks.
  for (std::size_t n : {std::size_t{400}, std::size_t{5000}}) {
    Points p(n);
    for (auto& q : p) q = Vec2(U(rng), U(rng));
    p[7] = p[3];  // a coincident pair
    const control::Separation s{n > 1000 ? 0.02 : 0.07, 1.5};
    const Points u = control::separation_term(p, s);
    for (std::size_t i = 0; i < p.size(); ++i) {
      Vec2 ref = Vec2::Zero();
      for (std::size_t j = 0; j < p.size(); ++j) {
        if (j == i) continue;
        const Vec2 d = p[i] - p[j];
        const double r = d.norm();
        if (r >= s.radius) continue;
        if (r == 0.0) ref += Vec2(i < j ? -s.gain : s.gain, 0.0);
        else ref += s.gain * (1 - r / s.radius) * (1 - r / s.radius) / r * d;
      }
      EXPECT_EQ(u[i], ref) << n << " " << i;  // same terms in the same (ascending j) order
    }
  }
}

TEST(Projection, NearestPointOfConvexRegion) {
  const ConvexPolygon sq = control_unit_square();
  EXPECT_EQ(control::project_onto(sq, Vec2(0.3, 0.4)), Vec2(0.3, 0.4));
  EXPECT_EQ(control::project_onto(sq, Vec2(1.5, 0.4)), Vec2(1.0, 0.4));
  EXPECT_EQ(control::project_onto(sq, Vec2(-0.2, -3.0)), Vec2(0.0, 0.0));
  const ConvexPolygon tri(Points{{0, 0}, {2, 0}, {0, 2}});
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> U(-3.0, 4.0);
  for (int it = 0; it < 2000; ++it) {
    const Vec2 q(U(rng), U(rng));
    const Vec2 f = control::project_onto(tri, q);
    ASSERT_TRUE(tri.contains(f)) << q.transpose();
    if (tri.contains(q)) {
      EXPECT_EQ(f, q);
    } else if (q.x() > 0 && q.y() > 0 && q.y() - q.x() < 2 && q.x() - q.y() < 2) {
      // Outside the hypotenuse, within its normal strip: foot on x + y = 2.
      const Vec2 ref = q - (q.x() + q.y() - 2.0) / 2.0 * Vec2(1, 1);
      EXPECT_LT((f - ref).norm(), 1e-14);
    }
  }
}

TEST(MinSeparation, MatchesAllPairs) {
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  for (int n : {2, 3, 10, 500, 5000}) {  // 5000: the parallel reduction
    Points p(n);
    for (auto& q : p) q = Vec2(U(rng), U(rng) * 0.01);  // also a very flat cloud
    double ref = std::numeric_limits<double>::infinity();
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) ref = std::min(ref, (p[i] - p[j]).norm());
    EXPECT_EQ(control::min_separation(p), ref) << n;
  }
  EXPECT_EQ(control::min_separation({{0.5, 0.5}, {0.5, 0.5}, {0.1, 0.1}}), 0.0);
  Points many(5000);
  for (auto& q : many) q = Vec2(U(rng), U(rng));
  many[4321] = many[17];  // coincident, far apart in index: in different chunks
  EXPECT_EQ(control::min_separation(many), 0.0);
}

TEST(Controller, Validation) {
  EXPECT_THROW(control::validate(ControllerOptions{Law::gradient, 0.0, {}, {}}), InvalidInput);
  EXPECT_THROW(control::validate(ControllerOptions{Law::gradient, 1.0, -1.0, {}}), InvalidInput);
  EXPECT_THROW(control::validate(ControllerOptions{Law::gradient, 1.0, {}, control::Separation{0.0, 1.0}}),
               InvalidInput);
  EXPECT_NO_THROW(control::validate(ControllerOptions{Law::centroid, 1.0, 0.5, control::Separation{}}));
}

}  // namespace
}  // namespace hovcov::test
