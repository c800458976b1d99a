// SPDX-License-Identifier: GPL-3.0-or-later
// hovcov-sim animate DIR: the animation of a finished run, from its scenario.yaml,
// trajectory.csv and cost.csv (docs/output-formats.md), drawn and encoded in memory.
#include <algorithm>
#include <charconv>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "figure_options.hpp"
#include "hovcov/error.hpp"
#include "hovcov/io/error.hpp"
#include "hovcov/io/scenario_loader.hpp"
#include "hovcov/io/scenario_objects.hpp"
#include "hovcov/render/animation.hpp"
#include "hovcov/render/run_animation.hpp"

namespace hovcov::cli {

namespace fs = std::filesystem;

CLI::App* add_animate(CLI::App& app, AnimateOptions& options) {
  CLI::App* cmd = app.add_subcommand("animate", "Make an animation (.mp4 or .gif) of a finished run's directory");
  cmd->add_option("DIR", options.dir, "The run directory (hovcov-sim run --out DIR)")->required();
  cmd->add_option("--file", options.file,
                  "The animation's name in DIR, .mp4 or .gif (default: output.animation.file, else run.mp4)")
      ->type_name("NAME");
  cmd->add_option("--fps", options.fps, "Frames per second (default: output.animation.fps, else 25)")
      ->check(CLI::Range(1, 120));
  cmd->add_option("--every", options.every, "A frame every N-th written step (default: output.animation.every)")
      ->check(CLI::PositiveNumber);
  return cmd;
}

namespace {

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw io::IoError(p.string(), "cannot read (is it a finished run's directory?)");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A CSV with a header: the columns named in `want`, per row, as numbers.
std::vector<std::vector<double>> read_columns(const fs::path& p, const std::vector<std::string>& want) {
  std::istringstream in(read_text(p));
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  for (std::stringstream h(line); std::getline(h, line, ',');) header.push_back(line);
  std::vector<std::size_t> at;
  for (const std::string& w : want) {
    const auto it = std::find(header.begin(), header.end(), w);
    if (it == header.end()) throw InvalidInput(p.string() + ":1: no column '" + w + "'");
    at.push_back(static_cast<std::size_t>(it - header.begin()));
  }
  std::vector<std::vector<double>> rows;
  for (int n = 2; std::getline(in, line); ++n) {
    std::vector<std::string> fields;
    for (std::stringstream f(line); std::getline(f, line, ',');) fields.push_back(line);
    std::vector<double> row;
    for (std::size_t i : at) {
      double v = 0;
      const std::string& s = i < fields.size() ? fields[i] : std::string();
      const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
      if (s.empty() || r.ec != std::errc() || r.ptr != s.data() + s.size()) {
        throw InvalidInput(p.string() + ":" + std::to_string(n) + ": column '" + header[i] + "' is not a number");
      }
      row.push_back(v);
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

// The steps of trajectory.csv (n rows each, agents 0..n-1) and their t and H from cost.csv.
void read_run(const fs::path& dir, int n, render::Trajectories& paths, render::CostSeries& series) {
  const auto cost = read_columns(dir / "cost.csv", {"t", "H"});
  const auto rows = read_columns(dir / "trajectory.csv", {"t", "agent", "x", "y"});
  if (rows.size() != cost.size() * static_cast<std::size_t>(n)) {
    throw InvalidInput((dir / "trajectory.csv").string() + ": " + std::to_string(rows.size()) + " rows, but " +
                       std::to_string(cost.size()) + " steps in cost.csv of " + std::to_string(n) + " agents");
  }
  for (std::size_t s = 0; s < cost.size(); ++s) {
    Points p(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
      const std::vector<double>& r = rows[s * static_cast<std::size_t>(n) + static_cast<std::size_t>(i)];
      if (r[1] != i || r[0] != cost[s][0]) {
        throw InvalidInput((dir / "trajectory.csv").string() + ":" + std::to_string(s * n + i + 2) +
                           ": expected agent " + std::to_string(i) + " at t = " + std::to_string(cost[s][0]));
      }
      p[static_cast<std::size_t>(i)] = Vec2(r[2], r[3]);
    }
    paths.times.push_back(cost[s][0]);
    paths.positions.push_back(std::move(p));
    series.t.push_back(cost[s][0]);
    series.H.push_back(cost[s][1]);
  }
}

}  // namespace

int run_animate(const AnimateOptions& options) {
  const fs::path dir(options.dir);
  if (!fs::is_directory(dir)) throw io::IoError(dir.string(), "not a directory");
  const io::Scenario scenario = io::load_scenario((dir / "scenario.yaml").string());
  if (!scenario.events.empty()) {  // the frames draw one team throughout (issue 23's events: not yet)
    throw io::ScenarioError((dir / "scenario.yaml").string(), "a run with events (agents that leave or arrive) "
                                                              "cannot be animated yet");
  }
  const io::AnimationSpec spec = scenario.output.animation.value_or(io::AnimationSpec{"run.mp4"});
  const std::string name = options.file.empty() ? spec.file : options.file;
  render::animation_format(name);
  render::Trajectories paths;
  render::CostSeries series;
  read_run(dir, scenario.num_agents(), paths, series);
  const std::unique_ptr<Density> density = io::make_density(scenario);
  const std::unique_ptr<CostFunction> cost = io::make_cost(scenario);
  const std::unique_ptr<DensityOverTime> moving = io::make_density_over_time(scenario);
  render::FigureStyle style = figure_style(scenario.output.figure);
  style.width = spec.width;
  style.height = 0;
  render::write_run_animation((dir / name).string(), scenario.region_shape(), scenario.order, paths, series, style,
                              animation_content(scenario, *density, *cost, moving.get()),
                              options.fps > 0 ? options.fps : spec.fps,
                              options.every > 0 ? options.every : spec.every);
  return 0;
}

}  // namespace hovcov::cli
