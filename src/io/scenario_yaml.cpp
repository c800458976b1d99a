// SPDX-License-Identifier: GPL-3.0-or-later
// A scenario written back as YAML (scenario_yaml.hpp).
#include "hovcov/io/scenario_yaml.hpp"

#include <charconv>
#include <cstdio>
#include <filesystem>
#include <string>

#include "hovcov/config.hpp"

namespace hovcov::io {
namespace {

std::string num(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v + 0.0);
  std::string s(buf, r.ptr);
  // A YAML float needs a '.' or an exponent only to be read as a float; the loader takes
  // integers for numbers too, so the shortest form is kept as it is.
  return s;
}

// A double-quoted YAML scalar (the JSON escapes are valid YAML).
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char b[8];
      std::snprintf(b, sizeof b, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
      out += b;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string point(const Vec2& p) {
  std::string out = "[";
  out += num(p.x());
  out += ", ";
  out += num(p.y());
  out += ']';
  return out;
}

std::string points(const Points& ps) {
  std::string out = "[";
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (i > 0) out += ", ";
    out += point(ps[i]);
  }
  return out + "]";
}

std::string comment(const std::string& s) {
  std::string out;
  for (char c : s) out += (c == '\n' || c == '\r') ? ' ' : c;
  return out;
}

void density_yaml(std::string& y, const DensitySpec& d) {
  y += "density:\n  type: " + std::string(to_string(d.type)) + "\n";
  if (d.type == DensityType::gaussian_mixture) {
    y += "  components:\n";
    for (const GaussianComponent& c : d.components) {
      y += "    - {weight: " + num(c.weight) + ", mean: " + point(c.mean) + ", cov: [" +
           point(c.cov.row(0).transpose()) + ", " + point(c.cov.row(1).transpose()) + "]";
      if (!c.velocity.isZero(0.0)) y += ", velocity: " + point(c.velocity);
      if (!c.waypoints.empty()) {
        y += ", waypoints: [";
        for (std::size_t j = 0; j < c.waypoints.size(); ++j) {
          const WaypointSpec& w = c.waypoints[j];
          y += std::string(j ? ", " : "") + "{t: " + num(w.t) + ", mean: " + point(w.mean) + ", weight: " + num(w.weight) + "}";
        }
        y += "]";
      }
      y += "}\n";
    }
  }
  if (d.type == DensityType::raster) {
    y += "  file: " + quoted(std::filesystem::absolute(d.file).lexically_normal().string()) + "\n";
    y += "  bounds: [" + point(d.bounds_min) + ", " + point(d.bounds_max) + "]\n";
  }
  if (d.type == DensityType::raster_sequence) {
    y += "  frames:\n";
    for (const RasterFrameSpec& f : d.frames) {
      y += "    - {t: " + num(f.t) + ", file: " + quoted(std::filesystem::absolute(f.file).lexically_normal().string()) +
           "}\n";
    }
    y += "  bounds: [" + point(d.bounds_min) + ", " + point(d.bounds_max) + "]\n";
  }
}

// agents.dynamics, written only for a model other than the default (a single-integrator run's
// scenario.yaml is that of before the models).
void dynamics_yaml(std::string& y, const DynamicsSpec& d) {
  if (d.type == DynamicsType::single_integrator) return;
  y += "  dynamics:\n    type: " + std::string(to_string(d.type)) + "\n";
  if (d.type == DynamicsType::unicycle) {
    if (d.max_speed) y += "    max_speed: " + num(*d.max_speed) + "\n";
    if (d.max_turn_rate) y += "    max_turn_rate: " + num(*d.max_turn_rate) + "\n";
    y += "    lookahead: " + num(d.lookahead) + "\n";
    if (d.headings.size() == 1) y += "    headings: " + num(d.headings[0]) + "\n";
    if (d.headings.size() > 1) {
      y += "    headings: [";
      for (std::size_t i = 0; i < d.headings.size(); ++i) y += (i ? ", " : "") + num(d.headings[i]);
      y += "]\n";
    }
  } else {
    if (d.max_accel) y += "    max_accel: " + num(*d.max_accel) + "\n";
    y += "    damping: " + num(d.damping) + "\n";
    if (!d.velocities.empty()) y += "    velocities: " + points(d.velocities) + "\n";
  }
}

void cost_yaml(std::string& y, const CostSpec& c) {
  y += "cost:\n  type: " + std::string(to_string(c.type)) + "\n";
  if (c.type == CostType::pnorm) y += "  p: " + num(c.p) + "\n";
  if (c.type == CostType::bistatic_radar) y += "  K: " + num(c.K) + "\n  pfa: " + num(c.pfa) + "\n";
}

void controller_yaml(std::string& y, const ControllerSpec& c) {
  y += "controller:\n  type: " + std::string(to_string(c.type)) + "\n  gain: " + num(c.gain) + "\n";
  if (c.max_speed) y += "  max_speed: " + num(*c.max_speed) + "\n";
  if (c.separation) {
    y += "  separation: {radius: " + num(c.separation->radius) + ", gain: " + num(c.separation->gain) + "}\n";
  }
  if (c.type == ControllerType::tracking) y += "  tracking_terms: " + std::to_string(c.tracking_terms) + "\n";
  y += "  mode: " + std::string(to_string(c.mode)) + "\n";
  if (c.mode == ControlMode::decentralised) y += "  neighbours: " + std::string(to_string(c.neighbours)) + "\n";
}

void integrator_yaml(std::string& y, const IntegratorSpec& in) {
  y += "integrator:\n  method: " + std::string(to_string(in.method)) + "\n  dt: " + num(in.dt) +
       "\n  t_end: " + num(in.t_end) + "\n  tolerance: " + num(in.tolerance) + "\n";
  if (in.stall_window > 0) {
    y += "  stall: {window: " + std::to_string(in.stall_window) + ", rel_change: " +
         num(in.stall_rel_change) + "}\n";
  }
}

void output_yaml(std::string& y, const OutputSpec& o) {
  y += "output:\n  dir: " + quoted(o.dir.string()) + "\n  every: " + std::to_string(o.every) +
       "\n  png: " + (o.png ? "true" : "false") + "\n  frames: " + (o.frames ? "true" : "false") +
       "\n  checkpoint: {every: " + std::to_string(o.checkpoint_every) + ", seconds: " +
       num(o.checkpoint_seconds) + "}\n";
  auto list = [](const std::vector<std::string>& v) {
    std::string out = "[";
    for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + v[i];
    return out + "]";
  };
  const FigureSpec& f = o.figure;
  y += "  formats: " + list(o.formats) + "\n  figure:\n    size: [" + std::to_string(f.width) + ", " +
       std::to_string(f.height) + "]\n    dpi: " + num(f.dpi) + "\n    layers: " + list(f.layers) +
       "\n    colour_map: " + f.colour_map + "\n    log_cost: " + (f.log_cost ? "true" : "false") +
       "\n    heat_map: " + f.heat_map + "\n";
  if (o.animation) {
    y += "  animation: {file: " + quoted(o.animation->file) + ", fps: " + std::to_string(o.animation->fps) +
         ", every: " + std::to_string(o.animation->every) + ", width: " + std::to_string(o.animation->width) + "}\n";
  }
}

// events, written only when there are some (a run without events has the scenario.yaml of before).
void events_yaml(std::string& y, const std::vector<EventSpec>& events) {
  if (events.empty()) return;
  y += "events:\n";
  for (const EventSpec& e : events) {
    y += "  - {t: " + num(e.t);
    if (!e.leave.empty()) {
      y += ", leave: [";
      for (std::size_t i = 0; i < e.leave.size(); ++i) y += (i ? ", " : "") + std::to_string(e.leave[i]);
      y += "]";
    }
    if (!e.arrive.empty()) y += ", arrive: " + points(e.arrive);
    y += "}\n";
  }
}

}  // namespace

