// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The scenario's `output.figure`, `output.formats` and `output.animation` as the renderer's
/// values, shared by partition, run and animate.
#include <vector>

#include "hovcov/cost/cost_function.hpp"
#include "hovcov/io/scenario.hpp"
#include "hovcov/render/figures.hpp"
#include "hovcov/render/run_animation.hpp"

namespace hovcov::cli {

/// The style of `output.figure` (size, dpi, layers, colour map).
render::FigureStyle figure_style(const io::FigureSpec& spec);
/// `output.formats` as formats.
std::vector<render::FigureFormat> figure_formats(const io::OutputSpec& spec);
/// The heat map's field at `positions` when `output.figure.heat_map` is `cost` (P_D for the
/// bistatic radar, f(q) otherwise), for grids of render::config::density_samples a side.
render::ScalarField cost_field(const io::Scenario& scenario, const CostFunction& cost, const Points& positions);
/// What animation frames show: the density's heat map (unless uniform; phi at each frame's
/// time when `moving` is not null) or the cost's field.
render::AnimationContent animation_content(const io::Scenario& scenario, const Density& density,
                                           const CostFunction& cost, const DensityOverTime* moving);

}  // namespace hovcov::cli
