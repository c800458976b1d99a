// SPDX-License-Identifier: GPL-3.0-or-later
// Every cost's df/dd_t against central finite differences at random distances, plus the
// concept's symmetry and monotonicity, and the special points of each cost.
#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "hovcov/cost/autodiff_cost.hpp"
#include "hovcov/cost/bistatic_radar.hpp"
#include "hovcov/cost/make_cost.hpp"
#include "hovcov/cost/max.hpp"
#include "hovcov/cost/pnorm.hpp"
#include "hovcov/cost/sum.hpp"
#include "hovcov/cost/sum_sq.hpp"
#include "hovcov/error.hpp"

namespace hovcov {
namespace {

// Central difference of f in d_t with step h = 1e-6 * max(1, d_t): truncation O(h^2 f''')
// plus rounding O(eps |f| / h); the tolerance below covers both for these smooth costs.
std::vector<double> central_difference(const CostFunction& f, std::vector<double> d) {
  std::vector<double> g(d.size());
  for (std::size_t t = 0; t < d.size(); ++t) {
    const double x = d[t], h = 1e-6 * std::max(1.0, x);
    d[t] = x + h;
    const double fp = f.value(d);
    d[t] = x - h;
    const double fm = f.value(d);
    d[t] = x;
    g[t] = (fp - fm) / (2 * h);
  }
  return g;
}

void expect_gradient_matches(const CostFunction& f, int k, std::uint32_t seed, double lo, double hi,
                             double tol) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(lo, hi);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<double> d(static_cast<std::size_t>(k));
    for (auto& x : d) x = U(rng);
    std::vector<double> g(d.size());
    const double v = f.value_and_gradient(d, g);
    EXPECT_DOUBLE_EQ(v, f.value(d));
    const auto fd = central_difference(f, d);
    for (std::size_t t = 0; t < d.size(); ++t) {
      EXPECT_NEAR(g[t], fd[t], tol * std::max(1.0, std::abs(fd[t])))
          << f.name() << " k=" << k << " trial " << trial << " t=" << t << " d_t=" << d[t];
      EXPECT_GE(g[t], 0.0) << f.name() << ": must be non-decreasing";
    }
  }
}

TEST(CostDerivative, NamedCostsMatchFiniteDifferences) {
  const SumSqCost sum_sq;
  const SumCost sum;
  const PNormCost p1(1.0), p2(2.0), p35(3.5), p10(10.0);
  const MaxCost max;  // random distances have no ties: smooth there
  for (int k = 1; k <= 4; ++k)
    for (const CostFunction* f : std::initializer_list<const CostFunction*>{&sum_sq, &sum, &p1, &p2, &p35, &p10, &max})
      expect_gradient_matches(*f, k, 17u + static_cast<std::uint32_t>(k), 0.01, 3.0, 1e-6);
}

TEST(CostDerivative, RadarMatchesFiniteDifferences) {
  // lambda = K/(d1 d2)^2 between ~0.05 and ~1e4: the whole transition from pfa to 1.
  for (double pfa : {1e-2, 1e-4, 1e-8}) {
    const BistaticRadarCost radar(1.0, pfa);
    expect_gradient_matches(radar, 2, 5u, 0.1, 2.0, 1e-6);
  }
}

TEST(CostDerivative, Symmetry) {
  const std::vector<std::shared_ptr<CostFunction>> costs{
      std::make_shared<SumSqCost>(), std::make_shared<SumCost>(), std::make_shared<PNormCost>(2.5),
      std::make_shared<MaxCost>(), std::make_shared<BistaticRadarCost>(0.3, 1e-3)};
  for (const auto& f : costs) {
    std::vector<double> a{0.3, 0.9}, b{0.9, 0.3}, ga(2), gb(2);
    EXPECT_DOUBLE_EQ(f->value_and_gradient(a, ga), f->value_and_gradient(b, gb)) << f->name();
    EXPECT_DOUBLE_EQ(ga[0], gb[1]) << f->name();
    EXPECT_DOUBLE_EQ(ga[1], gb[0]) << f->name();
  }
}

