// SPDX-License-Identifier: GPL-3.0-or-later
// A run's checkpoint as JSON (run_checkpoint.hpp).
#include "hovcov/io/run_checkpoint.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <limits>
#include <string>

#include "hovcov/error.hpp"

namespace hovcov::io {
namespace {

using Json = nlohmann::ordered_json;
constexpr const char* format_name = "hovcov-checkpoint-1";

double finite(double x) {
  if (!std::isfinite(x)) throw InvalidInput("checkpoint_json: a number in the state is not finite");
  return x;
}

}  // namespace

std::string checkpoint_json(const RunCheckpoint& c) {
  const control::RunState& s = c.state;
  Json positions = Json::array();
  for (const Vec2& p : s.positions) positions.push_back(Json::array({finite(p.x()), finite(p.y())}));
  Json window = Json::array();
  for (double h : s.H_window) window.push_back(finite(h));
  Json j;
  j["format"] = format_name;
  j["scenario"] = c.scenario;
  j["command"] = c.command;
  j["step"] = s.step;
  j["t"] = finite(s.t);
  j["dt"] = finite(s.dt);
  j["H_initial"] = finite(s.H_initial);
  // +inf (at step 0) has no JSON form: null stands for it.
  j["min_separation"] = std::isfinite(s.min_separation) ? Json(s.min_separation) : Json(nullptr);
  j["rejected_steps"] = s.rejected_steps;
  j["H_window"] = window;
  j["frames"] = c.frames;
  j["trajectory_bytes"] = c.trajectory_bytes;
  j["cost_bytes"] = c.cost_bytes;
  j["positions"] = positions;
  j["neighbour_sets"] = s.neighbour_sets;
  // Unicycle headings or double-integrator velocities; absent for single integrators.
  if (!s.extra_state.empty()) {
    Json extra = Json::array();
    for (double e : s.extra_state) extra.push_back(finite(e));
    j["model_state"] = extra;
  }
  // Presence times (agents.csv), with null for "not yet".
  if (!c.arrived.empty()) {
    Json arrived = Json::array(), left = Json::array();
    for (double t : c.arrived) arrived.push_back(std::isnan(t) ? Json(nullptr) : Json(finite(t)));
    for (double t : c.left) left.push_back(std::isnan(t) ? Json(nullptr) : Json(finite(t)));
    j["arrived"] = arrived;
    j["left"] = left;
  }
  return j.dump() + "\n";
}

RunCheckpoint parse_checkpoint(std::string_view text, const std::string& file) {
  const Json j = Json::parse(text.begin(), text.end(), nullptr, false);
  if (j.is_discarded() || !j.is_object() || j.value("format", "") != format_name) {
    throw IoError(file, "not a hovcov checkpoint");
  }
  RunCheckpoint c;
  try {
    control::RunState& s = c.state;
    c.scenario = j.at("scenario").get<std::string>();
    c.command = j.at("command").get<std::vector<std::string>>();
    s.step = j.at("step").get<long>();
    s.t = j.at("t").get<double>();
    s.dt = j.at("dt").get<double>();
    s.H_initial = j.at("H_initial").get<double>();
    const Json& sep = j.at("min_separation");
    s.min_separation = sep.is_null() ? std::numeric_limits<double>::infinity() : sep.get<double>();
    s.rejected_steps = j.at("rejected_steps").get<long>();
    s.H_window = j.at("H_window").get<std::vector<double>>();
    c.frames = j.at("frames").get<long>();
    c.trajectory_bytes = j.at("trajectory_bytes").get<std::uint64_t>();
    c.cost_bytes = j.at("cost_bytes").get<std::uint64_t>();
    for (const Json& p : j.at("positions")) {
      if (!p.is_array() || p.size() != 2) throw IoError(file, "not a hovcov checkpoint (bad position)");
      s.positions.emplace_back(p[0].get<double>(), p[1].get<double>());
    }
    s.neighbour_sets = j.at("neighbour_sets").get<std::vector<std::vector<int>>>();
    if (j.contains("model_state")) s.extra_state = j.at("model_state").get<std::vector<double>>();
    if (j.contains("arrived")) {
      auto times = [](const Json& list) {
        std::vector<double> out;
        for (const Json& t : list) out.push_back(t.is_null() ? std::nan("") : t.get<double>());
        return out;
      };
      c.arrived = times(j.at("arrived"));
      c.left = times(j.at("left"));
      if (c.arrived.size() != c.left.size()) throw IoError(file, "not a hovcov checkpoint (arrived and left differ)");
    }
  } catch (const nlohmann::json::exception& e) {
    throw IoError(file, std::string("not a hovcov checkpoint (") + e.what() + ")");
  }
  return c;
}

}  // namespace hovcov::io
