// SPDX-License-Identifier: GPL-3.0-or-later
#include "hovcov/cost/cost_function.hpp"

#include "hovcov/error.hpp"

namespace hovcov {

void CostFunction::check_order(int k) const {
  if (k < 1) throw InvalidInput("cost '" + name() + "': order k = " + std::to_string(k) + " must be >= 1");
}

}  // namespace hovcov
