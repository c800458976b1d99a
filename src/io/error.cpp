// SPDX-License-Identifier: GPL-3.0-or-later
#include "hovcov/io/error.hpp"

#include <utility>

namespace hovcov::io {

ScenarioError::ScenarioError(std::string file, int line, int column, std::string message)
    : std::runtime_error(file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " +
                         message),
      file_(std::move(file)),
      line_(line),
      column_(column),
      message_(std::move(message)) {}

ScenarioError::ScenarioError(std::string origin, std::string message)
    : std::runtime_error(origin + ": " + message),
      file_(std::move(origin)),
      line_(0),
      column_(0),
      message_(std::move(message)) {}

IoError::IoError(std::string path, const std::string& reason)
    : std::runtime_error(path + ": " + reason), path_(std::move(path)) {}

IoError::IoError(std::string path, Text text)
    : std::runtime_error(text.what), path_(std::move(path)) {}

ScenarioInputError::ScenarioInputError(std::string path, std::string scenario_file, int line,
                                       int column, std::string message)
    : IoError(std::move(path),
              Text{line == 0 ? scenario_file + ": " + message
                             : scenario_file + ":" + std::to_string(line) + ":" +
                                   std::to_string(column) + ": " + message}),
      file_(std::move(scenario_file)),
      line_(line),
      column_(column),
      message_(std::move(message)) {}

}  // namespace hovcov::io
