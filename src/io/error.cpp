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

IoError::IoError(std::string path, const std::string& reason)
    : std::runtime_error(path + ": " + reason), path_(std::move(path)) {}

}  // namespace hovcov::io
