// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The one exception type hovcov's library throws for bad input.
///
/// Every public function that validates its arguments throws `hovcov::InvalidInput` with a
/// message that names the offending argument and value, e.g.
/// "order k = 7 is out of range 1..4 for 5 sites". Nothing in the library asserts or aborts on
/// user input. Thread-safety: an ordinary exception value.
#include <stdexcept>
#include <string>

namespace hovcov {

/// Thrown for input that violates a documented precondition (k out of range, a region that is
/// not convex, NaN coordinates, ...). `what()` names the offending value.
class InvalidInput : public std::invalid_argument {
 public:
  /// @param[in] message  the whole `what()` text, naming the offending value
  explicit InvalidInput(const std::string& message) : std::invalid_argument(message) {}
};

}  // namespace hovcov
