// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Scenario: everything a scenario YAML file says (docs/scenario-reference.md), as plain
/// values. `load_scenario` (scenario_loader.hpp) fills and validates it; defaults below are the
/// documented ones and apply to keys the file leaves out. Every key with its meaning:
/// docs/scenario-reference.md. Plain values: no exceptions, no shared state.
#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hovcov/geometry/convex_polygon.hpp"
#include "hovcov/geometry/region.hpp"
#include "hovcov/geometry/vec2.hpp"

namespace hovcov::io {

/// Where a value stands in the scenario file (1-based line and column), kept so that checks made
/// after loading (io/scenario_objects.hpp: building the density and cost) can report the key's
/// place. A key the file leaves out has the place of its enclosing mapping (1:1 when that is
/// missing too).
struct SourceMark {
  int line = 1;    ///< 1-based
  int column = 1;  ///< 1-based
  /// Non-empty when the value came from an override (Override::origin, e.g. `--set cost.p=0.5`):
  /// messages are then located there instead of in the file.
  std::string origin;
};

/// How the initial agent positions were given.
enum class AgentSource { positions, random, file };

/// `agents.dynamics.type` (control/agent_dynamics.hpp).
enum class DynamicsType { single_integrator, unicycle, double_integrator };

/// `agents.dynamics:` the agent model (default single integrator). A limit left out is none.
struct DynamicsSpec {
  DynamicsType type = DynamicsType::single_integrator;  ///< `agents.dynamics.type`
  std::optional<double> max_speed;      ///< unicycle: |v| limit, > 0
  std::optional<double> max_turn_rate;  ///< unicycle: |omega| limit, > 0
  double lookahead = 0.05;              ///< unicycle: the controlled point's distance ahead, > 0
  std::vector<double> headings;         ///< unicycle: initial theta (radians): none, one, or n
  std::optional<double> max_accel;      ///< double integrator: |u| limit, > 0
  double damping = 1.0;                 ///< double integrator: >= 0
  Points velocities;                    ///< double integrator: initial velocities, none or n
};

/// `agents:` either explicit `positions`, `random: {count, seed}` (uniform in the region, see
/// random_agents.hpp) or `file: positions.csv` (header x,y, see positions_csv.hpp). `positions`
/// always holds the initial positions (n by 2), inside the region.
struct AgentsSpec {
  AgentSource source = AgentSource::positions;  ///< which form the file used
  std::uint64_t count = 0;  ///< random: number of agents (= positions.size())
  std::uint64_t seed = 0;   ///< random: generator seed
  Points positions;         ///< n by 2 initial positions, inside the region
  std::filesystem::path file;  ///< file: the CSV (resolved against the scenario's directory)
  DynamicsSpec dynamics;       ///< `agents.dynamics`
};

/// `density.type`.
enum class DensityType { uniform, gaussian_mixture, raster, raster_sequence };
/// `density.frames[j]` of a raster sequence: an image and its time.
struct RasterFrameSpec {
  double t = 0.0;              ///< strictly increasing along the frames
  std::filesystem::path file;  ///< resolved against the scenario file's directory
  SourceMark file_mark;        ///< `file`
};

/// `density.components[i].waypoints[j]`: where the component's mean is at time t.
struct WaypointSpec {
  double t = 0.0;            ///< increasing along the list
  Vec2 mean = Vec2::Zero();  ///< the mean at t
  double weight = 1.0;       ///< the weight at t (default: the component's weight)
};

/// One term `weight * N(q; mean, cov)` of a Gaussian mixture; its mean may move
/// (density/density_over_time.hpp): at constant `velocity`, or along `waypoints`.
struct GaussianComponent {
  double weight = 1.0;                                  ///< > 0
  Vec2 mean = Vec2::Zero();                             ///< region units
  Eigen::Matrix2d cov = Eigen::Matrix2d::Identity();  ///< symmetric positive definite
  SourceMark mark;         ///< the component `{weight, mean, cov}` itself
  SourceMark weight_mark;  ///< `weight` (the component's mark when defaulted)
  SourceMark mean_mark;    ///< `mean`
  SourceMark cov_mark;     ///< `cov`
  Vec2 velocity = Vec2::Zero();         ///< `velocity`: dm/dt, region units per time unit
  std::vector<WaypointSpec> waypoints;  ///< `waypoints`: none, or >= 2 with increasing t
  /// True when the mean or weight changes in time.
  bool moves() const { return !velocity.isZero(0.0) || !waypoints.empty(); }
};

/// `density:` (default uniform, phi = 1).
struct DensitySpec {
  DensityType type = DensityType::uniform;    ///< `density.type`
  std::vector<GaussianComponent> components;  ///< gaussian_mixture: at least one
  /// raster: the image file, resolved against the scenario file's directory (empty if not given).
  std::filesystem::path file;
  /// raster: where the image lies, [lower-left, upper-right]; default the region's bounding box.
  Vec2 bounds_min = Vec2::Zero();  ///< lower-left corner (region units)
  Vec2 bounds_max = Vec2::Ones();   ///< upper-right corner
  SourceMark mark;             ///< the `density:` value (1:1 when the key is missing)
  SourceMark type_mark;        ///< `density.type`
  SourceMark components_mark;  ///< `density.components`
  SourceMark file_mark;        ///< `density.file`
  SourceMark bounds_mark;      ///< `density.bounds`
  /// raster_sequence: the frames (>= 2), phi linear in time between them.
  std::vector<RasterFrameSpec> frames;
  SourceMark frames_mark;      ///< `density.frames`
};

/// `cost.type`.
enum class CostType { sum_sq, sum, pnorm, max, bistatic_radar };

/// `cost:` (docs/mathematics.md, "Cost").
struct CostSpec {
  CostType type = CostType::sum_sq;  ///< `cost.type`
  double p = 4.0;      ///< pnorm exponent, >= 1
  double K = 1.0e-3;   ///< bistatic_radar: SNR constant, > 0
  double pfa = 1.0e-4; ///< bistatic_radar: false-alarm probability, in (0, 1)
  SourceMark mark;      ///< the `cost:` value (1:1 when the key is missing)
  SourceMark type_mark; ///< `cost.type`
  SourceMark p_mark;    ///< `cost.p`
  SourceMark K_mark;    ///< `cost.K`
  SourceMark pfa_mark;  ///< `cost.pfa`
};

/// `controller.type`.
enum class ControllerType { gradient, centroid, tracking };

/// `controller.separation:` the anti-collocation term.
struct SeparationSpec {
  double radius = 0.05;  ///< > 0
  double gain = 1.0;     ///< >= 0
};

/// `controller.mode`: who computes the velocities (control/simulation.hpp, "Decentralised mode").
enum class ControlMode { centralised, decentralised };

/// `controller.neighbours`: the neighbour set of an agent in decentralised mode.
enum class NeighbourSet { two_hop, paper };

/// `controller:` (docs/mathematics.md, "Control laws").
struct ControllerSpec {
  ControllerType type = ControllerType::gradient;  ///< `controller.type`
  double gain = 1.0;                        ///< kappa or K, > 0
  std::optional<double> max_speed;          ///< saturation, > 0; none = unsaturated
  std::optional<SeparationSpec> separation; ///< none = no separation term
  ControlMode mode = ControlMode::centralised;     ///< `controller.mode`
  NeighbourSet neighbours = NeighbourSet::two_hop; ///< `controller.neighbours` (decentralised)
  int tracking_terms = 0;  ///< `controller.tracking_terms` (type tracking): Neumann terms, 0..8
};

/// `integrator.method`.
enum class IntegratorMethod { euler, rk4, dopri5 };

/// `integrator:`.
struct IntegratorSpec {
  IntegratorMethod method = IntegratorMethod::rk4;  ///< `integrator.method`
  double dt = 0.05;          ///< step (initial step for dopri5), > 0
  double t_end = 50.0;       ///< > 0
  double tolerance = 1.0e-8; ///< dopri5 error tolerance; stop when max |dp/dt| < it; > 0
  /// `integrator.stall: {window, rel_change}`: also stop when H changed by at most
  /// rel_change |H| over `window` steps; window 0 (the default) = rule off.
  long stall_window = 0;
  double stall_rel_change = 0.0;  ///< >= 0
};

/// `quadrature:` the coverage integrals' accuracy.
struct QuadratureSpec {
  double tolerance = 1.0e-10;  ///< relative accuracy of the adaptive quadrature, > 0
};

/// `output.figure:` how the figures are drawn (docs/scenario-reference.md, "Figures").
struct FigureSpec {
  int width = 1024;    ///< pixels, 1..16384 (`size: [w, h]`, or `size_inches` times `dpi`)
  int height = 0;      ///< pixels, 0..16384; 0: from the aspect of Q's bounding box
  double dpi = 100.0;  ///< > 0; pixels per inch of `size_inches`, and the vector files' scale
  /// The layers drawn (`layers: [...]`), in the order of `figure_layer_names`.
  std::vector<std::string> layers{"cells", "agents", "heat_map", "colour_bar", "axes", "title", "obstacles"};
  std::string colour_map = "viridis";  ///< one of `colour_map_names`
  bool log_cost = false;               ///< logarithmic H axis in cost.*
  std::string heat_map = "density";    ///< `density` or `cost` (the field f(q); P_D for the radar)
};
/// `output.animation:` a video of the run (written into the run directory).
struct AnimationSpec {
  std::string file;   ///< a plain file name ending in .mp4 or .gif
  int fps = 25;       ///< 1..120
  int every = 1;      ///< a frame every N-th written step (and the last), >= 1
  int width = 800;    ///< frame width in pixels, 16..4096 (height from the aspect)
};
/// The layer names `output.figure.layers` accepts.
inline const std::vector<std::string>& figure_layer_names() {
  static const std::vector<std::string> names{"cells",      "agents", "numbers", "heat_map",
                                              "colour_bar", "axes",   "title",   "obstacles"};
  return names;
}
/// The colour map names `output.figure.colour_map` accepts (hovcov/render/colour_map.hpp).
inline const std::vector<std::string>& colour_map_names() {
  static const std::vector<std::string> names{"viridis", "magma", "inferno", "plasma", "cividis", "greys"};
  return names;
}

/// `output:` of `hovcov-sim run`.
struct OutputSpec {
  /// As written in the file (not resolved): an output location is relative to the working
  /// directory, like a command-line path. Default `out/<scenario file stem>`.
  std::filesystem::path dir;
  int every = 1;        ///< write every N-th step, >= 1
  bool png = true;      ///< write the four Fig. 4 pictures
  bool frames = false;  ///< write frames/frame_NNNNN.png every written step
  std::vector<std::string> formats{"png"};  ///< the four figures in each of png, svg, pdf
  FigureSpec figure;                        ///< `figure:`
  std::optional<AnimationSpec> animation;   ///< `animation:`; none by default
  long checkpoint_every = 100;      ///< steps between checkpoints, >= 1
  double checkpoint_seconds = 5.0;  ///< and at most this much wall time between them, > 0
};

/// `events[i]`: at time t the agents `leave` stop and leave the team, then agents appear at the
/// points `arrive` (control/events.hpp). Ids: the initial agents are 0..n-1, each arrival takes
/// the next unused id (n, n+1, ...) in file order.
struct EventSpec {
  double t = 0.0;           ///< in [0, integrator.t_end], increasing along the list
  std::vector<int> leave;   ///< ids of agents present before the event, each leaving once
  Points arrive;            ///< inside the region (not in an obstacle)
  SourceMark mark;          ///< the event `{t, leave, arrive}` itself
};
/// One `--set KEY=VALUE` (or `--grid`, `--seed`) override, applied to the file before validation.
struct Override {
  std::string key;    ///< dotted key path, e.g. `controller.gain`
  std::string value;  ///< YAML text of the value, e.g. `2.5` or `{radius: 0.1}`
  /// Where it came from, for messages: e.g. `--set controller.gain=2.5`.
  std::string origin;
};

/// A whole scenario file, loaded and validated (see the file comment).
struct Scenario {
  /// The scenario file as given to `load_scenario` (used in messages and summary.json).
  std::filesystem::path source;
  /// The region Q's outer ring, counter-clockwise: as cleaned by ConvexPolygon when Q is
  /// convex without holes, else by Region (`region.polygon` may then be any simple polygon).
  Points region;
  /// `region.holes`: the obstacles' rings, clockwise as cleaned by Region; empty for none.
  std::vector<Points> holes;
  int order = 1;  ///< k, 1 <= k <= n - 1
  AgentsSpec agents;          ///< `agents:`
  DensitySpec density;        ///< `density:`
  CostSpec cost;              ///< `cost:`
  ControllerSpec controller;  ///< `controller:`
  IntegratorSpec integrator;  ///< `integrator:`
  QuadratureSpec quadrature;  ///< `quadrature:`
  OutputSpec output;          ///< `output:`
  std::vector<EventSpec> events;  ///< `events:` agents that leave or arrive; none by default
  std::vector<Override> overrides;  ///< the overrides applied (in order), for provenance

  /// n, the number of agents.
  int num_agents() const { return static_cast<int>(agents.positions.size()); }
  /// The region as a ConvexPolygon (re-validated; throws InvalidInput for a Q that is not
  /// convex: use region_shape()).
  ConvexPolygon region_polygon() const { return ConvexPolygon(region); }
  /// The region with its holes (re-validated; cannot fail for a loaded scenario).
  Region region_shape() const { return Region(region, holes); }
};

/// The names used in scenario files, e.g. to_string(CostType::sum_sq) == "sum_sq".
std::string_view to_string(AgentSource v);
/// The scenario file's name of the value.
std::string_view to_string(DensityType v);
/// The scenario file's name of the value.
std::string_view to_string(CostType v);
/// The scenario file's name of the value.
std::string_view to_string(ControllerType v);
/// The scenario file's name of the value.
std::string_view to_string(IntegratorMethod v);
/// The scenario file's name of the value.
std::string_view to_string(ControlMode v);
/// The scenario file's name of the value.
std::string_view to_string(NeighbourSet v);
/// The scenario file's name of the value.
std::string_view to_string(DynamicsType v);

}  // namespace hovcov::io
