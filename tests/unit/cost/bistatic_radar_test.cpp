// SPDX-License-Identifier: GPL-3.0-or-later
// Bistatic radar: P_D against a numerical integral of the paper's Bessel form, dP_D/dlambda
// against the Marcum-Q identity, and the saturated limits near an agent.
#include "hovcov/cost/bistatic_radar.hpp"

#include <cmath>
#include <limits>

#include <boost/math/distributions/non_central_chi_squared.hpp>
#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <boost/math/special_functions/bessel.hpp>
#include <gtest/gtest.h>

#include "hovcov/error.hpp"

namespace hovcov {
namespace {

// The paper's P = integral over theta > v_t of 1/2 I0(sqrt(lambda theta)) exp(-(theta + lambda)/2).
// In sqrt(theta) the mass sits within ~1 of sqrt(lambda); beyond (sqrt(lambda)+sqrt(v_t)+14)^2 the
// tail is below e^-90, so the finite interval loses nothing at double precision.
double bessel_form(double lambda, double v) {
  const double top = std::pow(std::sqrt(lambda) + std::sqrt(v) + 14.0, 2);
  auto g = [&](double th) {
    return 0.5 * boost::math::cyl_bessel_i(0, std::sqrt(lambda * th)) * std::exp(-(th + lambda) / 2);
  };
  double err = 0;
  return boost::math::quadrature::gauss_kronrod<double, 61>::integrate(g, v, top, 20, 1e-14, &err);
}

TEST(BistaticRadar, MatchesPaperBesselIntegral) {
  for (double pfa : {1e-2, 1e-4, 1e-6}) {
    const BistaticRadarCost radar(1.0, pfa);
    const double v = -2 * std::log(pfa);
    EXPECT_NEAR(radar.threshold(), v, 1e-14 * v);
    for (double lambda : {0.3, 2.0, 10.0, 35.0, 90.0}) {
      const double expected = bessel_form(lambda, v);
      const auto pd = radar.detection(lambda);
      EXPECT_NEAR(pd.p_d, expected, 1e-10 * std::max(expected, 1e-3)) << "pfa " << pfa << " lambda " << lambda;
      // Through the cost: d1 d2 = sqrt(K / lambda).
      const double d = std::pow(1.0 / lambda, 0.25);
      EXPECT_NEAR(-radar.value(std::vector<double>{d, d}), expected, 1e-10);
    }
    // lambda -> 0: P_D -> pfa.
    EXPECT_NEAR(radar.detection(0.0).p_d, pfa, 1e-15);
    EXPECT_NEAR(radar.detection(1e-12).p_d, pfa, 1e-10 * pfa);
  }
}

// A second, independent reference: Boost.Math's noncentral chi-square (long double inside),
// over false-alarm rates from 0.5 down to 1e-30 and lambda from 1e-9 up to the saturation gap.
TEST(BistaticRadar, MatchesBoostNoncentralChiSquare) {
  for (double pfa : {0.5, 1e-3, 1e-8, 1e-15, 1e-30}) {
    const BistaticRadarCost radar(1.0, pfa);
    const double v = radar.threshold();
    const double top = std::pow(std::sqrt(v) + config::radar_saturation_gap, 2);
    for (double lambda = 1e-9; lambda < top; lambda *= 1.7) {
      const boost::math::non_central_chi_squared two(2.0, lambda), four(4.0, lambda);
      const double q2 = boost::math::cdf(boost::math::complement(two, v));
      const double q4 = boost::math::cdf(boost::math::complement(four, v));
      // Q_4 - Q_2 from the cdfs where Q_2 > 1/2, which avoids cancelling numbers near 1.
      const double dq = q2 < 0.5 ? q4 - q2 : boost::math::cdf(two, v) - boost::math::cdf(four, v);
      const auto pd = radar.detection(lambda);
      EXPECT_NEAR(pd.p_d, q2, 1e-12 * q2 + 1e-15) << "pfa " << pfa << " lambda " << lambda;
      EXPECT_NEAR(pd.dp_dlambda, 0.5 * dq, 1e-9 * 0.5 * dq + 1e-16) << "pfa " << pfa << " lambda " << lambda;
    }
  }
}

TEST(BistaticRadar, DerivativeMatchesMarcumIdentity) {
  // Q_4 - Q_2 = sqrt(v/lambda) exp(-(lambda + v)/2) I_1(sqrt(lambda v)) (Marcum Q_{M+1} - Q_M).
  const BistaticRadarCost radar(1.0, 1e-4);
  const double v = radar.threshold();
  for (double lambda : {0.5, 3.0, 18.0, 40.0, 150.0, 250.0}) {
    const double expected = 0.5 * std::sqrt(v / lambda) *
                            std::exp(-(lambda + v) / 2 + std::sqrt(lambda * v)) *
                            boost::math::cyl_bessel_i(1, std::sqrt(lambda * v)) *
                            std::exp(-std::sqrt(lambda * v));
    const double got = radar.detection(lambda).dp_dlambda;
    EXPECT_NEAR(got, expected, 1e-9 * expected + 1e-300) << "lambda " << lambda;
  }
  // Beyond the saturation gap the neglected derivative is below 1e-30.
  const double lambda = std::pow(std::sqrt(v) + config::radar_saturation_gap + 0.01, 2);
  EXPECT_EQ(radar.detection(lambda).dp_dlambda, 0.0);
  EXPECT_EQ(radar.detection(lambda).p_d, 1.0);
  EXPECT_LT(0.5 * std::sqrt(v / lambda) * std::exp(-(lambda + v) / 2 + std::sqrt(lambda * v)) *
                boost::math::cyl_bessel_i(1, std::sqrt(lambda * v)) * std::exp(-std::sqrt(lambda * v)),
            1e-30);
}

TEST(BistaticRadar, SaturatesNearAnAgentWithoutNaN) {
  const BistaticRadarCost radar(1e-3, 1e-4);
  const double tiny = std::numeric_limits<double>::denorm_min();
  for (auto d : {std::vector<double>{0.0, 0.3}, std::vector<double>{0.0, 0.0},
                 std::vector<double>{1e-300, 0.5}, std::vector<double>{1e-9, 2e-9},
                 std::vector<double>{1e-9, 1e-9 + 1e-18}, std::vector<double>{1e-200, 1e-200},
                 std::vector<double>{tiny, 1.0}, std::vector<double>{0.0, 1e300}}) {
    std::vector<double> g(2);
    const double f = radar.value_and_gradient(d, g);
    EXPECT_EQ(f, -1.0) << d[0] << " " << d[1];
    EXPECT_EQ(g[0], 0.0);
    EXPECT_EQ(g[1], 0.0);
  }
  // Far away (d1^2 d2^2 overflows): P_D = pfa, partials 0.
  std::vector<double> far{1e160, 1e160}, g(2);
  EXPECT_NEAR(radar.value_and_gradient(far, g), -1e-4, 1e-19);
  EXPECT_EQ(g[0], 0.0);
  // Just inside the saturation gap the partials are finite and tiny, not NaN.
  const double lambda = std::pow(std::sqrt(radar.threshold()) + config::radar_saturation_gap - 1e-3, 2);
  const double d = std::pow(1e-3 / lambda, 0.25);
  std::vector<double> near{d, d};
  const double f = radar.value_and_gradient(near, g);
  EXPECT_EQ(f, -1.0);
  EXPECT_TRUE(std::isfinite(g[0]));
  EXPECT_GE(g[0], 0.0);
  EXPECT_LT(g[0], 2 * lambda / d * 1e-30);  // (2 lambda / d) dP/dlambda, dP/dlambda < e^-72
}

TEST(BistaticRadar, MonotoneInDistance) {
  const BistaticRadarCost radar(0.05, 1e-3);
  double previous = -2;
  for (double d = 0.0; d < 3.0; d += 0.01) {
    const double f = radar.value(std::vector<double>{d, 0.7});
    EXPECT_GE(f, previous) << "d " << d;
    previous = f;
  }
}

TEST(BistaticRadar, BadParametersThrow) {
  EXPECT_THROW(BistaticRadarCost(0.0, 1e-3), InvalidInput);
  EXPECT_THROW(BistaticRadarCost(-1.0, 1e-3), InvalidInput);
  EXPECT_THROW(BistaticRadarCost(std::numeric_limits<double>::infinity(), 1e-3), InvalidInput);
  EXPECT_THROW(BistaticRadarCost(1.0, 0.0), InvalidInput);
  EXPECT_THROW(BistaticRadarCost(1.0, 1.0), InvalidInput);
  EXPECT_THROW(BistaticRadarCost(1.0, std::nan("")), InvalidInput);
  const BistaticRadarCost radar(1.0, 0.5);
  EXPECT_THROW(radar.check_order(1), InvalidInput);
  EXPECT_THROW(radar.check_order(3), InvalidInput);
  EXPECT_NO_THROW(radar.check_order(2));
}

}  // namespace
}  // namespace hovcov
