// SPDX-License-Identifier: GPL-3.0-or-later
// BM_RadarDetection: the bistatic radar's P_D and dP_D/dlambda per call (hovcov's Poisson
// mixture) beside BM_RadarDetectionBoost, the same two numbers from Boost.Math's noncentral
// chi-square as the cost computed them before. lambda sweeps the range a coverage run visits.
#include <cmath>
#include <vector>

#include <benchmark/benchmark.h>
#include <boost/math/distributions/non_central_chi_squared.hpp>

#include "hovcov/cost/bistatic_radar.hpp"

namespace {

std::vector<double> lambdas(double pfa) {
  const double top = std::pow(std::sqrt(-2 * std::log(pfa)) + hovcov::config::radar_saturation_gap, 2);
  std::vector<double> out;
  for (double l = 1e-3; l < top; l *= 1.05) out.push_back(l);
  return out;
}

void BM_RadarDetection(benchmark::State& state) {
  const hovcov::BistaticRadarCost radar(1e-3, 1e-4);
  const auto ls = lambdas(1e-4);
  for (auto _ : state)
    for (double l : ls) benchmark::DoNotOptimize(radar.detection(l));
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(ls.size()));
}
BENCHMARK(BM_RadarDetection);

void BM_RadarDetectionBoost(benchmark::State& state) {
  const double v = -2 * std::log(1e-4);
  const auto ls = lambdas(1e-4);
  for (auto _ : state)
    for (double l : ls) {
      const boost::math::non_central_chi_squared two(2.0, l), four(4.0, l);
      const double q2 = boost::math::cdf(boost::math::complement(two, v));
      const double dq = q2 < 0.5 ? boost::math::cdf(boost::math::complement(four, v)) - q2
                                 : boost::math::cdf(two, v) - boost::math::cdf(four, v);
      benchmark::DoNotOptimize(q2);
      benchmark::DoNotOptimize(dq);
    }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(ls.size()));
}
BENCHMARK(BM_RadarDetectionBoost);

}  // namespace
