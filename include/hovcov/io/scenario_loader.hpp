// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Reading and validating a scenario YAML file (docs/scenario-reference.md).
///
/// Every problem is reported as a ScenarioError at the offending place (1-based line:column) with
/// a message that starts with the key path: YAML syntax errors; an empty document or one that is
/// not a mapping; unknown keys (with the nearest valid name suggested); duplicated keys;
/// missing required keys (`region`, `order`, `agents`, and type-specific ones); values of the
/// wrong type, NaN or infinite, or out of range; a region that is not convex (the reason from
/// ConvexPolygon); explicit agents outside the region (their indices listed); an order outside
/// 1..n-1; a key the chosen type does not use (`cost: {type: max, p: 3}`: `cost.p: only cost.type
/// pnorm uses p`). Numbers and booleans must be plain (unquoted) scalars.
/// Thread-safety: concurrent loads are independent.
#include <filesystem>
#include <string_view>
#include <vector>

#include "hovcov/io/error.hpp"
#include "hovcov/io/scenario.hpp"

namespace hovcov::io {

/// Upper limit of `agents.random.count` (memory guard).
inline constexpr std::uint64_t max_random_agents = 1'000'000;

/// Reads `file`. Relative input paths in it (density.file) are resolved against its directory.
/// @throws IoError        the file cannot be read (missing, a directory, permission).
/// @throws ScenarioError  the content is invalid.
Scenario load_scenario(const std::filesystem::path& file);

/// Reads `file` with `overrides` applied in order before validation: each puts its value (parsed
/// as YAML) at its dotted key, making the mappings on the way and replacing what the file had
/// there. The result is validated exactly like a file; a mistake in an override's value is a
/// ScenarioError located at its origin (`--set controller.gain=-1: controller.gain: ...`).
/// @throws IoError        the file cannot be read.
/// @throws ScenarioError  the content or an override is invalid.
Scenario load_scenario(const std::filesystem::path& file, const std::vector<Override>& overrides);

/// Parses `yaml` as if it were the content of `file` (`file` is used in messages and as the base
/// of relative paths; it need not exist).
/// @throws ScenarioError  the content is invalid.
Scenario parse_scenario(std::string_view yaml, const std::filesystem::path& file);
/// parse_scenario with overrides (see load_scenario).
Scenario parse_scenario(std::string_view yaml, const std::filesystem::path& file,
                        const std::vector<Override>& overrides);

}  // namespace hovcov::io
