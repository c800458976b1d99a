// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// A run directory while its run goes on (docs/output-formats.md, "Checkpoints"): where the run
/// writes (the directory itself, or a pending sibling `.NAME.hovcov-new` that takes the name
/// only when the run ends, for --force and for the first moments of a new run), the rows so far
/// (`trajectory.csv.partial`, `cost.csv.partial`) and the checkpoint (`checkpoint.json`).
///
/// The checkpoint is the commit point: it is written (whole, by rename) only after the rows it
/// counts have been written, so after a kill at any moment the directory holds a checkpoint and
/// at least the rows it counts; `--resume` cuts the rows back to the counted length.
///
/// Durability: what a process has written survives its death (SIGKILL, the out-of-memory killer)
/// in the page cache, so checkpoints are not fsynced (an fsync costs ~4 ms here, 11% of the paper
/// run at ten checkpoints); the rows' write-back to disk is started at each checkpoint without
/// waiting. After a machine crash the last checkpoints may be lost; a checkpoint whose rows did
/// not reach the disk is refused on --resume ("shorter than its checkpoint says"), never used.
/// The final files are written with io::write_output (fsynced).
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace hovcov::cli {

namespace fs = std::filesystem;

/// `DIR` without a trailing separator (`out/` is `out`).
fs::path directory_name(const fs::path& dir);
/// The pending sibling of `dir`: `PARENT/.NAME.hovcov-new`.
fs::path pending_sibling(const fs::path& dir);
/// The name the replaced directory has for a moment: `PARENT/.NAME.hovcov-old`.
fs::path old_sibling(const fs::path& dir);
/// A finished run: summary.json present, no checkpoint.json.
bool run_complete(const fs::path& dir);
/// Makes `pending` the run directory `dir`: the old `dir` (if any) is moved aside, `pending` takes
/// the name, the old one is removed. Repeatable after a kill at any point in it.
/// @throws io::IoError  a rename fails
void take_name(const fs::path& pending, const fs::path& dir);
/// Replaces `file` by `content` whole (temporary file, then rename), without fsync (see above).
/// @throws io::IoError  on a write failure (the temporary is removed)
void replace_file(const fs::path& file, std::string_view content);
/// The whole content of a file.
/// @throws io::IoError  it cannot be read
std::string read_text(const fs::path& file);

/// The rows of one CSV so far: in memory (for the final file) and appended to `PATH.partial`.
class RowLog {
 public:
  /// A new log holding `header`, written to `partial` (created or truncated).
  RowLog(fs::path partial, std::string_view header);
  /// The log of a resumed run: the first `bytes` of `partial` (what its checkpoint counts).
  /// @throws io::IoError  the file is missing or shorter
  RowLog(fs::path partial, std::uint64_t bytes);
  RowLog(const RowLog&) = delete;
  RowLog& operator=(const RowLog&) = delete;
  ~RowLog();

  /// Adds rows (each ending in '\n').
  void append(std::string_view rows) { text_ += rows; }
  /// Writes the rows added since the last sync to the partial file and starts their write-back.
  /// @throws io::IoError  on a write failure
  void sync();
  /// Everything so far, header included.
  const std::string& text() const { return text_; }
  /// Removes the partial file (the run has written its final file).
  void remove();
  /// The directory holding the partial file was renamed to `dir` (the open file stays the same).
  void moved_to(const fs::path& dir) { path_ = dir / path_.filename(); }

 private:
  fs::path path_;
  int fd_ = -1;
  std::string text_;
  std::size_t synced_ = 0;
};

}  // namespace hovcov::cli
