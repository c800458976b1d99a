// SPDX-License-Identifier: GPL-3.0-or-later
// hovcov-sim run: simulate the scenario and write its output directory (docs/output-formats.md,
// "`run` output directory"): scenario.yaml, trajectory.csv, cost.csv, summary.json,
// partition_initial/final.json, the paper's four figures (output.png) and frames (output.frames).
// Every file is written whole; checkpoints let `--resume` continue a killed run bit for bit
// (run_directory.hpp); --force writes into a pending sibling that takes the name at the end.
#include <tbb/task_arena.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

#include "commands.hpp"
#include "figure_options.hpp"
#include "progress.hpp"
#include "run_directory.hpp"
#include "hovcov/control/events.hpp"
#include "hovcov/control/simulation.hpp"
#include "hovcov/coverage/evaluate.hpp"
#include "hovcov/io/error.hpp"
#include "hovcov/io/output_file.hpp"
#include "hovcov/io/partition_json.hpp"
#include "hovcov/io/run_checkpoint.hpp"
#include "hovcov/io/scenario_loader.hpp"
#include "hovcov/io/scenario_objects.hpp"
#include "hovcov/io/scenario_yaml.hpp"
#include "hovcov/io/simulation_setup.hpp"
#include "hovcov/io/summary_json.hpp"
#include "hovcov/io/text_buffer.hpp"
#include "hovcov/render/figures.hpp"
#include "hovcov/voronoi/order_k_diagram.hpp"

