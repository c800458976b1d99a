// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// RasterGrid: a piecewise-constant field on an axis-aligned rectangle of pixels.
///
/// `height` rows by `width` columns of values, row-major, row 0 at the top (largest y), over the
/// rectangle `lower`..`upper`. Pixel (row, col) is
///   x in [x_edge(col), x_edge(col+1)],  y in [y_edge(row+1), y_edge(row)],
/// with x_edge(0) = lower.x, x_edge(width) = upper.x exactly, y_edge(0) = upper.y,
/// y_edge(height) = lower.y exactly. A plain value: validation happens in `RasterDensity`.
#include <algorithm>
#include <cstddef>
#include <vector>

#include "hovcov/geometry/vec2.hpp"

namespace hovcov {

/// The pixels of a raster density (see the file comment); no exceptions, no checks.
struct RasterGrid {
  int width = 0;                   ///< columns
  int height = 0;                  ///< rows
  Vec2 lower = Vec2::Zero();       ///< (x_min, y_min)
  Vec2 upper = Vec2::Zero();       ///< (x_max, y_max)
  std::vector<double> values;      ///< height*width, values[row * width + col]

  /// The value of pixel (row, col); no bounds check.
  double at(int row, int col) const {
    return values[static_cast<std::size_t>(row) * static_cast<std::size_t>(width) +
                  static_cast<std::size_t>(col)];
  }
  /// Left edge of column `col` (0..width).
  double x_edge(int col) const {
    return col >= width ? upper.x() : lower.x() + (upper.x() - lower.x()) * col / width;
  }
  /// Top edge of row `row` (0..height); y decreases with the row.
  double y_edge(int row) const {
    return row >= height ? lower.y() : upper.y() - (upper.y() - lower.y()) * row / height;
  }
  /// The value of the pixel holding q; 0 outside the rectangle. A point on an edge between two
  /// pixels reads the one to its right and below (the last column and row hold their far edges).
  double value_at(const Vec2& q) const {
    if (!(q.x() >= lower.x() && q.x() <= upper.x() && q.y() >= lower.y() && q.y() <= upper.y())) return 0.0;
    const int col = std::min(width - 1, static_cast<int>((q.x() - lower.x()) / (upper.x() - lower.x()) * width));
    const int row = std::min(height - 1, static_cast<int>((upper.y() - q.y()) / (upper.y() - lower.y()) * height));
    return at(std::max(row, 0), std::max(col, 0));
  }
  /// Area of one pixel (region units squared).
  double pixel_area() const {
    return (upper.x() - lower.x()) / width * ((upper.y() - lower.y()) / height);
  }
};

}  // namespace hovcov
