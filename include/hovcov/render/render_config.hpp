#pragma once
/// @file
/// Limits and fixed choices of hovcov::render in one place.

namespace hovcov::render::config {

/// Largest image side accepted (OSMesa's largest viewport; see `FigureStyle::supersample` for how
/// the supersampled canvas is kept within it).
inline constexpr int max_image_side = 16384;
/// Largest supersampling factor accepted.
inline constexpr int max_supersample = 8;
/// The pixel size the style's lengths refer to: lengths scale with min(width, height) / this.
inline constexpr double reference_side = 1024.0;
/// Density shading: samples per side of the grid of phi values over the region's bounding box.
inline constexpr int density_samples = 256;

}  // namespace hovcov::render::config
