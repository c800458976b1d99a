// hovcov-sim run: simulate the scenario and write its output directory (docs/output-formats.md, "`run`
// output directory"): trajectory.csv, cost.csv, summary.json, partition_initial/final.json, and
// the paper's four figures (output.png) and frames (output.frames). Every file is written whole.
#include <atomic>
#include <charconv>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

#include <unistd.h>

#include "commands.hpp"
#include "hovcov/config.hpp"
#include "hovcov/control/simulation.hpp"
#include "hovcov/coverage/evaluate.hpp"
#include "hovcov/io/error.hpp"
#include "hovcov/io/output_file.hpp"
#include "hovcov/io/partition_json.hpp"
#include "hovcov/io/scenario_loader.hpp"
#include "hovcov/io/scenario_objects.hpp"
#include "hovcov/render/figures.hpp"
#include "hovcov/voronoi/order_k_diagram.hpp"

namespace hovcov::cli {

namespace {

std::atomic<bool> g_stop{false};
extern "C" void on_signal(int) { g_stop.store(true); }

// Shortest round-trip form of a double.
std::string num(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char b[8];
      std::snprintf(b, sizeof b, "\\u%04x", c);
      out += b;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

control::ControllerOptions controller_of(const io::ControllerSpec& s) {
  control::ControllerOptions c;
  c.law = s.type == io::ControllerType::gradient ? control::Law::gradient : control::Law::centroid;
  c.gain = s.gain;
  c.max_speed = s.max_speed;
  if (s.separation) c.separation = control::Separation{s.separation->radius, s.separation->gain};
  return c;
}

control::IntegratorOptions integrator_of(const io::IntegratorSpec& s) {
  control::IntegratorOptions in;
  switch (s.method) {
    case io::IntegratorMethod::euler: in.method = control::Method::euler; break;
    case io::IntegratorMethod::rk4: in.method = control::Method::rk4; break;
    case io::IntegratorMethod::dopri5: in.method = control::Method::dopri5; break;
  }
  in.dt = s.dt;
  in.t_end = s.t_end;
  in.tolerance = s.tolerance;
  return in;
}

std::vector<io::CellMass> cell_masses(const coverage::Evaluation& e) {
  std::vector<io::CellMass> m(e.cell_mass.size());
  for (std::size_t c = 0; c < m.size(); ++c) m[c] = {e.cell_mass[c], e.cell_mass_centroid[c]};
  return m;
}

}  // namespace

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
  const io::Scenario scenario = io::load_scenario(options.scenario);
  const std::unique_ptr<Density> density = io::make_density(scenario);
  const std::unique_ptr<CostFunction> cost = io::make_cost(scenario);
  namespace fs = std::filesystem;
  fs::path dir = options.out.empty() ? scenario.output.dir : fs::path(options.out);
  if (dir.empty()) dir = fs::path("out") / fs::path(options.scenario).stem();
  std::error_code ec;
  if (fs::exists(dir, ec)) {
    if (!options.force) {
      throw io::IoError(dir.string(), "output directory exists (use --force to overwrite)");
    }
    if (!fs::is_directory(dir, ec)) throw io::IoError(dir.string(), "exists and is not a directory");
  }
  fs::create_directories(dir, ec);
  if (ec) throw io::IoError(dir.string(), "cannot create the output directory: " + ec.message());
  const std::string d = dir.string();

  control::Problem problem{scenario.region_polygon(), scenario.order, density.get(), cost.get(),
                           controller_of(scenario.controller)};
  const control::IntegratorOptions integrator = integrator_of(scenario.integrator);
  control::SimulationOptions sim;
  sim.threads = options.threads;

  const int every = std::max(1, scenario.output.every);
  std::string trajectory = "t,agent,x,y\n", cost_csv = "t,H,grad_norm,min_separation\n";
  render::Trajectories paths;
  render::CostSeries series;
  std::optional<OrderKDiagram> initial_diagram, final_diagram;
  std::vector<io::CellMass> initial_masses, final_masses;
  int frame = 0;
  const bool uniform = density->is_uniform();
  const bool terminal = isatty(STDERR_FILENO) != 0;
  const double report_every = integrator.t_end / (terminal ? 100.0 : 10.0);
  double next_report = report_every;

