// SPDX-License-Identifier: GPL-3.0-or-later
// The fitted P_D and dP_D/dlambda (`BistaticRadarCost::detection`) against Boost.Math over the
// whole lambda range, to the stated bounds: P_D against the noncentral chi-square's survival
// function, dP_D/dlambda against the Marcum identity 1/2 sqrt(v/lambda) e^{-(lambda+v)/2}
// I_1(sqrt(lambda v)) (Boost's Bessel I_1; no difference of two nearly equal numbers). The grid
// is 40 times finer than the fits' check points; beyond the fitted range P_D = 1 exactly.
#include <cmath>
#include <vector>

#include <boost/math/distributions/non_central_chi_squared.hpp>
#include <boost/math/special_functions/bessel.hpp>
#include <boost/math/special_functions/chebyshev.hpp>
#include <gtest/gtest.h>

#include "hovcov/cost/bistatic_radar.hpp"
#include "hovcov/cost/piecewise_chebyshev.hpp"
#include "hovcov/error.hpp"

namespace hovcov {
namespace {

// 1/2 (Q_4 - Q_2) at u = sqrt(lambda) by the Marcum identity, exponent combined so that nothing
// overflows: e^{-(u - sqrt v)^2 / 2} I_1(z) e^{-z}, z = u sqrt(v).
double marcum_dp(double u, double v) {
  const double z = u * std::sqrt(v);
  const double scaled_i1 = boost::math::cyl_bessel_i(1, z) * std::exp(-z);
  return 0.5 * std::sqrt(v) / u * std::exp(-0.5 * (u - std::sqrt(v)) * (u - std::sqrt(v))) * scaled_i1;
}

TEST(RadarChebyshev, WithinStatedBoundOfBoostOverTheWholeRange) {
  for (double pfa : {0.5, 1e-2, 1e-4, 1e-8, 1e-15, 1e-30}) {
    const BistaticRadarCost radar(1e-3, pfa);
    ASSERT_TRUE(radar.fitted()) << "pfa " << pfa;
    const double v = radar.threshold();
    const double top = std::sqrt(v) + config::radar_saturation_gap;
    const auto& fits = radar.fits();
    const int points = static_cast<int>(fits.pieces() * fits.degree() * 4 * 40 / 16);
    double worst_p = 0, worst_dp = 0;
    for (int i = 1; i <= points; ++i) {
      const double u = top * i / points;
      const double lambda = u * u;
      const boost::math::non_central_chi_squared two(2.0, lambda);
      const double q2 = boost::math::cdf(boost::math::complement(two, v));
      const auto pd = radar.detection(lambda);
      worst_p = std::max(worst_p, std::abs(pd.p_d - q2) / q2);
      worst_dp = std::max(worst_dp, std::abs(pd.dp_dlambda - marcum_dp(u, v)) / marcum_dp(u, v));
    }
    EXPECT_LE(worst_p, config::radar_p_bound) << "pfa " << pfa;
    EXPECT_LE(worst_dp, config::radar_dp_bound) << "pfa " << pfa;
    RecordProperty("pfa_" + std::to_string(pfa) + "_worst_p", std::to_string(worst_p));
    // lambda = 0 and beyond the fitted range.
    EXPECT_EQ(radar.detection(0.0).p_d, pfa);
    const double beyond = top * (1 + 1e-9);
    const boost::math::non_central_chi_squared far(2.0, beyond * beyond);
    EXPECT_LT(boost::math::cdf(far, v), 1e-30);  // what saturation neglects
    EXPECT_EQ(radar.detection(beyond * beyond).p_d, 1.0);
    EXPECT_EQ(radar.detection(beyond * beyond).dp_dlambda, 0.0);
    EXPECT_EQ(radar.detection(std::numeric_limits<double>::infinity()).p_d, 1.0);
  }
}

// The fit's own check: a smooth function with known coefficients-free answer.
TEST(RadarChebyshev, PiecewiseChebyshevFitsAndRejects) {
  const PiecewiseChebyshev<2> f(
      [](double x) { return std::array<double, 2>{std::sin(3 * x), std::exp(-x * x)}; }, 5.0, 16,
      {1e-14, 1e-14});
  for (int i = 0; i <= 10007; ++i) {
    const double x = 5.0 * i / 10007;
    EXPECT_NEAR(f(0, x), std::sin(3 * x), 2e-14);
    EXPECT_NEAR(f(1, x), std::exp(-x * x), 2e-14);
  }
  // A kink cannot be fitted to 1e-14: the constructor says so rather than return a worse fit.
  EXPECT_THROW(PiecewiseChebyshev<2>(
                   [](double x) { return std::array<double, 2>{std::abs(x - 1.0 / 3.0), 0.0}; },
                   1.0, 8, {1e-14, 1e-14}),
               InvalidInput);
  EXPECT_THROW(PiecewiseChebyshev<2>([](double) { return std::array<double, 2>{}; }, 0.0, 8, {1, 1}),
               InvalidInput);
}

// The inline Clenshaw sum is Boost.Math's.
TEST(RadarChebyshev, ClenshawEqualsBoost) {
  std::vector<double> c;
  for (int k = 0; k < 16; ++k) c.push_back(std::cos(1.7 * k) / (1 + k));
  for (std::size_t n : {2u, 3u, 16u})
    for (double y = -1; y <= 1; y += 0.125)
      EXPECT_NEAR(PiecewiseChebyshev<2>::clenshaw(c.data(), n, y),
                  boost::math::chebyshev_clenshaw_recurrence(c.data(), n, y), 1e-15);
}

// Below pfa ~ 1e-30 the series' rounding defeats the fit: `detection` falls back to the series
// and stays exact.
TEST(RadarChebyshev, TinyPfaFallsBackToTheSeries) {
  const BistaticRadarCost radar(1.0, 1e-100);
  EXPECT_FALSE(radar.fitted());
  for (double lambda : {0.0, 1.0, 400.0, 1000.0})
    EXPECT_EQ(radar.detection(lambda).p_d, radar.detection_series(lambda).p_d);
}

}  // namespace
}  // namespace hovcov