namespace hovcov::cli {

namespace {

std::atomic<bool> g_stop{false};
extern "C" void on_signal(int) { g_stop.store(true); }

// trajectory.csv's header: the agent model's state after x,y (docs/output-formats.md).
std::string trajectory_header(io::DynamicsType model) {
  switch (model) {
    case io::DynamicsType::unicycle: return "t,agent,x,y,theta\n";
    case io::DynamicsType::double_integrator: return "t,agent,x,y,vx,vy\n";
    case io::DynamicsType::single_integrator: break;
  }
  return "t,agent,x,y\n";
}

// The model's own columns of one agent's row: the heading or the velocity (empty otherwise).
struct ModelColumns {
  std::vector<double> headings;  // unicycle
  Points velocities;             // double integrator
  static ModelColumns of(const control::StepState& s, io::DynamicsType model) {
    ModelColumns m;
    if (model == io::DynamicsType::unicycle && s.headings != nullptr) m.headings = *s.headings;
    if (model == io::DynamicsType::double_integrator) m.velocities = s.velocities;
    return m;
  }
  void append_tail(io::TextBuffer& out, std::size_t i) const;
};
const char* const cost_header = "t,H,grad_norm,min_separation\n";
const char* const cost_header_events = "t,H,grad_norm,min_separation,agents\n";

// With events: who is present when (agents.csv: per id the time of the first step it was present
// at and of the first it was gone at, empty for not yet). Updated at every step.
struct Presence {
  std::vector<double> arrived, left;
  void start(const io::Scenario& scenario) {
    const std::size_t n = scenario.agents.positions.size();
    std::size_t ids = n;
    for (const io::EventSpec& e : scenario.events) ids += e.arrive.size();
    arrived.assign(ids, std::nan(""));
    left.assign(ids, std::nan(""));
    for (std::size_t i = 0; i < n; ++i) arrived[i] = 0.0;
  }
  void observe(double t, const std::vector<int>& present) {
    std::vector<char> here(arrived.size(), 0);
    for (int id : present) here[static_cast<std::size_t>(id)] = 1;
    for (std::size_t id = 0; id < arrived.size(); ++id) {
      if (here[id] && std::isnan(arrived[id])) arrived[id] = t;
      if (!here[id] && !std::isnan(arrived[id]) && std::isnan(left[id])) left[id] = t;
    }
  }
  std::string csv() const {
    io::TextBuffer out;
    out << "agent,t_arrive,t_leave\n";
    for (std::size_t id = 0; id < arrived.size(); ++id) {
      out.integer(static_cast<long long>(id)) << ',';
      if (!std::isnan(arrived[id])) out.plain_number(arrived[id]);
      out << ',';
      if (!std::isnan(left[id])) out.plain_number(left[id]);
      out << '\n';
    }
    return std::string(out.view());
  }
};

std::vector<io::CellMass> cell_masses(const coverage::Evaluation& e) {
  std::vector<io::CellMass> m(e.cell_mass.size());
  for (std::size_t c = 0; c < m.size(); ++c) m[c] = {e.cell_mass[c], e.cell_mass_centroid[c]};
  return m;
}

// Where the run writes and what it continues from.
struct Setup {
  io::Scenario scenario;
  fs::path dir;         // the name the run takes
  fs::path work;        // where it writes now (dir, or its pending sibling)
  std::optional<io::RunCheckpoint> checkpoint;  // set: a resumed run
  std::string scenario_arg;                     // for summary.json
  std::vector<std::string> command;             // for summary.json
};

[[noreturn]] void cannot_create(const fs::path& dir, const std::error_code& ec) {
  throw io::IoError(dir.string(), "cannot create the output directory: " + ec.message());
}

// A new run: the scenario with its overrides, checked, and a fresh pending sibling to write in.
Setup setup_new(const RunOptions& o) {
  Setup s;
  s.scenario = load(o.in);
  s.scenario_arg = o.in.scenario;
  s.command = o.command;
  s.dir = directory_name(o.out.empty() ? s.scenario.output.dir : fs::path(o.out));
  if (s.dir.empty()) s.dir = fs::path("out") / fs::path(o.in.scenario).stem();
  std::error_code ec;
  if (fs::exists(s.dir, ec)) {
    if (!o.force) {
      throw io::IoError(s.dir.string(), "output directory exists (use --force to replace it, or "
                                        "--resume to continue an unfinished run)");
    }
    if (!fs::is_directory(s.dir, ec)) throw io::IoError(s.dir.string(), "exists and is not a directory");
  }
  s.scenario.output.dir = s.dir;
  s.work = pending_sibling(s.dir);
  return s;
}

// The pending sibling of a new run, made afresh (a stale one is an abandoned start or --force).
void create_work(const Setup& s) {
  std::error_code ec;
  fs::create_directories(s.work.parent_path(), ec);
  if (ec) cannot_create(s.dir, ec);
  fs::remove_all(s.work, ec);
  fs::create_directory(s.work, ec);
  if (ec) cannot_create(s.dir, ec);
}

// The temporary files of io::write_output (`.NAME.tmp-PID-N`) that a kill left behind.
void remove_stale_temporaries(const fs::path& dir) {
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.size() > 1 && name[0] == '.' && name.find(".tmp-") != std::string::npos) fs::remove(e.path(), ec);
  }
}

// A resumed run: the directory's own scenario.yaml and checkpoint, or a finished --force run
// that had not yet taken its name. nullopt: the run is complete, nothing to do.
std::optional<Setup> setup_resume(const RunOptions& o) {
  Setup s;
  s.dir = directory_name(o.resume);
  const fs::path pending = pending_sibling(s.dir);
  std::error_code ec;
  if (fs::exists(pending / "checkpoint.json", ec)) {
    s.work = pending;
  } else if (run_complete(pending)) {
    take_name(pending, s.dir);
    return std::nullopt;
  } else if (fs::exists(s.dir / "checkpoint.json", ec)) {
    s.work = s.dir;
  } else if (run_complete(s.dir)) {
    fs::remove_all(old_sibling(s.dir), ec);
    return std::nullopt;
  } else {
    throw io::IoError(s.dir.string(), "nothing to resume: no checkpoint.json (a run killed before its "
                                      "first checkpoint left none: start it again)");
  }
  remove_stale_temporaries(s.work);
  remove_stale_temporaries(s.work / "frames");
  s.scenario = io::load_scenario(s.work / "scenario.yaml");
  s.checkpoint = io::parse_checkpoint(read_text(s.work / "checkpoint.json"),
                                      (s.work / "checkpoint.json").string());
  s.scenario_arg = s.checkpoint->scenario;
  s.command = s.checkpoint->command;
  return s;
}

