// SPDX-License-Identifier: GPL-3.0-or-later
// Images with times, linear in time between them (raster_sequence.hpp).
#include "hovcov/density/raster_sequence.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "hovcov/error.hpp"

namespace hovcov {
namespace {

std::string size_text(const RasterGrid& g) { return std::to_string(g.width) + "x" + std::to_string(g.height); }

}  // namespace

RasterSequence::RasterSequence(std::vector<RasterFrame> frames) {
  if (frames.size() < 2) {
    throw InvalidInput("raster sequence: needs at least 2 frames (got " + std::to_string(frames.size()) + ")");
  }
  for (std::size_t j = 0; j < frames.size(); ++j) {
    const std::string where = "raster sequence: frame " + std::to_string(j) + ": ";
    const RasterFrame& f = frames[j];
    if (!std::isfinite(f.t)) throw InvalidInput(where + "time is not finite");
    if (j > 0 && !(f.t > times_.back())) throw InvalidInput(where + "time is not after the previous frame's");
    const RasterGrid& first = frames[0].grid;
    if (j > 0 && (f.grid.width != first.width || f.grid.height != first.height)) {
      throw InvalidInput(where + "image is " + size_text(f.grid) + " pixels, frame 0's is " + size_text(first));
    }
    if (j > 0 && (f.grid.lower != first.lower || f.grid.upper != first.upper)) {
      throw InvalidInput(where + "bounds differ from frame 0's");
    }
    try {
      frames_.push_back(std::make_shared<const RasterDensity>(f.grid));
    } catch (const InvalidInput& e) {
      throw InvalidInput(where + e.what());
    }
    times_.push_back(f.t);
  }
  zero_ = frames_[0]->grid();
  std::fill(zero_.values.begin(), zero_.values.end(), 0.0);
  for (std::size_t j = 0; j + 1 < frames_.size(); ++j) {
    RasterGrid r = zero_;
    const double dt = times_[j + 1] - times_[j];
    const std::vector<double>& a = frames_[j]->grid().values;
    const std::vector<double>& b = frames_[j + 1]->grid().values;
    for (std::size_t p = 0; p < r.values.size(); ++p) r.values[p] = (b[p] - a[p]) / dt;
    rates_.push_back(std::move(r));
  }
}

int RasterSequence::segment(double t) const {
  if (!(t >= times_.front())) return -1;  // NaN too: held at the first frame
  const auto it = std::upper_bound(times_.begin(), times_.end(), t);
  return static_cast<int>(it - times_.begin()) - 1;
}

std::shared_ptr<const Density> RasterSequence::at(double t) const {
  const int j = segment(t);
  if (j < 0) return frames_.front();
  if (j + 1 >= static_cast<int>(frames_.size())) return frames_.back();
  const auto u = static_cast<std::size_t>(j);
  const double s = (t - times_[u]) / (times_[u + 1] - times_[u]);
  if (s == 0.0) return frames_[u];
  RasterGrid g = frames_[u]->grid();
  const std::vector<double>& b = frames_[u + 1]->grid().values;
  for (std::size_t p = 0; p < g.values.size(); ++p) g.values[p] = (1.0 - s) * g.values[p] + s * b[p];
  return std::make_shared<const RasterDensity>(std::move(g));
}

const RasterGrid* RasterSequence::rate_grid(double t) const {
  const int j = segment(t);
  if (j < 0 || j + 1 >= static_cast<int>(frames_.size())) return &zero_;
  return &rates_[static_cast<std::size_t>(j)];
}

double RasterSequence::rate(const Vec2& q, double t) const {
  return rate_grid(t)->value_at(q);  // the pixel phi(q, t) is read from
}

}  // namespace hovcov
