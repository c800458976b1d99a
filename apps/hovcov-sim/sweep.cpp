// SPDX-License-Identifier: GPL-3.0-or-later
// hovcov-sim sweep: the Cartesian product of --grid values, each run by `hovcov-sim run` in its
// own directory under --out, tabulated in sweep.csv (docs/output-formats.md, "sweep"). Every run
// is validated before the first starts; a rerun skips the runs already complete (same
// scenario.yaml, summary.json, no checkpoint) and resumes the unfinished ones; --list prints the
// runs' commands instead, for a job array or GNU parallel.
#include <spawn.h>
#include <sys/wait.h>
#include <tbb/task_arena.h>

#include <atomic>
#include <charconv>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

#include "commands.hpp"
#include "run_directory.hpp"
#include "hovcov/io/error.hpp"
#include "hovcov/io/output_file.hpp"
#include "hovcov/io/scenario_loader.hpp"
#include "hovcov/io/scenario_yaml.hpp"
#include "hovcov/io/summary_json.hpp"

extern char** environ;

namespace hovcov::cli {

namespace {

std::atomic<bool> g_sweep_stop{false};
extern "C" void on_sweep_signal(int) { g_sweep_stop.store(true); }

struct Axis {
  std::string key;
  std::vector<std::string> values;
  std::string origin;  // the --grid argument
};

// Splits at the commas outside brackets, braces and quotes (a value may be a YAML flow list).
std::vector<std::string> split_values(const std::string& text) {
  std::vector<std::string> out(1);
  int depth = 0;
  char quote = 0;
  for (char c : text) {
    if (quote) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '[' || c == '{') {
      ++depth;
    } else if (c == ']' || c == '}') {
      --depth;
    } else if (c == ',' && depth == 0) {
      out.emplace_back();
      continue;
    }
    out.back() += c;
  }
  return out;
}

std::vector<Axis> parse_grid(const std::vector<std::string>& grid) {
  std::vector<Axis> axes;
  for (const std::string& g : grid) {
    const std::string origin = "--grid " + g;
    const auto eq = g.find('=');
    if (eq == std::string::npos || eq == 0) throw io::ScenarioError(origin, "expected KEY=V1,V2,...");
    Axis a{g.substr(0, eq), split_values(g.substr(eq + 1)), origin};
    for (const std::string& v : a.values) {
      if (v.find_first_not_of(" \t") == std::string::npos) throw io::ScenarioError(origin, a.key + ": an empty value");
    }
    for (const Axis& b : axes) {
      if (b.key == a.key) throw io::ScenarioError(origin, a.key + ": given in two --grid options");
    }
    axes.push_back(std::move(a));
  }
  return axes;
}

// One run of the product.
struct Run {
  std::vector<std::string> values;  // one per axis
  std::string name;                 // its directory under --out
  io::Scenario scenario;
  std::vector<std::string> argv;    // `hovcov-sim run ...`
};

std::string sanitized(const std::string& v) {
  std::string out;
  for (char c : v) out += (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '+') ? c : '_';
  return out;
}

// "seed=3_order=2": each key by its last part unless two axes share it.
std::string run_name(const std::vector<Axis>& axes, const std::vector<std::string>& values) {
  std::string name;
  for (std::size_t a = 0; a < axes.size(); ++a) {
    std::string key = axes[a].key.substr(axes[a].key.rfind('.') + 1);
    for (std::size_t b = 0; b < axes.size(); ++b) {
      if (b != a && axes[b].key.substr(axes[b].key.rfind('.') + 1) == key) key = axes[a].key;
    }
    name += (a ? "_" : "") + key + "=" + sanitized(values[a]);
  }
  return name;
}

std::vector<Run> product(const SweepOptions& o, const std::vector<Axis>& axes) {
  std::vector<Run> runs;
  std::vector<std::size_t> at(axes.size(), 0);
  for (;;) {
    Run r;
    std::vector<io::Override> overrides = overrides_of(o.in);
    for (std::size_t a = 0; a < axes.size(); ++a) {
      r.values.push_back(axes[a].values[at[a]]);
      overrides.push_back({axes[a].key, r.values.back(), axes[a].origin + " (value " + r.values.back() + ")"});
    }
    r.name = run_name(axes, r.values);
    r.scenario = io::load_scenario(o.in.scenario, overrides);  // every run checked before any starts
    runs.push_back(std::move(r));
    std::size_t a = axes.size();
    while (a > 0 && ++at[a - 1] == axes[a - 1].values.size()) at[--a] = 0;
    if (a == 0) break;
  }
  std::map<std::string, int> seen;
  for (const Run& r : runs) ++seen[r.name];
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (seen[runs[i].name] > 1) runs[i].name += "-" + std::to_string(i);
  }
  return runs;
}