void ModelColumns::append_tail(io::TextBuffer& out, std::size_t i) const {
  if (!headings.empty()) {
    out << ',';
    out.plain_number(headings[i]);
  }
  if (!velocities.empty()) {
    out << ',';
    out.plain_number(velocities[i].x()) << ',';
    out.plain_number(velocities[i].y());
  }
}

// The rows so far as the figures need them, read back from the logs (exact: shortest round-trip).
void rebuild_series(const std::string& trajectory, const std::string& cost, bool with_events, Points& held,
                    render::Trajectories& paths, render::CostSeries& series) {
  auto fields = [](std::string_view line, double* out, int count) {
    for (int f = 0; f < count; ++f) {
      const auto comma = line.find(',');
      const std::string_view field = line.substr(0, comma);
      std::from_chars(field.data(), field.data() + field.size(), out[f]);
      line = comma == std::string_view::npos ? std::string_view() : line.substr(comma + 1);
    }
  };
  std::string_view rest(cost);
  rest.remove_prefix(rest.find('\n') + 1);
  while (!rest.empty()) {
    const auto end = rest.find('\n');
    double v[2] = {0, 0};
    fields(rest.substr(0, end), v, 2);
    series.t.push_back(v[0]);
    series.H.push_back(v[1]);
    rest.remove_prefix(end + 1);
  }
  rest = trajectory;
  rest.remove_prefix(rest.find('\n') + 1);
  for (std::size_t step = 0; step < series.t.size(); ++step) {
    // The step's rows: those of its time (t, agent id, x, y, ...).
    std::vector<int> present;
    for (;;) {
      const auto end = rest.find('\n');
      double v[4] = {0, 0, 0, 0};
      if (rest.empty()) break;
      fields(rest.substr(0, end), v, 4);
      const auto id = static_cast<std::size_t>(v[1]);
      if (v[0] != series.t[step] || id >= held.size()) break;
      held[id] = Vec2(v[2], v[3]);
      present.push_back(static_cast<int>(id));
      rest.remove_prefix(end + 1);
    }
    paths.times.push_back(series.t[step]);
    paths.positions.push_back(held);
    if (with_events) paths.present.push_back(std::move(present));
  }
}

// The run in progress: rows, figures' series, frames, checkpoints.
class Recorder {
 public:
  Recorder(const Setup& setup, const control::Problem& problem, const Density& density)
      : setup_(setup), problem_(problem), density_(density),
        trajectory_(setup.checkpoint ? RowLog(setup.work / "trajectory.csv.partial", setup.checkpoint->trajectory_bytes)
                                     : RowLog(setup.work / "trajectory.csv.partial",
                                              trajectory_header(setup.scenario.agents.dynamics.type))),
        cost_(setup.checkpoint ? RowLog(setup.work / "cost.csv.partial", setup.checkpoint->cost_bytes)
                               : RowLog(setup.work / "cost.csv.partial",
                                        setup.scenario.events.empty() ? cost_header : cost_header_events)),
        every_(std::max(1, setup.scenario.output.every)),
        held_(io::first_positions(setup.scenario)),
        last_checkpoint_(std::chrono::steady_clock::now()) {
    if (!setup.scenario.events.empty()) presence_.start(setup.scenario);
    if (setup.checkpoint) {
      frames_ = setup.checkpoint->frames;
      start_step_ = setup.checkpoint->state.step;
      last_checkpoint_step_ = start_step_;
      if (!setup.scenario.events.empty() && start_step_ > 0) {
        if (setup.checkpoint->arrived.size() != presence_.arrived.size()) {
          throw io::IoError((setup.work / "checkpoint.json").string(), "the agents' times do not match the events");
        }
        presence_.arrived = setup.checkpoint->arrived;
        presence_.left = setup.checkpoint->left;
      }
      rebuild_series(trajectory_.text(), cost_.text(), !setup.scenario.events.empty(), held_, paths_, series_);
    }
  }

