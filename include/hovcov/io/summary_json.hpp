// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// summary.json of a run (docs/output-formats.md, "summary.json"): what produced the run (the
/// scenario, the command line, the version, n, k, density, cost, controller, integrator,
/// quadrature) and how it ended (H, steps, why it stopped, wall time, threads).
///
/// One key per line, in a fixed order; values compact JSON, numbers in shortest round-trip form.
/// The document depends only on its inputs: two runs that differ in wall time and thread count
/// only differ in the `wall_seconds` and `threads` lines.
#include <string>
#include <string_view>
#include <vector>

#include "hovcov/control/simulation.hpp"
#include "hovcov/io/error.hpp"
#include "hovcov/io/scenario.hpp"

namespace hovcov::io {

/// How a run was made, beside its scenario and result.
struct RunRecord {
  std::string scenario;              ///< the scenario file as given on the command line
  std::vector<std::string> command;  ///< the command line, one entry per argument
  int threads = 1;                   ///< worker threads the run used (the real count, >= 1)
  double wall_seconds = 0.0;         ///< wall time of the run
};

/// The summary document.
/// @throws InvalidInput  a non-finite H, time or separation in `result` (no JSON form)
std::string summary_json(const Scenario& scenario, const control::SimulationResult& result,
                         const RunRecord& record);

/// The fields of a summary.json that a sweep tabulates (sweep.csv).
struct SummaryFields {
  double H_initial = 0.0;
  double H_final = 0.0;
  long steps = 0;
  bool converged = false;
  bool interrupted = false;
  double wall_seconds = 0.0;
};

/// Reads those fields back.
/// @param[in] text  a summary.json document
/// @param[in] file  its name, for messages
/// @throws IoError  not a summary document (not JSON, or a field missing or of the wrong type)
SummaryFields parse_summary(std::string_view text, const std::string& file);

}  // namespace hovcov::io
