#include "hovcov/cost/bistatic_radar.hpp"

#include <cmath>
#include <limits>

#include <boost/math/distributions/non_central_chi_squared.hpp>

#include "hovcov/error.hpp"

namespace hovcov {
namespace {

// Errors become NaN/errno instead of exceptions; the saturation limits keep lambda where
// Boost's series converge, and a NaN would show in the tests. Keep Boost's default
// promotion to long double: with promote_double<false> and -frounding-math (which CGAL adds to
// hovcov_core) Boost 1.74's noncentral chi-square returns garbage (e.g. 6e19 for a probability).
using Policy = boost::math::policies::policy<
    boost::math::policies::domain_error<boost::math::policies::errno_on_error>,
    boost::math::policies::overflow_error<boost::math::policies::errno_on_error>,
    boost::math::policies::evaluation_error<boost::math::policies::errno_on_error>>;
using NonCentralChi2 = boost::math::non_central_chi_squared_distribution<double, Policy>;

// lambda = K / (d1 d2)^2; the product of two finite distances is never NaN (at worst 0 or inf).
double lambda_of(double K, double d1, double d2) {
  const double prod = d1 * d2;
  return K / (prod * prod);
}

}  // namespace

BistaticRadarCost::BistaticRadarCost(double K, double pfa) : K_(K), pfa_(pfa) {
  if (!std::isfinite(K) || !(K > 0))
    throw InvalidInput("cost 'bistatic_radar': K = " + std::to_string(K) + " must be finite and > 0");
  if (!(pfa > 0 && pfa < 1))
    throw InvalidInput("cost 'bistatic_radar': pfa = " + std::to_string(pfa) +
                       " must lie strictly between 0 and 1");
  threshold_ = -2.0 * std::log(pfa);
}

void BistaticRadarCost::check_order(int k) const {
  if (k != 2)
    throw InvalidInput("cost 'bistatic_radar' needs order k = 2, got k = " + std::to_string(k));
}

DetectionProbability BistaticRadarCost::detection(double lambda) const {
  const double x = threshold_;
  if (std::isnan(lambda)) return {lambda, lambda};
  if (!(lambda < std::numeric_limits<double>::infinity()) ||
      std::sqrt(lambda) - std::sqrt(x) > config::radar_saturation_gap)
    return {1.0, 0.0};
  if (lambda == 0) return {pfa_, 0.25 * x * pfa_};  // central: Q_4 - Q_2 = x/2 e^{-x/2}
  const NonCentralChi2 two(2.0, lambda), four(4.0, lambda);
  const double q2 = boost::math::cdf(boost::math::complement(two, x));
  if (q2 < 0.5) {
    const double q4 = boost::math::cdf(boost::math::complement(four, x));
    return {q2, std::max(0.0, 0.5 * (q4 - q2))};
  }
  const double f2 = boost::math::cdf(two, x), f4 = boost::math::cdf(four, x);
  return {q2, std::max(0.0, 0.5 * (f2 - f4))};
}

double BistaticRadarCost::value(std::span<const double> d) const {
  return -detection(lambda_of(K_, d[0], d[1])).p_d;
}

double BistaticRadarCost::value_and_gradient(std::span<const double> d,
                                             std::span<double> df_dd) const {
  const double lambda = lambda_of(K_, d[0], d[1]);
  const DetectionProbability pd = detection(lambda);
  for (std::size_t t = 0; t < 2; ++t) {
    if (pd.dp_dlambda == 0) {
      df_dd[t] = 0.0;
      continue;
    }
    // df/dd_t = (2 lambda / d_t) dP_D/dlambda.
    const double g = 2.0 * pd.dp_dlambda * (lambda / d[t]);
    df_dd[t] = std::isfinite(g) ? g : std::numeric_limits<double>::max();
  }
  return -pd.p_d;
}

}  // namespace hovcov