  // A step is written when it is a multiple of `every`, and always the last one (written on
  // the next call or after the run; `pending` keeps it).
  struct Pending {
    long step = -1;
    double t = 0, H = 0, g = 0, sep = 0;
    Points positions;
  } pending;
  auto write_row = [&](long step, double t, double H, double g, double sep, const Points& p) {
    (void)step;
    const std::string ts = num(t);
    for (std::size_t i = 0; i < p.size(); ++i) {
      trajectory += ts + "," + std::to_string(i) + "," + num(p[i].x()) + "," + num(p[i].y()) + "\n";
    }
    cost_csv += ts + "," + num(H) + "," + num(g) + "," + num(sep) + "\n";
    paths.times.push_back(t);
    paths.positions.push_back(p);
    series.t.push_back(t);
    series.H.push_back(H);
  };

  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  const auto start = std::chrono::steady_clock::now();
  const control::Observer observer = [&](const control::StepState& s) {
    const bool written = s.step % every == 0;
    if (written) {
      write_row(s.step, s.t, s.H, s.gradient_norm, s.min_separation, s.positions);
      if (scenario.output.frames && s.diagram != nullptr) {
        render::PartitionPicture pic;
        pic.trail = &paths;
        pic.density = uniform ? nullptr : density.get();
        render::write_frame(d, frame++, *s.diagram, {}, pic);
      }
      pending.step = -1;
    } else {
      pending = {s.step, s.t, s.H, s.gradient_norm, s.min_separation, s.positions};
    }
    if (s.step == 0 && s.diagram != nullptr) {
      initial_diagram.emplace(*s.diagram);
      initial_masses = cell_masses(*s.evaluation);
    }
    if (s.diagram != nullptr) {
      final_diagram.emplace(*s.diagram);
      final_masses = cell_masses(*s.evaluation);
    }
    if (!options.quiet && s.t >= next_report) {
      if (terminal) {
        // A bar redrawn in place on a terminal; plain lines when stderr is a file or pipe.
        const double done = integrator.t_end > 0 ? std::min(1.0, s.t / integrator.t_end) : 1.0;
        const int filled = static_cast<int>(done * 30.0);
        std::cerr << "\rhovcov-sim: [" << std::string(filled, '#') << std::string(30 - filled, '.') << "] "
                  << static_cast<int>(done * 100.0) << "%  t = " << s.t << "  H = " << s.H << "   "
                  << std::flush;
      } else {
        std::cerr << "hovcov-sim: t = " << s.t << "  H = " << s.H << "  max speed = " << s.max_speed
                  << std::endl;
      }
      while (next_report <= s.t) next_report += report_every;
    }
    return !g_stop.load();
  };
  const control::SimulationResult result =
      control::simulate(problem, scenario.agents.positions, integrator, sim, observer);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  if (pending.step >= 0) {
    write_row(pending.step, pending.t, pending.H, pending.g, pending.sep, pending.positions);
    if (scenario.output.frames && final_diagram) {
      render::PartitionPicture pic;
      pic.trail = &paths;
      pic.density = uniform ? nullptr : density.get();
      render::write_frame(d, frame++, *final_diagram, {}, pic);
    }
  }

  io::write_output((dir / "trajectory.csv").string(), trajectory);
  io::write_output((dir / "cost.csv").string(), cost_csv);
  io::write_output((dir / "partition_initial.json").string(),
                   io::partition_json(*initial_diagram, uniform ? std::vector<io::CellMass>{} : initial_masses));
  io::write_output((dir / "partition_final.json").string(),
                   io::partition_json(*final_diagram, uniform ? std::vector<io::CellMass>{} : final_masses));
  if (scenario.output.png) {
    render::RunFigures fig;
    fig.initial = &*initial_diagram;
    fig.final = &*final_diagram;
    fig.trajectories = paths;
    fig.cost = series;
    fig.density = uniform ? nullptr : density.get();
    render::write_run_figures(d, fig);
  }
  std::string summary = "{\n";
  summary += "  \"scenario\": " + json_string(scenario.source.string()) + ",\n";
  summary += "  \"H_initial\": " + num(result.H_initial) + ",\n";
  summary += "  \"H_final\": " + num(result.H_final) + ",\n";
  summary += "  \"t_final\": " + num(result.t_final) + ",\n";
  summary += "  \"steps\": " + std::to_string(result.steps) + ",\n";
  summary += "  \"rejected_steps\": " + std::to_string(result.rejected_steps) + ",\n";
  summary += std::string("  \"converged\": ") + (result.converged ? "true" : "false") + ",\n";
  summary += "  \"max_speed_final\": " + num(result.max_speed_final) + ",\n";
  summary += "  \"min_separation\": " + num(result.min_separation) + ",\n";
  summary += std::string("  \"interrupted\": ") + (result.interrupted ? "true" : "false") + ",\n";
  summary += "  \"wall_seconds\": " + num(wall) + ",\n";
  summary += "  \"threads\": " + std::to_string(options.threads) + ",\n";
  summary += std::string("  \"version\": ") + json_string(config::version) + "\n}\n";
  io::write_output((dir / "summary.json").string(), summary);
  if (!options.quiet) {
    if (terminal) std::cerr << "\n";
    std::cerr << "hovcov-sim: " << result.steps << " steps, t = " << result.t_final
              << ", H " << result.H_initial << " -> " << result.H_final
              << (result.converged ? " (converged)" : "") << ", " << wall << " s, wrote " << d
              << std::endl;
  }
  return result.interrupted ? 130 : 0;
}

}  // namespace hovcov::cli