  // The observer's work for one step (`present`: the ids of the slots, with events); false: stop
  // (a signal came).
  bool observe(const control::StepState& s, const std::vector<int>* present, Progress& progress) {
    // A step 0 checkpoint is the start one (no rows); a later one counts its own step's rows.
    const bool repeated = start_step_ > 0 && s.step == start_step_;
    const bool written = s.step % every_ == 0;
    const io::DynamicsType model = setup_.scenario.agents.dynamics.type;
    if (present != nullptr) presence_.observe(s.t, *present);
    ids_ = present != nullptr ? *present : std::vector<int>{};
    if (written && !repeated) {
      write_row(s.t, s.H, s.gradient_norm, s.min_separation, s.positions, ModelColumns::of(s, model), s.diagram, ids_);
    }
    if (!written) {
      pending_ = Pending{s.step, s.t, s.H, s.gradient_norm, s.min_separation, s.positions, ModelColumns::of(s, model), ids_};
    }
    if (written) pending_.step = -1;
    if (s.diagram != nullptr) {
      final_.emplace(*s.diagram);
      final_masses_ = cell_masses(*s.evaluation);
    }
    progress.step(s.t, s.H, s.max_speed);
    const bool stop = g_stop.load();
    const auto now = std::chrono::steady_clock::now();
    const io::OutputSpec& out = setup_.scenario.output;
    if (!repeated && s.step > 0 && s.state != nullptr &&
        (stop || s.step - last_checkpoint_step_ >= out.checkpoint_every ||
         std::chrono::duration<double>(now - last_checkpoint_).count() >= out.checkpoint_seconds)) {
      checkpoint(*s.state);
      last_checkpoint_step_ = s.step;
      last_checkpoint_ = now;
    }
    return !stop;
  }

  // The first checkpoint, before any step: "start from t = 0".
  void checkpoint_start() {
    control::RunState start;
    start.positions = setup_.scenario.agents.positions;
    checkpoint(start);
  }

  // The last step when it is not a multiple of `every` (always written).
  void write_pending() {
    if (pending_.step < 0) return;
    write_row(pending_.t, pending_.H, pending_.g, pending_.sep, pending_.positions, pending_.model,
              final_ ? &*final_ : nullptr, pending_.ids);
  }

  void write_files(const control::SimulationResult& result, const OrderKDiagram& initial,
                   const std::vector<io::CellMass>& initial_masses, const io::RunRecord& record);
  void remove_logs() {
    trajectory_.remove();
    cost_.remove();
  }
  void moved_to(const fs::path& dir) {
    trajectory_.moved_to(dir);
    cost_.moved_to(dir);
  }

 private:
  struct Pending {
    long step = -1;
    double t = 0, H = 0, g = 0, sep = 0;
    Points positions;
    ModelColumns model;
    std::vector<int> ids;
  };

