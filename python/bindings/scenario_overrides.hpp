// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Dotted-key overrides of a scenario's YAML text (INTERFACES.md, "--set KEY=VALUE"): each value,
// itself YAML, replaces (or adds) the node at its key; a numeric segment indexes a sequence
// (`density.components.0.weight`). The result is YAML text for io::parse_scenario, which then
// validates it exactly like a file.
// Written in the bindings until the library's own override helper (issue 21) lands; the sweep
// needs only this.
#include <string>
#include <utility>
#include <vector>

namespace hovcov::python {

/// KEY -> VALUE (YAML text).
using Overrides = std::vector<std::pair<std::string, std::string>>;

/// `yaml` with the overrides applied, in order.
/// @throws InvalidInput naming the key: YAML syntax in the document or a value, an empty key or
///         segment, a path through a scalar, an index out of range.
std::string apply_overrides(const std::string& yaml, const Overrides& overrides);

}  // namespace hovcov::python
