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
#include "hovcov/io/simulation_setup.hpp"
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

// The steps of trajectory.csv and their t and H from cost.csv. Without events each step has the
// rows of agents 0..n-1; with events those of the agents present (cost.csv's `agents` of them,
// ids ascending), and every other id is held where it was last, or will arrive (the trails).
void read_run(const fs::path& dir, const io::Scenario& scenario, render::Trajectories& paths,
              render::CostSeries& series) {
  const bool events = !scenario.events.empty();
  const auto cost = read_columns(dir / "cost.csv", events ? std::vector<std::string>{"t", "H", "agents"}
                                                          : std::vector<std::string>{"t", "H"});
  const auto rows = read_columns(dir / "trajectory.csv", {"t", "agent", "x", "y"});
  const std::string where = (dir / "trajectory.csv").string();
  Points held = io::first_positions(scenario);
  std::size_t r = 0;
  for (const std::vector<double>& step : cost) {
    const std::size_t count = events ? static_cast<std::size_t>(std::max(0.0, step[2])) : held.size();
    std::vector<int> present;
    for (; present.size() < count; ++r) {
      if (r == rows.size()) {
        throw InvalidInput(where + ": " + std::to_string(rows.size()) + " rows end before the steps of cost.csv");
      }
      const std::vector<double>& row = rows[r];
      const int id = static_cast<int>(row[1]);
      const bool ok = row[0] == step[0] && row[1] == id && id >= 0 && static_cast<std::size_t>(id) < held.size() &&
                      (present.empty() || id > present.back()) && (events || id == static_cast<int>(present.size()));
      if (!ok) {
        throw InvalidInput(where + ":" + std::to_string(r + 2) + ": expected " +
                           (events ? std::string("the next agent present")
                                   : "agent " + std::to_string(present.size())) +
                           " at t = " + std::to_string(step[0]));
      }
      held[static_cast<std::size_t>(id)] = Vec2(row[2], row[3]);
      present.push_back(id);
    }
    paths.times.push_back(step[0]);
    paths.positions.push_back(held);
    if (events) paths.present.push_back(std::move(present));
    series.t.push_back(step[0]);
    series.H.push_back(step[1]);
  }
  if (r != rows.size()) {
    throw InvalidInput(where + ": " + std::to_string(rows.size()) + " rows, but the " + std::to_string(cost.size()) +
                       " steps of cost.csv have " + std::to_string(r));
  }
}

}  // namespace

int run_animate(const AnimateOptions& options) {
  const fs::path dir(options.dir);
  if (!fs::is_directory(dir)) throw io::IoError(dir.string(), "not a directory");
  const io::Scenario scenario = io::load_scenario((dir / "scenario.yaml").string());
  const io::AnimationSpec spec = scenario.output.animation.value_or(io::AnimationSpec{"run.mp4"});
  const std::string name = options.file.empty() ? spec.file : options.file;
  render::animation_format(name);
  render::Trajectories paths;
  render::CostSeries series;
  read_run(dir, scenario, paths, series);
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