  // `ids`: the agent id of each slot (empty: the slot, a run without events).
  void write_row(double t, double H, double g, double sep, const Points& p, const ModelColumns& model,
                 const OrderKDiagram* diagram, const std::vector<int>& ids) {
    // Through the one buffered writer (std::to_chars shortest round trip, no temporaries).
    rows_.clear();  // keeps its capacity from step to step
    for (std::size_t i = 0; i < p.size(); ++i) {
      const std::size_t id = ids.empty() ? i : static_cast<std::size_t>(ids[i]);
      held_[id] = p[i];
      rows_.plain_number(t) << ',';
      rows_.integer(static_cast<long long>(id)) << ',';
      rows_.plain_number(p[i].x()) << ',';
      rows_.plain_number(p[i].y());
      model.append_tail(rows_, i);
      rows_ << '\n';
    }
    trajectory_.append(rows_.view());
    rows_.clear();
    rows_.plain_number(t) << ',';
    rows_.plain_number(H) << ',';
    rows_.plain_number(g) << ',';
    rows_.plain_number(sep);
    if (!setup_.scenario.events.empty()) rows_ << ',';
    if (!setup_.scenario.events.empty()) rows_.integer(static_cast<long long>(p.size()));
    rows_ << '\n';
    cost_.append(rows_.view());
    paths_.times.push_back(t);
    paths_.positions.push_back(held_);
    if (!ids.empty()) paths_.present.push_back(ids);
    series_.t.push_back(t);
    series_.H.push_back(H);
    if (setup_.scenario.output.frames) {
      render::PartitionPicture pic;
      pic.trail = &paths_;
      // phi at this step's time when it moves (issue 23), else the scenario's phi.
      const std::shared_ptr<const Density> now = problem_.density_over_time ? problem_.density_over_time->at(t) : nullptr;
      pic.density = now ? now.get() : density_.is_uniform() ? nullptr : &density_;
      // Decentralised mode has no global diagram per step: the frame draws one.
      const OrderKDiagram drawn = diagram                 ? *diagram
                                  : problem_.free_space ? OrderKDiagram(p, *problem_.free_space, problem_.order)
                                                        : OrderKDiagram(p, problem_.region, problem_.order);
      render::write_frame(setup_.work.string(), static_cast<int>(frames_++), drawn, {}, pic);
    }
  }

  void checkpoint(const control::RunState& state) {
    trajectory_.sync();
    cost_.sync();
    io::RunCheckpoint c;
    c.state = state;
    c.frames = frames_;
    c.trajectory_bytes = trajectory_.text().size();
    c.cost_bytes = cost_.text().size();
    c.scenario = setup_.scenario_arg;
    c.command = setup_.command;
    c.arrived = presence_.arrived;
    c.left = presence_.left;
    replace_file(setup_.work / "checkpoint.json", io::checkpoint_json(c));
  }

  const Setup& setup_;
  const control::Problem& problem_;
  const Density& density_;
  RowLog trajectory_, cost_;
  io::TextBuffer rows_;  // one step's rows, formatted before they are appended
  int every_;
  render::Trajectories paths_;
  render::CostSeries series_;
  std::optional<OrderKDiagram> final_;
  std::vector<io::CellMass> final_masses_;
  Pending pending_;
  Points held_;             // per agent id: where it was last written, or will arrive (the trails)
  Presence presence_;       // with events: agents.csv
  std::vector<int> ids_;    // with events: the ids of the current step's slots
  long frames_ = 0;
  long start_step_ = 0;
  long last_checkpoint_step_ = 0;
  std::chrono::steady_clock::time_point last_checkpoint_;
};

