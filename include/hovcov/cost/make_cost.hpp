// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// make_cost: the named costs of the scenario's `cost:` block (docs/scenario-reference.md).
///
/// In: a `CostSpec` (type and the parameters that type needs). Out: the cost, owned.
/// @throws InvalidInput for an unknown type (the message lists the known ones), a missing
/// parameter (pnorm: p; bistatic_radar: K and pfa), or a bad value (see each cost).
/// Thread-safety: a pure function; the costs it returns are immutable.
#include <memory>
#include <optional>
#include <string>

#include "hovcov/cost/cost_function.hpp"

namespace hovcov {

/// Which named cost, with its parameters.
struct CostSpec {
  std::string type = "sum_sq";  ///< sum_sq | sum | pnorm | max | bistatic_radar
  std::optional<double> p;      ///< pnorm
  std::optional<double> K;      ///< bistatic_radar
  std::optional<double> pfa;    ///< bistatic_radar
};

/// The cost `spec` names.  @param[in] spec  type and parameters  @return the cost, never null
/// @throws InvalidInput  as listed in the file comment
std::unique_ptr<CostFunction> make_cost(const CostSpec& spec);

}  // namespace hovcov
