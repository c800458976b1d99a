// SPDX-License-Identifier: GPL-3.0-or-later
#include "hovcov/cost/make_cost.hpp"

#include "hovcov/cost/bistatic_radar.hpp"
#include "hovcov/cost/max.hpp"
#include "hovcov/cost/pnorm.hpp"
#include "hovcov/cost/sum.hpp"
#include "hovcov/cost/sum_sq.hpp"
#include "hovcov/error.hpp"

namespace hovcov {
namespace {

double need(const std::optional<double>& v, const std::string& type, const char* key) {
  if (!v) throw InvalidInput("cost '" + type + "' needs the parameter '" + key + "'");
  return *v;
}

}  // namespace

std::unique_ptr<CostFunction> make_cost(const CostSpec& spec) {
  const std::string& t = spec.type;
  if (t == "sum_sq") return std::make_unique<SumSqCost>();
  if (t == "sum") return std::make_unique<SumCost>();
  if (t == "max") return std::make_unique<MaxCost>();
  if (t == "pnorm") return std::make_unique<PNormCost>(need(spec.p, t, "p"));
  if (t == "bistatic_radar")
    return std::make_unique<BistaticRadarCost>(need(spec.K, t, "K"), need(spec.pfa, t, "pfa"));
  throw InvalidInput("unknown cost type '" + t +
                     "' (known: sum_sq, sum, pnorm, max, bistatic_radar)");
}

}  // namespace hovcov
