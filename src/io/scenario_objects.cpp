// SPDX-License-Identifier: GPL-3.0-or-later
#include "hovcov/io/scenario_objects.hpp"

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "hovcov/cost/make_cost.hpp"
#include "hovcov/density/gaussian_mixture.hpp"
#include "hovcov/density/grey_image.hpp"
#include "hovcov/density/raster_density.hpp"
#include "hovcov/density/raster_sequence.hpp"
#include "hovcov/density/uniform_density.hpp"
#include "hovcov/error.hpp"

namespace hovcov::io {
namespace {

[[noreturn]] void fail(const std::filesystem::path& file, const SourceMark& mark,
                       const std::string& message) {
  if (!mark.origin.empty()) throw ScenarioError(mark.origin, message);  // from an override
  throw ScenarioError(file.string(), mark.line, mark.column, message);
}

std::string text(double x) {
  std::ostringstream s;
  s.precision(17);
  s << x;
  return s.str();
}

// The library's message without its own prefix ("gaussian_mixture: component 0: ..."), which the
// key path replaces.
std::string reason(const InvalidInput& e, const std::string& prefix) {
  std::string m = e.what();
  if (m.rfind(prefix, 0) == 0) m.erase(0, prefix.size());
  return m;
}

std::unique_ptr<Density> make_mixture(const DensitySpec& spec, const std::filesystem::path& file) {
  if (spec.components.empty()) {
    fail(file, spec.components_mark, "density.components: needs at least one component");
  }
  std::vector<hovcov::GaussianComponent> components;
  for (std::size_t c = 0; c < spec.components.size(); ++c) {
    const GaussianComponent& g = spec.components[c];
    const std::string key = "density.components[" + std::to_string(c) + "]";
    if (!std::isfinite(g.weight) || g.weight < 0.0) {
      fail(file, g.weight_mark,
           key + ".weight: must be a finite number >= 0 (got " + text(g.weight) + ")");
    }
    if (!g.mean.allFinite()) fail(file, g.mean_mark, key + ".mean: must be finite");
    // The library's own test of the covariance (its symmetry tolerance, positive definiteness),
    // on this component alone so that the key can be named.
    try {
      const GaussianMixture one({hovcov::GaussianComponent{1.0, g.mean, g.cov}});
    } catch (const InvalidInput& e) {
      fail(file, g.cov_mark, key + ".cov: " + reason(e, "gaussian_mixture: component 0: "));
    }
    components.push_back(hovcov::GaussianComponent{g.weight, g.mean, g.cov});
  }
  try {
    return std::make_unique<GaussianMixture>(std::move(components));
  } catch (const InvalidInput& e) {  // every weight zero
    fail(file, spec.components_mark, "density.components: " + reason(e, "gaussian_mixture: "));
  }
}

// The moving mixture of components that move (velocity or waypoints).
std::unique_ptr<DensityOverTime> make_moving_mixture(const DensitySpec& spec, const std::filesystem::path& file) {
  std::vector<MovingGaussianComponent> components;
  for (const GaussianComponent& g : spec.components) {
    MovingGaussianComponent m;
    m.start = hovcov::GaussianComponent{g.weight, g.mean, g.cov};
    m.velocity = g.velocity;
    for (const WaypointSpec& w : g.waypoints) m.waypoints.push_back(GaussianWaypoint{w.t, w.mean, w.weight});
    components.push_back(std::move(m));
  }
  try {
    return std::make_unique<MovingGaussianMixture>(std::move(components));
  } catch (const InvalidInput& e) {
    fail(file, spec.components_mark, "density.components: " + reason(e, "gaussian_mixture: "));
  }
}

std::unique_ptr<Density> make_raster(const DensitySpec& spec, const std::filesystem::path& file) {
  if (spec.file.empty()) fail(file, spec.mark, "density.file: required key is missing (type raster)");
  const Vec2& lo = spec.bounds_min;
  const Vec2& hi = spec.bounds_max;
  if (!lo.allFinite() || !hi.allFinite() || !(lo.x() < hi.x()) || !(lo.y() < hi.y())) {
    fail(file, spec.bounds_mark,
         "density.bounds: must be [[xmin, ymin], [xmax, ymax]] with xmin < xmax and ymin < ymax");
  }
  try {
    return std::make_unique<RasterDensity>(RasterDensity::from_file(spec.file, lo, hi));
  } catch (const FileReadError& e) {
    const SourceMark& m = spec.file_mark;
    throw ScenarioInputError(spec.file.string(), m.origin.empty() ? file.string() : m.origin,
                             m.origin.empty() ? m.line : 0, m.origin.empty() ? m.column : 0,
                             std::string("density.file: ") + e.what());
  } catch (const InvalidInput& e) {
    fail(file, spec.file_mark, std::string("density.file: ") + e.what());
  }
}

// The raster sequence of density.frames: every image read once; errors at the frame's file (a
// file that cannot be read: ScenarioInputError, exit 3).
std::unique_ptr<RasterSequence> make_raster_sequence(const DensitySpec& spec, const std::filesystem::path& file) {
  if (spec.frames.size() < 2) fail(file, spec.frames_mark, "density.frames: needs at least 2 frames");
  const Vec2& lo = spec.bounds_min;
  const Vec2& hi = spec.bounds_max;
  if (!lo.allFinite() || !hi.allFinite() || !(lo.x() < hi.x()) || !(lo.y() < hi.y())) {
    fail(file, spec.bounds_mark,
         "density.bounds: must be [[xmin, ymin], [xmax, ymax]] with xmin < xmax and ymin < ymax");
  }
  std::vector<RasterFrame> frames;
  for (std::size_t j = 0; j < spec.frames.size(); ++j) {
    const RasterFrameSpec& f = spec.frames[j];
    const std::string key = "density.frames[" + std::to_string(j) + "].file: ";
    const SourceMark& m = f.file_mark;
    try {
      frames.push_back({f.t, RasterDensity::from_file(f.file, lo, hi).grid()});
    } catch (const FileReadError& e) {
      throw ScenarioInputError(f.file.string(), m.origin.empty() ? file.string() : m.origin,
                               m.origin.empty() ? m.line : 0, m.origin.empty() ? m.column : 0, key + e.what());
    } catch (const InvalidInput& e) {
      fail(file, m, key + e.what());
    }
    const RasterGrid& first = frames.front().grid;
    const RasterGrid& g = frames.back().grid;
    if (g.width != first.width || g.height != first.height) {
      fail(file, m, key + "the image is " + std::to_string(g.width) + "x" + std::to_string(g.height) +
                        " pixels, frames[0]'s is " + std::to_string(first.width) + "x" + std::to_string(first.height));
    }
  }
  try {
    return std::make_unique<RasterSequence>(std::move(frames));
  } catch (const InvalidInput& e) {  // times (checked by the loader already)
    fail(file, spec.frames_mark, std::string("density.frames: ") + e.what());
  }
}

}  // namespace

std::unique_ptr<Density> make_density(const DensitySpec& spec,
                                      const std::filesystem::path& scenario_file) {
  switch (spec.type) {
    case DensityType::uniform:
      return std::make_unique<UniformDensity>();
    case DensityType::gaussian_mixture: {
      std::unique_ptr<Density> still = make_mixture(spec, scenario_file);
      // A mixture that moves: phi at t = 0.
      if (const auto moving = make_density_over_time(spec, scenario_file)) {
        return std::make_unique<GaussianMixture>(
            static_cast<const MovingGaussianMixture&>(*moving).components_at(0.0));
      }
      return still;
    }
    case DensityType::raster:
      return make_raster(spec, scenario_file);
    case DensityType::raster_sequence:  // phi at t = 0
      return std::make_unique<RasterDensity>(
          static_cast<const RasterDensity&>(*make_raster_sequence(spec, scenario_file)->at(0.0)));
  }
  fail(scenario_file, spec.type_mark, "density.type: unknown value");
}

std::unique_ptr<DensityOverTime> make_density_over_time(const DensitySpec& spec,
                                                        const std::filesystem::path& scenario_file) {
  if (spec.type == DensityType::raster_sequence) return make_raster_sequence(spec, scenario_file);
  if (spec.type != DensityType::gaussian_mixture) return nullptr;
  bool moves = false;
  for (const GaussianComponent& g : spec.components) moves = moves || g.moves();
  if (!moves) return nullptr;
  (void)make_mixture(spec, scenario_file);  // the static checks, at their keys
  return make_moving_mixture(spec, scenario_file);
}

std::unique_ptr<DensityOverTime> make_density_over_time(const Scenario& scenario) {
  return make_density_over_time(scenario.density, scenario.source);
}

std::unique_ptr<CostFunction> make_cost(const CostSpec& spec, int order,
                                        const std::filesystem::path& scenario_file) {
  hovcov::CostSpec lib;
  lib.type = std::string(to_string(spec.type));
  // The parameter the library would reject, named by its key.
  SourceMark blame = spec.type_mark;
  std::string key = "cost.type";
  if (spec.type == CostType::pnorm) {
    if (!(spec.p >= 1.0) || !std::isfinite(spec.p)) {
      fail(scenario_file, spec.p_mark, "cost.p: must be a finite number >= 1 (got " + text(spec.p) + ")");
    }
    lib.p = spec.p;
    blame = spec.p_mark;
    key = "cost.p";
  }
  if (spec.type == CostType::bistatic_radar) {
    if (!(spec.K > 0.0) || !std::isfinite(spec.K)) {
      fail(scenario_file, spec.K_mark, "cost.K: must be a finite positive number (got " + text(spec.K) + ")");
    }
    if (!(spec.pfa > 0.0 && spec.pfa < 1.0)) {
      fail(scenario_file, spec.pfa_mark,
           "cost.pfa: must be a probability in (0, 1) (got " + text(spec.pfa) + ")");
    }
    lib.K = spec.K;
    lib.pfa = spec.pfa;
  }
  std::unique_ptr<CostFunction> cost;
  try {
    cost = hovcov::make_cost(lib);
  } catch (const InvalidInput& e) {
    fail(scenario_file, blame, key + ": " + e.what());
  }
  try {
    cost->check_order(order);
  } catch (const InvalidInput& e) {
    fail(scenario_file, spec.type_mark, "cost.type: " + std::string(e.what()));
  }
  return cost;
}

void check_density_mass(const Scenario& scenario, double mass) {
  const DensitySpec& d = scenario.density;
  // A raster's phi is at most 1; clipping its pixels at an edge of Q that runs along a pixel
  // boundary leaves slivers of rounding size, so "zero" is below 1e-12 of Q's area there.
  const double area = scenario.region_shape().area();
  const bool raster = d.type == DensityType::raster || d.type == DensityType::raster_sequence;
  const double zero = raster ? 1e-12 * area : 0.0;
  if (mass > zero) return;
  if (raster) {
    fail(scenario.source, d.bounds_mark,
         "density.bounds: phi is zero over all of the region (the image spans [" + text(d.bounds_min.x()) +
             ", " + text(d.bounds_max.x()) + "] x [" + text(d.bounds_min.y()) + ", " + text(d.bounds_max.y()) +
             "]; phi = 0 outside it and on its black pixels)");
  }
  fail(scenario.source, d.mark, "density: phi is zero over all of the region");
}

std::unique_ptr<Density> make_density(const Scenario& scenario) {
  return make_density(scenario.density, scenario.source);
}

std::unique_ptr<CostFunction> make_cost(const Scenario& scenario) {
  return make_cost(scenario.cost, scenario.order, scenario.source);
}

}  // namespace hovcov::io
