// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// A run's checkpoint (checkpoint.json in a run directory, docs/output-formats.md): the
/// simulation's RunState at the start of a step and how far the output files had got, enough for
/// `hovcov-sim run --resume` to continue the run bit for bit.
///
/// JSON, numbers in shortest round-trip form, so every double reads back exactly. The file is
/// written whole or not at all (io::write_output), so a kill leaves the previous checkpoint.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "hovcov/control/simulation.hpp"
#include "hovcov/io/error.hpp"

namespace hovcov::io {

/// Everything a checkpoint holds.
struct RunCheckpoint {
  control::RunState state;             ///< where the simulation stands
  long frames = 0;                     ///< frames/frame_NNNNN.png written so far
  std::uint64_t trajectory_bytes = 0;  ///< length of trajectory.csv's rows so far (header included)
  std::uint64_t cost_bytes = 0;        ///< length of cost.csv's rows so far (header included)
  std::string scenario;                ///< the scenario file as first given (for summary.json)
  std::vector<std::string> command;    ///< the first run's command line (for summary.json)
  /// With events: per agent id, the time of the first step it was present at and of the first
  /// it was gone at (NaN: not yet; JSON null), as agents.csv says. Empty without events.
  std::vector<double> arrived, left;
};

/// The checkpoint document.
/// @throws InvalidInput  a non-finite number in the state
std::string checkpoint_json(const RunCheckpoint& checkpoint);

/// Reads a checkpoint document back.
/// @param[in] text  the document
/// @param[in] file  its name, for messages
/// @throws IoError  not a checkpoint document (not JSON, a field missing or of the wrong type)
RunCheckpoint parse_checkpoint(std::string_view text, const std::string& file);

}  // namespace hovcov::io
