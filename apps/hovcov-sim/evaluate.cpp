// SPDX-License-Identifier: GPL-3.0-or-later
// hovcov-sim evaluate: the coverage cost H, its gradient dH/dp_i, M_{W_i}, C_{W_i} and N_i at the
// scenario's initial positions, under its density and cost (docs/output-formats.md, "evaluate --json").
#include <memory>
#include <stdexcept>
#include <string>

#include "commands.hpp"
#include "hovcov/coverage/evaluate.hpp"
#include "hovcov/error.hpp"
#include "hovcov/io/evaluate_json.hpp"
#include "hovcov/io/output_file.hpp"
#include "hovcov/io/scenario_loader.hpp"
#include "hovcov/io/scenario_objects.hpp"
#include "hovcov/voronoi/order_k_diagram.hpp"

namespace hovcov::cli {

CLI::App* add_evaluate(CLI::App& app, EvaluateOptions& options) {
  CLI::App* cmd = app.add_subcommand(
      "evaluate", "Write the cost H and its gradient at the agents' initial positions");
  add_scenario_args(cmd, options.in);
  cmd->add_option("--json", options.json, "Write the result as JSON to FILE (- for stdout, the default)")
      ->type_name("FILE|-");
  return cmd;
}

int run_evaluate(const EvaluateOptions& options) {
  const io::Scenario scenario = load(options.in);
  // Density and cost first: a bad one is reported (exit 2/3) before any work.
  const std::unique_ptr<Density> density = io::make_density(scenario);
  const std::unique_ptr<CostFunction> cost = io::make_cost(scenario);
  const OrderKDiagram diagram(scenario.agents.positions, scenario.region_shape(), scenario.order);
  // Default options: all cores; the result is bitwise the same for any thread count.
  coverage::EvaluateOptions evaluate_options;
  evaluate_options.rel_tol = scenario.quadrature.tolerance;
  const coverage::Evaluation evaluation = coverage::evaluate(diagram, *density, *cost, evaluate_options);
  double mass = 0.0;
  for (double m : evaluation.cell_mass) mass += m;
  io::check_density_mass(scenario, mass);
  std::string document;
  try {
    document = io::evaluate_json(diagram, evaluation);
  } catch (const InvalidInput& e) {  // a non-finite result is a failure, not bad input (exit 1)
    throw std::runtime_error(e.what());
  }
  io::write_output(options.json.empty() ? "-" : options.json, document);
  return 0;
}

}  // namespace hovcov::cli
