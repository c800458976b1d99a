// SPDX-License-Identifier: GPL-3.0-or-later
// The scenario argument and its overrides (--set KEY=VALUE, --seed N), shared by every command.
#include <string>
#include <vector>

#include "commands.hpp"
#include "hovcov/io/error.hpp"
#include "hovcov/io/scenario_loader.hpp"

namespace hovcov::cli {

void add_scenario_args(CLI::App* cmd, ScenarioArgs& args, bool optional_scenario) {
  CLI::Option* scenario = cmd->add_option("scenario", args.scenario, "Scenario file")->type_name("SCENARIO.yaml");
  if (!optional_scenario) scenario->required();
  cmd->add_option("--set", args.sets,
                  "Override a scenario key before validation, the value parsed as YAML "
                  "(e.g. --set controller.gain=2 --set 'controller.separation={radius: 0.1}'); repeatable")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false)
      ->take_all();
  cmd->add_option("--seed", args.seed, "The random agents' seed (= --set agents.random.seed=N)")
      ->type_name("N");
}

std::vector<io::Override> overrides_of(const ScenarioArgs& args) {
  std::vector<io::Override> out;
  if (args.seed) {
    const std::string n = std::to_string(*args.seed);
    out.push_back({"agents.random.seed", n, "--seed " + n});
  }
  for (const std::string& s : args.sets) {
    const std::string origin = "--set " + s;
    const auto eq = s.find('=');
    if (eq == std::string::npos) throw io::ScenarioError(origin, "expected KEY=VALUE (e.g. --set order=2)");
    out.push_back({s.substr(0, eq), s.substr(eq + 1), origin});
  }
  return out;
}

io::Scenario load(const ScenarioArgs& args) { return io::load_scenario(args.scenario, overrides_of(args)); }

}  // namespace hovcov::cli
