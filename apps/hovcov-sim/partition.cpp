// SPDX-License-Identifier: GPL-3.0-or-later
// hovcov-sim partition: the order-k partition of the scenario's initial positions, as JSON
// and/or as a PNG picture (the paper's Fig. 4a), with each cell's mass and mass centroid under
// the scenario's density.
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "figure_options.hpp"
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
  cmd->add_option("--png", options.png, "Render the partition to FILE as a PNG")
      ->type_name("FILE");
  cmd->add_option("--figure", options.figure,
                  "Draw the partition to FILE: .png, .svg or .pdf by the name (output.figure's options)")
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
  // A bad cost is a bad scenario for every command; the figure's field view uses it.
  const std::unique_ptr<CostFunction> cost = io::make_cost(scenario);
  const OrderKDiagram diagram(scenario.agents.positions, scenario.region_shape(), scenario.order);
  const std::vector<io::CellMass> masses = cell_masses(scenario, diagram, *density);
  // Each file is written whole or not at all (temporary file, then rename): a failure (exit 3)
  // leaves no partial file. A uniform density is not shaded (it would be one flat tone).
  if (!options.png.empty() || !options.figure.empty()) {
    if (!options.figure.empty()) render::figure_format(options.figure);  // a bad name before any work
    const render::FigureStyle style = figure_style(scenario.output.figure);
    render::PartitionPicture picture;
    render::ScalarField field;
    if (scenario.output.figure.heat_map == "cost") {
      field = cost_field(scenario, *cost, scenario.agents.positions);
      picture.field = &field;
    } else if (!density->is_uniform()) {
      picture.density = density.get();
    }
    const render::Scene scene = render::partition_scene(diagram, style, picture);
    if (!options.png.empty()) render::write_png(options.png, render::draw_png(scene, style.supersample));
    if (!options.figure.empty()) render::write_scene(options.figure, scene, style.supersample, style.dpi);
  }
  if (!options.json.empty() || (options.png.empty() && options.figure.empty())) {
    io::write_output(options.json.empty() ? "-" : options.json,
                     io::partition_json(diagram, masses));
  }
  return 0;
}

}  // namespace hovcov::cli
