// SPDX-License-Identifier: GPL-3.0-or-later
// hovcov-sim: parses the command line, runs one subcommand, and turns every failure into one
// line on stderr and an exit status (the README's "Command line"): 0 ok, 2 bad usage or scenario, 3 input/output
// failure, 130 interrupted (SIGINT, SIGTERM), 1 anything else. Nothing escapes main, and SIGPIPE and SIGXFSZ are ignored so that a
// closed stdout or a file-size limit (ulimit -f) is an I/O error (3: EPIPE, EFBIG) instead of a
// signal that kills the process with a file half written.
#include <csignal>
#include <cstdio>
#include <exception>
#include <iostream>
#include <filesystem>
#include <new>
#include <string>
#include <system_error>
#include <vector>

#include "commands.hpp"
#include "hovcov/config.hpp"
#include "hovcov/error.hpp"
#include "hovcov/io/error.hpp"

namespace {

using hovcov::cli::exit_failure;
using hovcov::cli::exit_io;
using hovcov::cli::exit_ok;
using hovcov::cli::exit_usage;

// This program, to start a sweep's runs (the same build, wherever it was started from).
std::string self_path(const char* argv0) {
  std::error_code ec;
  const std::filesystem::path p = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string(argv0) : p.string();
}

int report(const std::string& message, int status) {
  std::string line = message;
  for (char& c : line) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  std::cerr << "hovcov-sim: error: " << line << std::endl;
  return status;
}

int run(int argc, char** argv) {
  CLI::App app("hovcov-sim: higher-order Voronoi coverage control", "hovcov-sim");
  app.set_version_flag("--version", std::string("hovcov-sim ") + hovcov::config::version,
                       "Print the version and exit");
  app.require_subcommand(1);
  app.footer(
      "Exit status: 0 success; 2 bad usage or bad scenario (the message names the file, line and "
      "column, or the --set/--grid option, and the key); 3 input/output failure (unreadable input, "
      "unwritable output, an existing output directory without --force); 130 interrupted by "
      "SIGINT or SIGTERM (a run writes the steps done and can be continued with --resume); "
      "1 any other failure.");

  hovcov::cli::PartitionOptions partition;
  hovcov::cli::EvaluateOptions evaluate;
  hovcov::cli::RunOptions run_options;
  hovcov::cli::SweepOptions sweep;
  hovcov::cli::AnimateOptions animate;
  CLI::App* partition_cmd = hovcov::cli::add_partition(app, partition);
  CLI::App* evaluate_cmd = hovcov::cli::add_evaluate(app, evaluate);
  CLI::App* run_cmd = hovcov::cli::add_run(app, run_options);
  CLI::App* sweep_cmd = hovcov::cli::add_sweep(app, sweep);
  CLI::App* animate_cmd = hovcov::cli::add_animate(app, animate);
  for (CLI::App* cmd : {partition_cmd, evaluate_cmd, run_cmd, sweep_cmd, animate_cmd}) cmd->footer(app.get_footer());
  run_options.command.assign(argv, argv + argc);
  sweep.exe = self_path(argv[0]);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    const bool no_command = !partition_cmd->parsed() && !evaluate_cmd->parsed() &&
                            !run_cmd->parsed() && !sweep_cmd->parsed() && !animate_cmd->parsed();
    if (no_command && argc > 1 && argv[1][0] != '-') {
      return report(std::string("unknown command '") + argv[1] +
                        "' (expected partition, evaluate, run, sweep or animate; see hovcov-sim --help)",
                    exit_usage);
    }
    return report(std::string(e.what()) + " (see hovcov-sim --help)", exit_usage);
  }

  try {
    if (partition_cmd->parsed()) return hovcov::cli::run_partition(partition);
    if (evaluate_cmd->parsed()) return hovcov::cli::run_evaluate(evaluate);
    if (run_cmd->parsed()) return hovcov::cli::run_run(run_options);
    if (sweep_cmd->parsed()) return hovcov::cli::run_sweep(sweep);
    if (animate_cmd->parsed()) return hovcov::cli::run_animate(animate);
    return report("no command given (see hovcov-sim --help)", exit_usage);
  } catch (const hovcov::io::ScenarioError& e) {
    return report(e.what(), exit_usage);
  } catch (const hovcov::io::IoError& e) {
    return report(e.what(), exit_io);
  } catch (const hovcov::InvalidInput& e) {
    return report(e.what(), exit_usage);
  } catch (const hovcov::cli::NotAvailable& e) {
    return report(e.what(), exit_failure);
  } catch (const std::bad_alloc&) {
    return report("out of memory", exit_failure);
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::signal(SIGPIPE, SIG_IGN);
  std::signal(SIGXFSZ, SIG_IGN);
  try {
    const int status = run(argc, argv);
    if (status == exit_ok && std::fflush(stdout) != 0) return report("<stdout>: cannot write", exit_io);
    return status;
  } catch (const std::exception& e) {
    return report(e.what(), exit_failure);
  } catch (...) {
    return report("unknown failure", exit_failure);
  }
}
