// SPDX-License-Identifier: GPL-3.0-or-later
#include "hovcov/density/raster_density.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "hovcov/error.hpp"

namespace hovcov {
namespace {

std::string point_text(const Vec2& p) {
  std::ostringstream s;
  s.precision(17);
  s << "[" << p.x() << ", " << p.y() << "]";
  return s.str();
}

RasterGrid grid_from_image(const GreyImage& image, const Vec2& lower, const Vec2& upper) {
  RasterGrid g;
  g.width = image.width;
  g.height = image.height;
  g.lower = lower;
  g.upper = upper;
  g.values.resize(image.samples.size());
  const double maxval = image.maxval;
  std::transform(image.samples.begin(), image.samples.end(), g.values.begin(),
                 [&](std::uint16_t s) { return s / maxval; });
  return g;
}

void validate(const RasterGrid& g, const std::string& where) {
  if (!g.lower.allFinite() || !g.upper.allFinite() || !(g.lower.x() < g.upper.x()) ||
      !(g.lower.y() < g.upper.y()))
    throw InvalidInput(where + "bounds " + point_text(g.lower) + ".." + point_text(g.upper) +
                       " must be finite with lower < upper in x and y");
  if (g.width <= 0 || g.height <= 0 ||
      g.values.size() != static_cast<std::size_t>(g.width) * static_cast<std::size_t>(g.height))
    throw InvalidInput(where + "grid of " + std::to_string(g.width) + " by " +
                       std::to_string(g.height) + " pixels has " + std::to_string(g.values.size()) +
                       " values");
  bool any = false;
  for (std::size_t i = 0; i < g.values.size(); ++i) {
    const double v = g.values[i];
    if (!std::isfinite(v) || v < 0)
      throw InvalidInput(where + "value " + std::to_string(v) + " at row " +
                         std::to_string(i / g.width) + ", column " + std::to_string(i % g.width) +
                         " is not a finite value >= 0");
    any = any || v > 0;
  }
  if (!any) throw InvalidInput(where + "every pixel is zero (the density would vanish)");
}

}  // namespace

RasterDensity::RasterDensity(RasterGrid grid) : grid_(std::move(grid)) {
  validate(grid_, "raster density: ");
  sums_ = std::make_shared<const RasterRowSums>(hovcov::raster_row_sums(grid_));
}

RasterDensity::RasterDensity(const GreyImage& image, const Vec2& lower, const Vec2& upper)
    : grid_(grid_from_image(image, lower, upper)) {
  validate(grid_, "raster density: ");
  sums_ = std::make_shared<const RasterRowSums>(hovcov::raster_row_sums(grid_));
}

RasterDensity RasterDensity::from_file(const std::filesystem::path& path, const Vec2& lower,
                                       const Vec2& upper) {
  RasterGrid g;
  g.lower = lower;
  g.upper = upper;
  g.width = g.height = 1;
  g.values = {1.0};
  validate(g, "raster density '" + path.string() + "': ");  // bounds first, before reading
  const GreyImage image = read_grey_image(path);
  RasterGrid grid = grid_from_image(image, lower, upper);
  validate(grid, "raster density '" + path.string() + "': ");
  return RasterDensity(std::move(grid));
}

double RasterDensity::value(const Vec2& q) const { return grid_.value_at(q); }

}  // namespace hovcov