std::vector<std::string> run_argv(const SweepOptions& o, const std::vector<Axis>& axes, const Run& r,
                                  const fs::path& dir, int threads) {
  std::vector<std::string> argv{"hovcov-sim", "run", o.in.scenario};
  if (o.in.seed) argv.insert(argv.end(), {"--seed", std::to_string(*o.in.seed)});
  for (const std::string& s : o.in.sets) argv.insert(argv.end(), {"--set", s});
  for (std::size_t a = 0; a < axes.size(); ++a) argv.insert(argv.end(), {"--set", axes[a].key + "=" + r.values[a]});
  argv.insert(argv.end(), {"--out", dir.string(), "--quiet"});
  if (threads > 0) argv.insert(argv.end(), {"--threads", std::to_string(threads)});
  return argv;
}

std::string shell_quoted(const std::string& s) {
  const bool plain = !s.empty() && s.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz"
                                                       "0123456789_./=:,+-@%") == std::string::npos;
  if (plain) return s;
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// The YAML without its comment lines (the header names the options, which --grid and --set spell
// differently for the same values).
std::string without_comments(const std::string& yaml) {
  std::string out;
  std::size_t at = 0;
  while (at < yaml.size()) {
    std::size_t end = yaml.find('\n', at);
    end = end == std::string::npos ? yaml.size() : end + 1;
    if (yaml[at] != '#') out.append(yaml, at, end - at);
    at = end;
  }
  return out;
}

// Whether `dir` holds a run of `r`'s scenario (its scenario.yaml, comments apart).
bool same_scenario(const Run& r, const fs::path& dir, const fs::path& run_dir) {
  io::Scenario as_run = r.scenario;
  as_run.output.dir = run_dir;
  std::string kept;
  try {
    kept = read_text(dir / "scenario.yaml");
  } catch (const io::IoError&) {
    return false;
  }
  return without_comments(kept) == without_comments(io::scenario_yaml(as_run));
}

// What a run needs: nothing (complete, same scenario), --resume (unfinished, same scenario), or
// a new run (with --force over a directory of another scenario or a failed start).
std::vector<std::string> plan(const Run& r, const fs::path& dir) {
  std::error_code ec;
  const fs::path pending = pending_sibling(dir);
  const bool pending_run = fs::exists(pending / "checkpoint.json", ec) || run_complete(pending);
  const fs::path holder = pending_run ? pending : dir;
  if (pending_run || fs::exists(dir / "checkpoint.json", ec)) {
    if (same_scenario(r, holder, dir)) return {"hovcov-sim", "run", "--resume", dir.string(), "--quiet"};
  } else if (run_complete(dir)) {
    if (same_scenario(r, dir, dir)) return {};
  }
  if (fs::exists(dir, ec) || pending_run) {
    std::cerr << "hovcov-sim: sweep: " << dir.string() << " holds a failed start or a run of another scenario: running it again" << std::endl;
  }
  std::vector<std::string> argv = r.argv;
  if (fs::exists(dir, ec)) argv.push_back("--force");
  return argv;
}

pid_t spawn(const std::string& exe, const std::vector<std::string>& argv) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawn(&pid, exe.c_str(), nullptr, nullptr, args.data(), environ) != 0) {
    throw std::runtime_error("cannot start " + exe);
  }
  return pid;
}

// Runs the commands, `jobs` at a time; the exit status of each (-1: not started).
std::vector<int> execute(const SweepOptions& o, const std::vector<std::vector<std::string>>& commands,
                         const std::vector<Run>& runs) {
  std::vector<int> status(commands.size(), -1);
  std::map<pid_t, std::size_t> running;
  std::size_t next = 0;
  auto reap = [&] {
    int ws = 0;
    const pid_t pid = ::waitpid(-1, &ws, 0);
    if (pid < 0) return;
    const std::size_t i = running.at(pid);
    running.erase(pid);
    status[i] = WIFEXITED(ws) ? WEXITSTATUS(ws) : 128 + (WIFSIGNALED(ws) ? WTERMSIG(ws) : 0);
    if (!o.quiet) {
      std::cerr << "hovcov-sim: sweep: " << runs[i].name << (status[i] == 0 ? " done" : " failed (exit status " + std::to_string(status[i]) + ")") << std::endl;
    }
  };
  while (next < commands.size() || !running.empty()) {
    while (next < commands.size() && running.size() < static_cast<std::size_t>(o.jobs) && !g_sweep_stop.load()) {
      if (commands[next].empty()) {
        status[next++] = 0;  // complete already
        continue;
      }
      running[spawn(o.exe, commands[next])] = next;
      ++next;
    }
    if (running.empty()) break;
    reap();
  }
  return status;
}

