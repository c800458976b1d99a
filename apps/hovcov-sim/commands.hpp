// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The subcommands of hovcov-sim. Each `add_*` registers its options on the app and returns the
/// subcommand; each `run_*` does the work and returns the exit status, or throws (main.cpp maps
/// exceptions to exit statuses).
#include <CLI/CLI.hpp>

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "hovcov/io/scenario.hpp"

namespace hovcov::cli {

/// A feature that exists in the interface but is not available in this build: exit status 1.
class NotAvailable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Exit statuses (main.cpp, `--help`).
inline constexpr int exit_ok = 0;
inline constexpr int exit_failure = 1;
inline constexpr int exit_usage = 2;
inline constexpr int exit_io = 3;
inline constexpr int exit_interrupted = 130;

/// The scenario and its overrides, as every command takes them.
struct ScenarioArgs {
  std::string scenario;             ///< the scenario file
  std::vector<std::string> sets;    ///< `--set KEY=VALUE`, in order
  std::optional<std::uint64_t> seed;  ///< `--seed N`
};
/// Registers SCENARIO (required unless `optional_scenario`), --set and --seed on `cmd`.
void add_scenario_args(CLI::App* cmd, ScenarioArgs& args, bool optional_scenario = false);
/// The overrides of `args`: --seed first (as `agents.random.seed`), then every --set in order.
/// @throws io::ScenarioError  a --set without '=' (located at the --set)
std::vector<io::Override> overrides_of(const ScenarioArgs& args);
/// load_scenario(args.scenario, overrides_of(args)).
io::Scenario load(const ScenarioArgs& args);

struct PartitionOptions {
  ScenarioArgs in;
  std::string json;  ///< empty: not given
  std::string png;   ///< empty: not given
  std::string figure;  ///< --figure FILE (.png, .svg, .pdf); empty: not given
};
CLI::App* add_partition(CLI::App& app, PartitionOptions& options);
int run_partition(const PartitionOptions& options);

struct EvaluateOptions {
  ScenarioArgs in;
  std::string json;
};
CLI::App* add_evaluate(CLI::App& app, EvaluateOptions& options);
int run_evaluate(const EvaluateOptions& options);

struct RunOptions {
  ScenarioArgs in;
  std::string out;
  std::string resume;  ///< --resume DIR; empty: a new run
  int threads = 0;  ///< 0: not given (all cores)
  bool force = false;
  bool quiet = false;
  std::vector<std::string> command;  ///< the whole command line, for summary.json
};
CLI::App* add_run(CLI::App& app, RunOptions& options);
int run_run(const RunOptions& options);

struct AnimateOptions {
  std::string dir;    ///< a finished run's directory
  std::string file;   ///< --file NAME in it; empty: output.animation.file, else run.mp4
  int fps = 0;        ///< --fps; 0: output.animation.fps
  int every = 0;      ///< --every; 0: output.animation.every
};
CLI::App* add_animate(CLI::App& app, AnimateOptions& options);
int run_animate(const AnimateOptions& options);

struct SweepOptions {
  ScenarioArgs in;
  std::vector<std::string> grid;  ///< `--grid KEY=V1,V2,...`, in order
  std::string out;
  int jobs = 1;
  int threads = 0;  ///< per run; 0: the cores shared among the jobs
  bool list = false;
  bool quiet = false;
  std::string exe;  ///< this program, to start the runs
};
CLI::App* add_sweep(CLI::App& app, SweepOptions& options);
int run_sweep(const SweepOptions& options);

}  // namespace hovcov::cli
