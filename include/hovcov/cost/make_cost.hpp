#pragma once
/// @file
/// make_cost: the named costs of the scenario's `cost:` block (INTERFACES.md).
///
/// In: a `CostSpec` (type and the parameters that type needs). Out: the cost, owned.
/// @throws InvalidInput for an unknown type (the message lists the known ones), a missing
/// parameter (pnorm: p; bistatic_radar: K and pfa), or a bad value (see each cost).
#include <memory>
#include <optional>
#include <string>

#include "hovcov/cost/cost_function.hpp"

namespace hovcov {

struct CostSpec {
  std::string type = "sum_sq";  ///< sum_sq | sum | pnorm | max | bistatic_radar
  std::optional<double> p;      ///< pnorm
  std::optional<double> K;      ///< bistatic_radar
  std::optional<double> pfa;    ///< bistatic_radar
};

std::unique_ptr<CostFunction> make_cost(const CostSpec& spec);

}  // namespace hovcov