std::string num(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string csv_field(const std::string& v) {
  if (v.find_first_of(",\"\n") == std::string::npos) return v;
  std::string out = "\"";
  for (char c : v) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string sweep_csv(const std::vector<Axis>& axes, const std::vector<Run>& runs, const fs::path& out) {
  std::string csv;
  for (const Axis& a : axes) csv += csv_field(a.key) + ",";
  csv += "H_initial,H_final,steps,converged,wall_seconds,dir\n";
  for (const Run& r : runs) {
    for (const std::string& v : r.values) csv += csv_field(v) + ",";
    const fs::path dir = out / r.name;
    if (run_complete(dir)) {
      const io::SummaryFields f = io::parse_summary(read_text(dir / "summary.json"), (dir / "summary.json").string());
      csv += num(f.H_initial) + "," + num(f.H_final) + "," + std::to_string(f.steps) + "," +
             (f.converged ? "true," : "false,") + num(f.wall_seconds) + ",";
    } else {
      csv += ",,,,,";  // failed or interrupted: no result
    }
    csv += csv_field(r.name) + "\n";
  }
  return csv;
}

}  // namespace

CLI::App* add_sweep(CLI::App& app, SweepOptions& options) {
  CLI::App* cmd = app.add_subcommand(
      "sweep", "Run the scenario for every combination of --grid values and tabulate them in DIR/sweep.csv");
  add_scenario_args(cmd, options.in);
  cmd->add_option("--grid", options.grid, "A key and its values, e.g. --grid order=1,2,3; repeatable (product)")
      ->type_name("KEY=V1,V2,...")
      ->required()
      ->allow_extra_args(false);
  cmd->add_option("--out", options.out, "The sweep's directory (one run directory per combination)")
      ->type_name("DIR")
      ->required();
  cmd->add_option("--jobs", options.jobs, "Runs at a time")->type_name("N")->check(CLI::Range(1, 4096));
  cmd->add_option("--threads", options.threads, "Worker threads per run (default: the cores shared by the jobs)")
      ->type_name("N")
      ->check(CLI::Range(1, 4096));
  cmd->add_flag("--list", options.list, "Print one `hovcov-sim run ...` command per run instead of running them");
  cmd->add_flag("--quiet", options.quiet, "No progress on stderr");
  return cmd;
}

int run_sweep(const SweepOptions& o) {
  const std::vector<Axis> axes = parse_grid(o.grid);
  std::vector<Run> runs = product(o, axes);
  const fs::path out = directory_name(o.out);
  const int threads = o.threads > 0 ? o.threads
                      : o.jobs > 1  ? std::max(1, tbb::this_task_arena::max_concurrency() / o.jobs)
                                    : 0;
  for (Run& r : runs) r.argv = run_argv(o, axes, r, out / r.name, o.list ? o.threads : threads);
  if (o.list) {
    for (const Run& r : runs) {
      std::string line;
      for (const std::string& a : r.argv) line += (line.empty() ? "" : " ") + shell_quoted(a);
      std::cout << line << "\n";
    }
    return exit_ok;
  }
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) throw io::IoError(out.string(), "cannot create the sweep directory: " + ec.message());
  std::vector<std::vector<std::string>> commands;
  for (const Run& r : runs) commands.push_back(plan(r, out / r.name));
  std::signal(SIGINT, on_sweep_signal);
  std::signal(SIGTERM, on_sweep_signal);
  const std::vector<int> status = execute(o, commands, runs);
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  io::write_output((out / "sweep.csv").string(), sweep_csv(axes, runs, out));
  int worst = exit_ok;
  long skipped = 0, failed = 0;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (commands[i].empty()) ++skipped;
    if (status[i] != 0) ++failed;
    if (status[i] != 0 && worst == exit_ok) worst = status[i] < 0 ? exit_interrupted : status[i];
  }
  if (g_sweep_stop.load()) worst = exit_interrupted;
  if (!o.quiet || worst != exit_ok) {
    std::cerr << "hovcov-sim: sweep: " << runs.size() << " runs (" << skipped << " complete already, "
              << failed << " failed or not run), wrote " << (out / "sweep.csv").string() << std::endl;
  }
  return worst;
}

}  // namespace hovcov::cli
