// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Writing an output file whole or not at all (docs/output-formats.md): the content goes to a temporary
/// file in the destination's directory, is flushed to disk, then renamed over the destination.
/// Thread-safety: concurrent calls for different destinations are independent.
#include <string>
#include <string_view>

#include "hovcov/io/error.hpp"

namespace hovcov::io {

/// Writes `content` to `destination`; `-` means standard output. An existing destination that is
/// not a regular file (a device such as /dev/null, a fifo) is written in place, since renaming
/// would replace it; a symbolic link to a file has the file it points to replaced.
/// On failure no file is left behind (neither the temporary nor a partial destination).
/// @throws IoError  the directory does not exist or is not writable, the disk is full, the
///                  destination is a directory, standard output is closed, ...
void write_output(const std::string& destination, std::string_view content);

}  // namespace hovcov::io