std::string scenario_yaml(const Scenario& s) {
  std::string y = "# The scenario as run by hovcov " + std::string(config::version) + ", from " +
                  comment(s.source.string()) + "\n";
  for (const Override& o : s.overrides) y += "# with " + comment(o.origin) + "\n";
  y += "region:\n  polygon: " + points(s.region) + "\n";
  if (!s.holes.empty()) {
    y += "  holes:\n";
    for (const Points& h : s.holes) y += "    - " + points(h) + "\n";
  }
  y += "order: " + std::to_string(s.order) + "\n";
  if (s.agents.source == AgentSource::random) {
    y += "agents:\n  random: {count: " + std::to_string(s.agents.count) + ", seed: " +
         std::to_string(s.agents.seed) + "}\n";
  } else {
    y += "agents:\n  positions: " + points(s.agents.positions) + "\n";
  }
  dynamics_yaml(y, s.agents.dynamics);
  density_yaml(y, s.density);
  cost_yaml(y, s.cost);
  controller_yaml(y, s.controller);
  integrator_yaml(y, s.integrator);
  y += "quadrature:\n  tolerance: " + num(s.quadrature.tolerance) + "\n";
  output_yaml(y, s.output);
  events_yaml(y, s.events);
  return y;
}

}  // namespace hovcov::io
