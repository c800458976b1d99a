// SPDX-License-Identifier: GPL-3.0-or-later
// The built-in laws as a VelocityLaw (velocity_law.hpp).
#include "hovcov/control/velocity_law.hpp"

#include <utility>

#include "hovcov/control/tracking.hpp"

namespace hovcov::control {

BuiltinLaw::BuiltinLaw(ControllerOptions options) : options_(std::move(options)) { validate(options_); }

Points builtin_velocities(const ControllerOptions& options, const LawInput& in) {
  if (options.law == Law::tracking && in.density_over_time != nullptr) {
    const Points feedforward = tracking_feedforward(options, in.diagram, in.evaluation, in.density, in.cost,
                                                    *in.density_over_time, in.t, in.rel_tol);
    return control::velocities(options, in.positions, in.evaluation, &feedforward);
  }
  return control::velocities(options, in.positions, in.evaluation);
}

Points BuiltinLaw::velocities(const LawInput& in) const { return builtin_velocities(options_, in); }

}  // namespace hovcov::control
