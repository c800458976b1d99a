// hovcov-sim partition: the order-k partition of the scenario's initial positions, as JSON
// and/or as a PNG picture (the paper's Fig. 4a).
#include <string>

#include "commands.hpp"
#include "hovcov/io/output_file.hpp"
#include "hovcov/io/partition_json.hpp"
#include "hovcov/io/scenario_loader.hpp"
#include "hovcov/render/figures.hpp"
#include "hovcov/voronoi/order_k_diagram.hpp"

namespace hovcov::cli {

CLI::App* add_partition(CLI::App& app, PartitionOptions& options) {
  CLI::App* cmd = app.add_subcommand(
      "partition", "Write the order-k Voronoi partition of the agents' initial positions");
  cmd->add_option("scenario", options.scenario, "Scenario file")
      ->required()
      ->type_name("SCENARIO.yaml");
  cmd->add_option("--json", options.json,
                  "Write the partition as JSON to FILE (- for stdout; the default unless --png is given)")
      ->type_name("FILE|-");
  cmd->add_option("--png", options.png, "Render the partition to FILE as a 1024x1024 PNG")
      ->type_name("FILE");
  return cmd;
}

int run_partition(const PartitionOptions& options) {
  const io::Scenario scenario = io::load_scenario(options.scenario);
  if (scenario.density.type != io::DensityType::uniform) {
    throw NotAvailable(options.scenario + ": density type '" +
                       std::string(io::to_string(scenario.density.type)) +
                       "' is not implemented yet (only uniform)");
  }
  const OrderKDiagram diagram(scenario.agents.positions, scenario.region_polygon(), scenario.order);
  // Each file is written whole or not at all (temporary file, then rename): a failure (exit 3)
  // leaves no partial file. A uniform density is not shaded (it would be one flat tone).
  if (!options.png.empty()) render::write_png(options.png, render::render_partition(diagram));
  if (!options.json.empty() || options.png.empty()) {
    io::write_output(options.json.empty() ? "-" : options.json, io::partition_json(diagram));
  }
  return 0;
}

}  // namespace hovcov::cli
