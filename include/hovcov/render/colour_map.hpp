// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Colour maps for heat maps and colour bars: matplotlib's perceptual maps (256 levels) and a grey
/// ramp. Pure functions, safe from any thread.
#include <string>

#include "hovcov/render/image.hpp"

namespace hovcov::render {

/// The colour maps by name (the YAML key `output.figure.colour_map`).
enum class ColourMap { viridis, magma, inferno, plasma, cividis, greys };

/// @param map  the colour map.
/// @param v    the value in [0, 1] (clamped; NaN is 0), low to high.
/// @return the colour of the nearest of the map's 256 levels.
Rgb colour_at(ColourMap map, double v);

/// @param name  "viridis", "magma", "inferno", "plasma", "cividis" or "greys".
/// @return the map.
/// @throws InvalidInput  naming the accepted names, for any other.
ColourMap parse_colour_map(const std::string& name);

}  // namespace hovcov::render
