// hovcov-sim partition: the order-k partition of the scenario's initial positions, as JSON.
#include <string>

#include "commands.hpp"
#include "hovcov/io/output_file.hpp"
#include "hovcov/io/partition_json.hpp"
#include "hovcov/io/scenario_loader.hpp"
#include "hovcov/voronoi/order_k_diagram.hpp"

namespace hovcov::cli {

CLI::App* add_partition(CLI::App& app, PartitionOptions& options) {
  CLI::App* cmd = app.add_subcommand(
      "partition", "Write the order-k Voronoi partition of the agents' initial positions");
  cmd->add_option("scenario", options.scenario, "Scenario file")
      ->required()
      ->type_name("SCENARIO.yaml");
  cmd->add_option("--json", options.json, "Write the partition as JSON to FILE (- for stdout; the default)")
      ->type_name("FILE|-");
  cmd->add_option("--png", options.png, "Render the partition to FILE")->type_name("FILE");
  return cmd;
}

int run_partition(const PartitionOptions& options) {
  const io::Scenario scenario = io::load_scenario(options.scenario);
  if (!options.png.empty()) {
    throw NotAvailable("--png: rendering is not built into this version of hovcov-sim yet");
  }
  if (scenario.density.type != io::DensityType::uniform) {
    throw NotAvailable(options.scenario + ": density type '" +
                       std::string(io::to_string(scenario.density.type)) +
                       "' is not implemented yet (only uniform)");
  }
  const OrderKDiagram diagram(scenario.agents.positions, scenario.region_polygon(), scenario.order);
  io::write_output(options.json.empty() ? "-" : options.json, io::partition_json(diagram));
  return 0;
}

}  // namespace hovcov::cli
