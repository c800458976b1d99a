// hovcov-sim run: simulate the scenario and write its output directory (not implemented yet).
#include "commands.hpp"
#include "hovcov/io/scenario_loader.hpp"

namespace hovcov::cli {

CLI::App* add_run(CLI::App& app, RunOptions& options) {
  CLI::App* cmd = app.add_subcommand("run", "Simulate the scenario and write its output directory");
  cmd->add_option("scenario", options.scenario, "Scenario file")
      ->required()
      ->type_name("SCENARIO.yaml");
  cmd->add_option("--out", options.out, "Output directory (default: the scenario's output.dir)")
      ->type_name("DIR");
  cmd->add_option("--threads", options.threads, "Worker threads (speed only; output is identical)")
      ->type_name("N")
      ->check(CLI::Range(1, 4096));
  cmd->add_flag("--force", options.force, "Overwrite an existing output directory");
  cmd->add_flag("--quiet", options.quiet, "No progress on stderr");
  return cmd;
}

int run_run(const RunOptions& options) {
  io::load_scenario(options.scenario);  // a bad scenario is still reported as such (exit 2)
  throw NotAvailable("run: not implemented yet");
}

}  // namespace hovcov::cli
