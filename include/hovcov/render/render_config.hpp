// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Limits and fixed choices of hovcov::render in one place (compile-time constants; safe to read
/// from any thread).

namespace hovcov::render::config {

/// Largest image side accepted, in pixels (OSMesa's largest viewport; see
/// `FigureStyle::supersample` for how the supersampled canvas is kept within it).
inline constexpr int max_image_side = 16384;
/// Largest supersampling factor per axis accepted.
inline constexpr int max_supersample = 8;
/// The picture side, in pixels, that the style's lengths refer to: lengths scale with
/// min(width, height) / this.
inline constexpr double reference_side = 1024.0;
/// Density shading: samples per side of the grid of phi values over the region's bounding box.
inline constexpr int density_samples = 256;

}  // namespace hovcov::render::config
