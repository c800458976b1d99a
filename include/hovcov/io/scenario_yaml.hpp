// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// A loaded scenario written back as YAML: the scenario as run (overrides applied, every default
/// written out), which `load_scenario` reads back to an equal Scenario. A run directory keeps it
/// as scenario.yaml (docs/output-formats.md), and `hovcov-sim run --resume` runs from it.
///
/// Numbers in shortest round-trip form (the same doubles on reading); the region as the loader
/// cleaned it (counter-clockwise); random agents as `random: {count, seed}` (the generator is
/// deterministic), explicit ones as `positions`; `density.file` as an absolute path, so the copy
/// reads the same image wherever it lies. A comment header names the source file and overrides.
#include <string>

#include "hovcov/io/scenario.hpp"

namespace hovcov::io {

/// The YAML text of `scenario` (see the file comment).
std::string scenario_yaml(const Scenario& scenario);

}  // namespace hovcov::io
