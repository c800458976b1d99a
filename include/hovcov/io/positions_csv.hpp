// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Agent positions from a CSV file (`agents.file` of a scenario, docs/scenario-reference.md).
///
/// In: a file whose first line is the header `x,y`, then one agent per line `X,Y`: two decimal
/// numbers (std::from_chars, general format: 0.5, -3, 1e-3; no leading +, no hex), finite,
/// with optional spaces or tabs around each field. Line ends LF or CRLF; a final newline is
/// optional; blank lines are skipped; a UTF-8 byte-order mark before the header is accepted.
/// Out: the positions in file order, with the 1-based line of each (for later messages, e.g. an
/// agent outside the region). The file is read once, whole; parsing does not allocate per line.
/// @throws IoError       the file cannot be read
/// @throws ScenarioError FILE:LINE:COLUMN: agents.file: what is wrong (a missing or different
///                       header, a missing or extra field, text that is not a number, a
///                       non-finite value, fewer than 2 agents)
/// Thread-safety: a pure function of the file.
#include <filesystem>
#include <vector>

#include "hovcov/geometry/vec2.hpp"

namespace hovcov::io {

/// Positions and their lines.
struct PositionsCsv {
  Points positions;        ///< n by 2, in file order
  std::vector<int> lines;  ///< 1-based line of each position
};

/// Reads `path` (see the file comment).  @param[in] path  the CSV file  @return positions, lines
PositionsCsv read_positions_csv(const std::filesystem::path& path);

}  // namespace hovcov::io
