// SPDX-License-Identifier: GPL-3.0-or-later
// hovcov-sim partition: the order-k partition of the scenario's initial positions, as JSON
// and/or as a PNG picture (the paper's Fig. 4a), with each cell's mass and mass centroid under
// the scenario's density.
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "hovcov/cost/sum_sq.hpp"
#include "hovcov/coverage/evaluate.hpp"
#include "hovcov/io/output_file.hpp"
#include "hovcov/io/partition_json.hpp"
#include "hovcov/io/scenario_loader.hpp"
#include "hovcov/io/scenario_objects.hpp"
#include "hovcov/render/figures.hpp"
#include "hovcov/voronoi/order_k_diagram.hpp"

namespace hovcov::cli {

CLI::App* add_partition(CLI::App& app, PartitionOptions& options) {
  CLI::App* cmd = app.add_subcommand(
      "partition", "Write the order-k Voronoi partition of the agents' initial positions");
  add_scenario_args(cmd, options.in);
  cmd->add_option("--json", options.json,
                  "Write the partition as JSON to FILE (- for stdout; the default unless --png is given)")
      ->type_name("FILE|-");
  cmd->add_option("--png", options.png, "Render the partition to FILE as a 1024x1024 PNG")
      ->type_name("FILE");
  return cmd;
}

namespace {

// Cell masses under phi. The uniform density (phi = 1) gives mass = area and mass centroid =
// centroid exactly: partition_json's empty list. Otherwise coverage::evaluate's cell masses; the
// cost does not enter them, and sum_sq takes the cheapest path (exact for rasters).
// A density zero over all of Q is refused (io::check_density_mass).
std::vector<io::CellMass> cell_masses(const io::Scenario& scenario, const OrderKDiagram& diagram,
                                      const Density& density) {
  if (density.is_uniform() && density.value(Vec2::Zero()) == 1.0) return {};
  coverage::EvaluateOptions options;
  options.rel_tol = scenario.quadrature.tolerance;
  const coverage::Evaluation e = coverage::evaluate(diagram, density, SumSqCost(), options);
  std::vector<io::CellMass> masses(diagram.cells().size());
  double total = 0.0;
  for (std::size_t c = 0; c < masses.size(); ++c) {
    masses[c] = io::CellMass{e.cell_mass[c], e.cell_mass_centroid[c]};
    total += e.cell_mass[c];
  }
  io::check_density_mass(scenario, total);
  return masses;
}

}  // namespace

int run_partition(const PartitionOptions& options) {
  const io::Scenario scenario = load(options.in);
  const std::unique_ptr<Density> density = io::make_density(scenario);
  io::make_cost(scenario);  // not used here, but a bad cost is a bad scenario for every command
  const OrderKDiagram diagram(scenario.agents.positions, scenario.region_shape(), scenario.order);
  const std::vector<io::CellMass> masses = cell_masses(scenario, diagram, *density);
  // Each file is written whole or not at all (temporary file, then rename): a failure (exit 3)
  // leaves no partial file. A uniform density is not shaded (it would be one flat tone).
  if (!options.png.empty()) {
    render::PartitionPicture picture;
    if (!density->is_uniform()) picture.density = density.get();
    render::write_png(options.png, render::render_partition(diagram, {}, picture));
  }
  if (!options.json.empty() || options.png.empty()) {
    io::write_output(options.json.empty() ? "-" : options.json,
                     io::partition_json(diagram, masses));
  }
  return 0;
}

}  // namespace hovcov::cli
