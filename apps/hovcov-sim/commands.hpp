#pragma once
/// @file
/// The subcommands of hovcov-sim. Each `add_*` registers its options on the app and returns the
/// subcommand; each `run_*` does the work and returns the exit status, or throws (main.cpp maps
/// exceptions to exit statuses).
#include <CLI/CLI.hpp>

#include <stdexcept>
#include <string>

namespace hovcov::cli {

/// A feature that exists in the interface but is not available in this build: exit status 1.
class NotAvailable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct PartitionOptions {
  std::string scenario;
  std::string json;  ///< empty: not given
  std::string png;   ///< empty: not given
};
CLI::App* add_partition(CLI::App& app, PartitionOptions& options);
int run_partition(const PartitionOptions& options);

struct EvaluateOptions {
  std::string scenario;
  std::string json;
};
CLI::App* add_evaluate(CLI::App& app, EvaluateOptions& options);
int run_evaluate(const EvaluateOptions& options);

struct RunOptions {
  std::string scenario;
  std::string out;
  int threads = 0;  ///< 0: not given (all cores)
  bool force = false;
  bool quiet = false;
};
CLI::App* add_run(CLI::App& app, RunOptions& options);
int run_run(const RunOptions& options);

}  // namespace hovcov::cli
