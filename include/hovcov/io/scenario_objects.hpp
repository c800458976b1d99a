// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The library objects a loaded scenario describes: its density phi and its cost f.
///
/// `load_scenario` checks every key it can on its own; these functions build the objects and
/// report what only building them finds (a raster image that is missing or bad) and, for specs
/// made or changed in code, every library rejection (a negative weight, a covariance that is
/// not symmetric positive definite, p < 1, K <= 0, pfa outside (0, 1), radar with k != 2), at
/// the offending key's place in the scenario (the marks kept in DensitySpec / CostSpec):
///   - ScenarioError (exit 2) `FILE:LINE:COL: density.components[1].cov: ...`, for bad values
///     and for raster content that is not a usable image (corrupt, truncated, not PGM/PNG,
///     every pixel zero): `density.file: image 'PATH': ...`;
///   - ScenarioInputError, an IoError (exit 3), located the same way, when the raster file
///     cannot be read at all (missing, a directory, no permission): like an unreadable
///     scenario file, it is an input failure rather than a wrong value.
///
/// Usage (e.g. in a CLI command):
///   const io::Scenario s = io::load_scenario(path);
///   const std::unique_ptr<Density> phi = io::make_density(s);
///   const std::unique_ptr<CostFunction> f = io::make_cost(s);
///   coverage::evaluate(OrderKDiagram(s.agents.positions, s.region_polygon(), s.order), *phi, *f);
/// Both objects are immutable and safe to share between threads.
#include <filesystem>
#include <memory>

#include "hovcov/cost/cost_function.hpp"
#include "hovcov/density/density.hpp"
#include "hovcov/density/density_over_time.hpp"
#include "hovcov/io/error.hpp"
#include "hovcov/io/scenario.hpp"

namespace hovcov::io {

/// phi of `density:`: UniformDensity, GaussianMixture or RasterDensity (the image
/// `spec.file`, already resolved against the scenario's directory by the loader, spanning
/// `spec.bounds_min`..`spec.bounds_max`).
/// @param[in] spec           the scenario's density spec
/// @param[in] scenario_file  the scenario file, for the messages (Scenario::source)
/// @throws ScenarioError       a bad value or raster content (see the file comment)
/// @throws ScenarioInputError  the raster file cannot be read
std::unique_ptr<Density> make_density(const DensitySpec& spec,
                                      const std::filesystem::path& scenario_file);

/// f of `cost:` (hovcov::make_cost), checked against the order k.
/// @param[in] spec           the scenario's cost spec
/// @param[in] order          k; the cost must accept it (bistatic_radar: k = 2)
/// @param[in] scenario_file  the scenario file, for the messages (Scenario::source)
/// @throws ScenarioError  a bad parameter or an order the cost rejects (at `cost.type`)
std::unique_ptr<CostFunction> make_cost(const CostSpec& spec, int order,
                                        const std::filesystem::path& scenario_file);

/// A density that is zero over all of the region is a mistake (H = 0 everywhere: every layout
/// is "optimal" and a run would converge at t = 0): ScenarioError at `density.bounds` for a
/// raster (whose bounds most likely miss Q), else at `density`. For a raster (phi <= 1) a mass
/// below 1e-12 of Q's area counts as zero: the slivers that rounding leaves where an edge of Q
/// runs along a pixel boundary.
/// @param[in] scenario  the scenario
/// @param[in] mass      the integral of phi over Q (e.g. the sum of an evaluation's cell masses)
/// @throws ScenarioError  mass is not > 0
void check_density_mass(const Scenario& scenario, double mass);

/// phi(q, t) of `density:` when it moves (a gaussian_mixture with a component's `velocity` or
/// `waypoints`, or a raster_sequence: RasterSequence, each image read once), else null (then
/// make_density is the whole story). make_density gives phi at t = 0 of a density that moves
/// (what `partition` and `evaluate` use).
/// @throws ScenarioError  as make_density; waypoints whose weights are all zero at some time;
///         a frame's image that is broken or of another size than frames[0]'s (at its `file`)
/// @throws ScenarioInputError  a frame's image that cannot be read (exit 3, at its `file`)
std::unique_ptr<DensityOverTime> make_density_over_time(const DensitySpec& spec,
                                                        const std::filesystem::path& scenario_file);
/// make_density_over_time(scenario.density, scenario.source).
std::unique_ptr<DensityOverTime> make_density_over_time(const Scenario& scenario);

/// make_density(scenario.density, scenario.source).
std::unique_ptr<Density> make_density(const Scenario& scenario);
/// make_cost(scenario.cost, scenario.order, scenario.source).
std::unique_ptr<CostFunction> make_cost(const Scenario& scenario);

}  // namespace hovcov::io