void Recorder::write_files(const control::SimulationResult& result, const OrderKDiagram& initial,
                           const std::vector<io::CellMass>& initial_masses, const io::RunRecord& record) {
  const bool uniform = density_.is_uniform();
  if (!final_) {  // decentralised mode: the global diagram at the final positions
    const control::Dynamics d = control::evaluate_dynamics(problem_, result.final_positions);
    final_.emplace(d.diagram);
    final_masses_ = cell_masses(d.evaluation);
  }
  const fs::path& dir = setup_.work;
  io::write_output((dir / "trajectory.csv").string(), trajectory_.text());
  io::write_output((dir / "cost.csv").string(), cost_.text());
  if (!setup_.scenario.events.empty()) io::write_output((dir / "agents.csv").string(), presence_.csv());
  io::write_output((dir / "partition_initial.json").string(),
                   io::partition_json(initial, uniform ? std::vector<io::CellMass>{} : initial_masses));
  io::write_output((dir / "partition_final.json").string(),
                   io::partition_json(*final_, uniform ? std::vector<io::CellMass>{} : final_masses_));
  const io::OutputSpec& out = setup_.scenario.output;
  if (out.png) {
    render::RunFigures fig;
    fig.initial = &initial;
    fig.final = &*final_;
    fig.trajectories = paths_;
    fig.cost = series_;
    fig.formats = figure_formats(out);
    render::ScalarField first, last;
    if (out.figure.heat_map == "cost") {
      first = cost_field(setup_.scenario, *problem_.cost, initial.sites());
      last = cost_field(setup_.scenario, *problem_.cost, final_->sites());
      fig.field_initial = &first;
      fig.field_final = &last;
    } else {
      fig.density = uniform ? nullptr : &density_;
    }
    // A moving phi: drawn at the initial and the final time.
    const DensityOverTime* moving = problem_.density_over_time;
    const std::shared_ptr<const Density> first_phi = moving ? moving->at(series_.t.front()) : nullptr;
    const std::shared_ptr<const Density> last_phi = moving ? moving->at(result.t_final) : nullptr;
    if (fig.density != nullptr && moving) {
      fig.density = first_phi.get();
      fig.density_final = last_phi.get();
    }
    render::CostPlotOptions cost_options;
    cost_options.log_scale = out.figure.log_cost;
    render::write_run_figures(dir.string(), fig, figure_style(out.figure), cost_options);
  }
  if (out.animation) {  // from the steps written, as `hovcov-sim animate` (and so after a resume too)
    render::FigureStyle style = figure_style(out.figure);
    style.width = out.animation->width;
    style.height = 0;
    const Region q = problem_.free_space ? *problem_.free_space : Region(problem_.region);
    render::write_run_animation((dir / out.animation->file).string(), q, problem_.order, paths_, series_, style,
                                animation_content(setup_.scenario, density_, *problem_.cost, problem_.density_over_time),
                                out.animation->fps, out.animation->every);
  }
  io::write_output((dir / "summary.json").string(), io::summary_json(setup_.scenario, result, record));
}

int real_threads(int requested) {
  return requested > 0 ? requested : tbb::this_task_arena::max_concurrency();
}

void report_end(const RunOptions& o, const Setup& setup, const control::SimulationResult& r, double wall) {
  if (r.interrupted) {
    const bool pending = setup.work != setup.dir;
    std::cerr << "hovcov-sim: interrupted at step " << r.steps << ", t = " << r.t_final << ": wrote the steps done to "
              << setup.work.string()
              << (pending ? " (" + setup.dir.string() + " keeps the earlier run until this one ends)" : std::string())
              << "; continue with: hovcov-sim run --resume " << setup.dir.string() << std::endl;
    return;
  }
  if (o.quiet) return;
  std::cerr << "hovcov-sim: " << r.steps << " steps, t = " << r.t_final << ", H " << r.H_initial << " -> "
            << r.H_final << (r.converged ? " (converged: " + std::string(control::to_string(r.stop_reason)) + ")" : "")
            << ", " << wall << " s, wrote " << setup.dir.string() << std::endl;
}

