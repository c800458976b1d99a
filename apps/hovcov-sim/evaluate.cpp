// hovcov-sim evaluate: H and its gradient at the initial positions (not implemented yet).
#include "commands.hpp"
#include "hovcov/io/scenario_loader.hpp"

namespace hovcov::cli {

CLI::App* add_evaluate(CLI::App& app, EvaluateOptions& options) {
  CLI::App* cmd = app.add_subcommand(
      "evaluate", "Write the cost H and its gradient at the agents' initial positions");
  cmd->add_option("scenario", options.scenario, "Scenario file")
      ->required()
      ->type_name("SCENARIO.yaml");
  cmd->add_option("--json", options.json, "Write the result as JSON to FILE (- for stdout)")
      ->type_name("FILE|-");
  return cmd;
}

int run_evaluate(const EvaluateOptions& options) {
  io::load_scenario(options.scenario);  // a bad scenario is still reported as such (exit 2)
  throw NotAvailable("evaluate: not implemented yet");
}

}  // namespace hovcov::cli
