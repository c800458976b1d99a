// hovcov-sim: parses the command line, runs one subcommand, and turns every failure into one
// line on stderr and an exit status (the README's "Command line"): 0 ok, 2 bad usage or scenario, 3 input/output
// failure, 1 anything else. Nothing escapes main, and SIGPIPE and SIGXFSZ are ignored so that a
// closed stdout or a file-size limit (ulimit -f) is an I/O error (3: EPIPE, EFBIG) instead of a
// signal that kills the process with a file half written.
#include <csignal>
#include <cstdio>
#include <exception>
#include <iostream>
#include <new>
#include <string>

#include "commands.hpp"
#include "hovcov/config.hpp"
#include "hovcov/error.hpp"
#include "hovcov/io/error.hpp"

namespace {

constexpr int exit_ok = 0;
constexpr int exit_failure = 1;
constexpr int exit_usage = 2;
constexpr int exit_io = 3;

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
      "Exit status: 0 success, 2 bad usage or scenario, 3 input/output failure, 1 other failure.");

  hovcov::cli::PartitionOptions partition;
  hovcov::cli::EvaluateOptions evaluate;
  hovcov::cli::RunOptions run_options;
  CLI::App* partition_cmd = hovcov::cli::add_partition(app, partition);
  CLI::App* evaluate_cmd = hovcov::cli::add_evaluate(app, evaluate);
  CLI::App* run_cmd = hovcov::cli::add_run(app, run_options);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    const bool no_command =
        !partition_cmd->parsed() && !evaluate_cmd->parsed() && !run_cmd->parsed();
    if (no_command && argc > 1 && argv[1][0] != '-') {
      return report(std::string("unknown command '") + argv[1] +
                        "' (expected partition, evaluate or run; see hovcov-sim --help)",
                    exit_usage);
    }
    return report(std::string(e.what()) + " (see hovcov-sim --help)", exit_usage);
  }

  try {
    if (partition_cmd->parsed()) return hovcov::cli::run_partition(partition);
    if (evaluate_cmd->parsed()) return hovcov::cli::run_evaluate(evaluate);
    if (run_cmd->parsed()) return hovcov::cli::run_run(run_options);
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
