// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The exceptions of hovcov::io: a bad scenario (with its location) and an input/output failure.
///
/// The CLI maps them to exit statuses (README, "Command line"): ScenarioError -> 2, IoError (and its
/// ScenarioInputError) -> 3. Ordinary exception values: safe to copy and rethrow anywhere.
#include <stdexcept>
#include <string>

namespace hovcov::io {

/// A scenario file that is not valid: bad YAML, an unknown, duplicated, missing or mistyped key,
/// or a value out of range. `what()` is `FILE:LINE:COL: message`; the message starts with the
/// dotted key path, e.g. `order: must be an integer in 1..49 (got 50)`. Line and column are
/// 1-based.
class ScenarioError : public std::runtime_error {
 public:
  /// @param[in] file     the scenario file as given
  /// @param[in] line     1-based line of the offending key or value
  /// @param[in] column   1-based column
  /// @param[in] message  starting with the dotted key path
  ScenarioError(std::string file, int line, int column, std::string message);
  /// A mistake in a value given outside the file (a `--set KEY=VALUE` override): `what()` is
  /// `ORIGIN: message`, line() and column() are 0.
  /// @param[in] origin   where the value came from, e.g. `--set controller.gain=-1`
  /// @param[in] message  starting with the dotted key path
  ScenarioError(std::string origin, std::string message);

  /// The scenario file (or the override's origin when line() is 0).
  const std::string& file() const { return file_; }
  /// 1-based line (0: not in the file, see the two-argument constructor).
  int line() const { return line_; }
  /// 1-based column.
  int column() const { return column_; }
  /// The message without the location.
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  int line_;
  int column_;
  std::string message_;
};

/// A file that cannot be read or written. `what()` is `PATH: reason`.
class IoError : public std::runtime_error {
 public:
  /// @param[in] path    the file  @param[in] reason  why it failed (e.g. strerror)
  IoError(std::string path, const std::string& reason);
  /// The file that could not be read or written.
  const std::string& path() const { return path_; }

 protected:
  /// @cond INTERNAL
  /// For subclasses that compose `what()` themselves.
  struct Text {
    std::string what;
  };
  IoError(std::string path, Text text);
  /// @endcond

 private:
  std::string path_;
};

/// An input file that a scenario names (the raster of `density.file`) cannot be read: missing,
/// a directory, no permission. An input/output failure (exit 3) like an unreadable scenario, but
/// located like a ScenarioError: `what()` is `FILE:LINE:COL: message`, FILE:LINE:COL the key in
/// the scenario, the message starting with the key path; `path()` is the unreadable file.
class ScenarioInputError : public IoError {
 public:
  /// @param[in] path           the unreadable file
  /// @param[in] scenario_file  the scenario naming it
  /// @param[in] line, column   1-based place of the key in the scenario (0, 0: `scenario_file`
  ///                           is an override's origin, and `what()` is `ORIGIN: message`)
  /// @param[in] message        starting with the key path
  ScenarioInputError(std::string path, std::string scenario_file, int line, int column,
                     std::string message);
  /// The scenario file.
  const std::string& file() const { return file_; }
  /// 1-based line of the key.
  int line() const { return line_; }
  /// 1-based column of the key.
  int column() const { return column_; }
  /// The message without the location.
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  int line_;
  int column_;
  std::string message_;
};

}  // namespace hovcov::io