int simulate_and_write(const RunOptions& o, Setup& setup) {
  const io::Scenario& scenario = setup.scenario;
  const std::unique_ptr<DensityOverTime> moving = io::make_density_over_time(scenario);
  // A raster sequence's images are read once: phi at t = 0 is its own.
  const std::shared_ptr<const Density> density = scenario.density.type == io::DensityType::raster_sequence
                                                     ? moving->at(0.0)
                                                     : std::shared_ptr<const Density>(io::make_density(scenario));
  const std::unique_ptr<CostFunction> cost = io::make_cost(scenario);
  control::Problem problem = io::make_problem(scenario, *density, *cost);
  problem.density_over_time = moving.get();
  io::SimulationSetup sim = io::simulation_setup(scenario);
  sim.simulation.threads = o.threads;
  // The initial partition (and the check that phi is not zero on Q) before any file is written.
  const control::Dynamics initial = control::evaluate_dynamics(problem, scenario.agents.positions, sim.simulation.evaluate);
  double mass = 0.0;
  for (double m : initial.evaluation.cell_mass) mass += m;
  io::check_density_mass(scenario, mass);

  if (!setup.checkpoint) create_work(setup);
  Recorder recorder(setup, problem, *density);
  if (!setup.checkpoint) {
    io::write_output((setup.work / "scenario.yaml").string(), io::scenario_yaml(scenario));
    recorder.checkpoint_start();
    if (!fs::exists(setup.dir)) {  // a new directory: the run takes its name now
      take_name(setup.work, setup.dir);
      setup.work = setup.dir;
      recorder.moved_to(setup.dir);
    }
  }
  if (setup.checkpoint && setup.checkpoint->state.step > 0) sim.simulation.resume = &setup.checkpoint->state;
  Progress progress(o.quiet, setup.checkpoint ? setup.checkpoint->state.t : 0.0, sim.integrator.t_end);
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  const auto start = std::chrono::steady_clock::now();
  const std::vector<control::AgentEvent> events = io::agent_events(scenario);
  const control::SimulationResult result =
      events.empty()
          ? control::simulate(problem, scenario.agents.positions, sim.integrator, sim.simulation,
                              [&](const control::StepState& s) { return recorder.observe(s, nullptr, progress); })
          : control::simulate_with_events(problem, scenario.agents.positions, sim.integrator, sim.simulation, events,
                                          [&](const control::StepState& s, const std::vector<int>& present) {
                                            return recorder.observe(s, &present, progress);
                                          })
                .result;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  progress.finish();
  recorder.write_pending();
  recorder.write_files(result, initial.diagram, cell_masses(initial.evaluation),
                       io::RunRecord{setup.scenario_arg, setup.command, real_threads(o.threads), wall});
  if (!result.interrupted) {
    std::error_code ec;
    fs::remove(setup.work / "checkpoint.json", ec);  // the commit point: the run is complete
    recorder.remove_logs();
    if (setup.work != setup.dir) take_name(setup.work, setup.dir);
  }
  report_end(o, setup, result, wall);
  return result.interrupted ? exit_interrupted : exit_ok;
}

}  // namespace

CLI::App* add_run(CLI::App& app, RunOptions& options) {
  CLI::App* cmd = app.add_subcommand("run", "Simulate the scenario and write its output directory");
  add_scenario_args(cmd, options.in, true);
  cmd->add_option("--out", options.out, "Output directory (default: the scenario's output.dir)")
      ->type_name("DIR");
  cmd->add_option("--resume", options.resume,
                  "Continue the unfinished run in DIR (killed or interrupted) from its last checkpoint")
      ->type_name("DIR");
  cmd->add_option("--threads", options.threads, "Worker threads (speed only; output is identical)")
      ->type_name("N")
      ->check(CLI::Range(1, 4096));
  cmd->add_flag("--force", options.force,
                "Replace an existing output directory (as a whole, when the new run ends)");
  cmd->add_flag("--quiet", options.quiet, "No progress on stderr");
  return cmd;
}

int run_run(const RunOptions& options) {
  if (!options.resume.empty()) {
    if (!options.in.scenario.empty() || !options.in.sets.empty() || options.in.seed || !options.out.empty() ||
        options.force) {
      throw io::ScenarioError("--resume", "takes no SCENARIO, --set, --seed, --out or --force: the run "
                                          "continues as it began (its scenario.yaml)");
    }
    std::optional<Setup> setup = setup_resume(options);
    if (!setup) {
      if (!options.quiet) std::cerr << "hovcov-sim: " << options.resume << ": the run is complete, nothing to resume" << std::endl;
      return exit_ok;
    }
    return simulate_and_write(options, *setup);
  }
  if (options.in.scenario.empty()) throw io::ScenarioError("run", "a SCENARIO file (or --resume DIR) is required");
  Setup setup = setup_new(options);
  return simulate_and_write(options, setup);
}

}  // namespace hovcov::cli