TEST(SumSq, ValueAndClosedFormHook) {
  const SumSqCost f;
  std::vector<double> d{1.0, 2.0, 3.0}, g(3);
  EXPECT_DOUBLE_EQ(f.value_and_gradient(d, g), 7.0);
  EXPECT_EQ(g, d);
  EXPECT_TRUE(f.is_sum_sq());
  EXPECT_FALSE(SumCost().is_sum_sq());
}

TEST(PNorm, SpecialPoints) {
  EXPECT_THROW(PNormCost(0.5), InvalidInput);
  EXPECT_THROW(PNormCost(std::nan("")), InvalidInput);
  EXPECT_THROW(PNormCost{std::numeric_limits<double>::infinity()}, InvalidInput);  // braces: not a declaration
  // p = 2 is the Euclidean norm; p = 1 the sum.
  EXPECT_DOUBLE_EQ(PNormCost(2).value(std::vector<double>{3, 4}), 5.0);
  EXPECT_DOUBLE_EQ(PNormCost(1).value(std::vector<double>{3, 4, 1}), 8.0);
  // All zero: f = 0, partials k^(-(p-1)/p), finite.
  for (double p : {1.0, 2.0, 7.0}) {
    std::vector<double> d(3, 0.0), g(3);
    EXPECT_EQ(PNormCost(p).value_and_gradient(d, g), 0.0);
    for (double x : g) EXPECT_DOUBLE_EQ(x, std::pow(3.0, -(p - 1) / p)) << "p " << p;
  }
  // One distance zero: its partial is 0 for p > 1, 1 for p = 1.
  std::vector<double> d{0.0, 2.0}, g(2);
  PNormCost(3).value_and_gradient(d, g);
  EXPECT_EQ(g[0], 0.0);
  EXPECT_DOUBLE_EQ(g[1], 1.0);
  PNormCost(1).value_and_gradient(d, g);
  EXPECT_DOUBLE_EQ(g[0], 1.0);
  // Large p, large d: no overflow; close to the max.
  const double big = PNormCost(200).value(std::vector<double>{1e200, 5e199});
  EXPECT_TRUE(std::isfinite(big));
  EXPECT_NEAR(big / 1e200, 1.0, 1e-10);
}

TEST(Max, TiesSplitTheDerivative) {
  const MaxCost f;
  std::vector<double> d{1.0, 3.0, 3.0, 2.0}, g(4);
  EXPECT_EQ(f.value_and_gradient(d, g), 3.0);
  EXPECT_EQ(g, (std::vector<double>{0.0, 0.5, 0.5, 0.0}));
  // The split equals the central difference at the tie: (max(3+h,3) - max(3-h,3)) / 2h = 1/2.
  EXPECT_NEAR(central_difference(f, d)[1], 0.5, 1e-9);
  std::vector<double> one{0.0}, g1(1);
  f.value_and_gradient(one, g1);
  EXPECT_EQ(g1[0], 1.0);
}

TEST(MakeCost, NamesAndErrors) {
  EXPECT_EQ(make_cost({"sum_sq", {}, {}, {}})->name(), "sum_sq");
  EXPECT_EQ(make_cost({"sum", {}, {}, {}})->name(), "sum");
  EXPECT_EQ(make_cost({"max", {}, {}, {}})->name(), "max");
  EXPECT_EQ(make_cost({"pnorm", 3.0, {}, {}})->name(), "pnorm");
  EXPECT_EQ(make_cost({"bistatic_radar", {}, 1e-3, 1e-4})->name(), "bistatic_radar");
  EXPECT_THROW(make_cost({"pnorm", {}, {}, {}}), InvalidInput);
  EXPECT_THROW(make_cost({"bistatic_radar", {}, 1e-3, {}}), InvalidInput);
  try {
    make_cost({"sqsum", {}, {}, {}});
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("sqsum"), std::string::npos);
  }
  EXPECT_NO_THROW(make_cost({"sum", {}, {}, {}})->check_order(3));
  EXPECT_THROW(make_cost({"sum", {}, {}, {}})->check_order(0), InvalidInput);
}

}  // namespace
}  // namespace hovcov
