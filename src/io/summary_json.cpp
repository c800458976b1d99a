// SPDX-License-Identifier: GPL-3.0-or-later
// summary.json of a run (summary_json.hpp).
#include "hovcov/io/summary_json.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <string>

#include "hovcov/config.hpp"
#include "hovcov/error.hpp"

namespace hovcov::io {
namespace {

using Json = nlohmann::ordered_json;

double finite(double x, const char* what) {
  if (!std::isfinite(x)) throw InvalidInput(std::string("summary_json: ") + what + " is not finite");
  return x + 0.0;  // -0.0 as 0.0
}

Json point(const Vec2& p) { return Json::array({p.x() + 0.0, p.y() + 0.0}); }

Json density_json(const DensitySpec& d) {
  Json j;
  j["type"] = std::string(to_string(d.type));
  if (d.type == DensityType::gaussian_mixture) {
    Json components = Json::array();
    for (const GaussianComponent& c : d.components) {
      components.push_back({{"weight", c.weight},
                            {"mean", point(c.mean)},
                            {"cov", Json::array({point(c.cov.row(0).transpose()),
                                                 point(c.cov.row(1).transpose())})}});
    }
    j["components"] = components;
  }
  if (d.type == DensityType::raster_sequence) {
    Json frames = Json::array();
    for (const RasterFrameSpec& f : d.frames) frames.push_back({{"t", f.t}, {"file", f.file.string()}});
    j["frames"] = frames;
    j["bounds"] = Json::array({point(d.bounds_min), point(d.bounds_max)});
  }
  if (d.type == DensityType::raster) {
    j["file"] = d.file.string();
    j["bounds"] = Json::array({point(d.bounds_min), point(d.bounds_max)});
  }
  return j;
}

Json cost_json(const CostSpec& c) {
  Json j;
  j["type"] = std::string(to_string(c.type));
  if (c.type == CostType::pnorm) j["p"] = c.p;
  if (c.type == CostType::bistatic_radar) {
    j["K"] = c.K;
    j["pfa"] = c.pfa;
  }
  return j;
}

Json controller_json(const ControllerSpec& c) {
  Json j;
  j["type"] = std::string(to_string(c.type));
  j["gain"] = c.gain;
  j["max_speed"] = c.max_speed ? Json(*c.max_speed) : Json(nullptr);
  j["separation"] = c.separation ? Json{{"radius", c.separation->radius}, {"gain", c.separation->gain}}
                                 : Json(nullptr);
  j["mode"] = std::string(to_string(c.mode));
  if (c.mode == ControlMode::decentralised) j["neighbours"] = std::string(to_string(c.neighbours));
  return j;
}

Json integrator_json(const IntegratorSpec& in) {
  Json j;
  j["method"] = std::string(to_string(in.method));
  j["dt"] = in.dt;
  j["t_end"] = in.t_end;
  j["tolerance"] = in.tolerance;
  j["stall"] = in.stall_window > 0 ? Json{{"window", in.stall_window}, {"rel_change", in.stall_rel_change}}
                                   : Json(nullptr);
  return j;
}

void line(std::string& out, const char* key, const Json& value, bool last = false) {
  out += "  ";
  out += Json(key).dump();
  out += ": ";
  out += value.dump();
  out += last ? "\n" : ",\n";
}

}  // namespace

std::string summary_json(const Scenario& s, const control::SimulationResult& r, const RunRecord& record) {
  std::string out = "{\n";
  line(out, "scenario", record.scenario);
  line(out, "command", record.command);
  line(out, "version", config::version);
  line(out, "n", s.num_agents());
  line(out, "k", s.order);
  line(out, "density", density_json(s.density));
  line(out, "cost", cost_json(s.cost));
  line(out, "controller", controller_json(s.controller));
  line(out, "integrator", integrator_json(s.integrator));
  line(out, "quadrature", Json{{"tolerance", s.quadrature.tolerance}});
  line(out, "H_initial", finite(r.H_initial, "H_initial"));
  line(out, "H_final", finite(r.H_final, "H_final"));
  line(out, "t_final", finite(r.t_final, "t_final"));
  line(out, "steps", r.steps);
  line(out, "rejected_steps", r.rejected_steps);
  line(out, "converged", r.converged);
  line(out, "stop_reason", std::string(control::to_string(r.stop_reason)));
  line(out, "max_speed_final", finite(r.max_speed_final, "max_speed_final"));
  line(out, "min_separation", finite(r.min_separation, "min_separation"));
  line(out, "interrupted", r.interrupted);
  line(out, "wall_seconds", finite(record.wall_seconds, "wall_seconds"));
  line(out, "threads", record.threads, true);
  return out + "}\n";
}

SummaryFields parse_summary(std::string_view text, const std::string& file) {
  const Json j = Json::parse(text.begin(), text.end(), nullptr, false);
  if (j.is_discarded() || !j.is_object()) throw IoError(file, "not a summary document (not a JSON object)");
  auto get = [&](const char* key, auto& out) {
    const auto it = j.find(key);
    using T = std::decay_t<decltype(out)>;
    const bool ok = it != j.end() && (std::is_same_v<T, bool> ? it->is_boolean() : it->is_number());
    if (!ok) throw IoError(file, std::string("not a summary document (no ") + key + ")");
    out = it->template get<T>();
  };
  SummaryFields f;
  get("H_initial", f.H_initial);
  get("H_final", f.H_final);
  get("steps", f.steps);
  get("converged", f.converged);
  get("interrupted", f.interrupted);
  get("wall_seconds", f.wall_seconds);
  return f;
}

}  // namespace hovcov::io
