// SPDX-License-Identifier: GPL-3.0-or-later
#include "hovcov/render/run_animation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <span>

#include "hovcov/error.hpp"
#include "hovcov/render/animation.hpp"
#include "hovcov/render/render_config.hpp"

namespace hovcov::render {

namespace {

void check_run(const Trajectories& trajectories, const CostSeries& cost, int every) {
  const std::size_t steps = trajectories.positions.size();
  if (steps == 0) throw InvalidInput("animation: no steps");
  if (cost.t.size() != steps || cost.H.size() != steps) {
    throw InvalidInput("animation: " + std::to_string(steps) + " steps but " + std::to_string(cost.t.size()) +
                       " cost samples");
  }
  if (every < 1) throw InvalidInput("animation: every = " + std::to_string(every) + " must be >= 1");
  for (std::size_t s = 0; s < steps && !trajectories.present.empty(); ++s) present_positions(trajectories, s);
}

// Every `every`-th step and the last.
std::vector<std::size_t> frame_steps(std::size_t steps, int every) {
  std::vector<std::size_t> chosen;
  for (std::size_t s = 0; s < steps; s += static_cast<std::size_t>(every)) chosen.push_back(s);
  if (chosen.back() != steps - 1) chosen.push_back(steps - 1);
  return chosen;
}

// phi(., t) sampled as the partition picture samples a density.
ScalarField phi_at(const Region& region, const DensityOverTime& phi, double t) {
  const std::shared_ptr<const Density> now = phi.at(t);
  return sample_field(region.hull(), config::density_samples, [&](const Vec2& q) { return now->value(q); }, "\u03c6");
}

// The frames' one colour scale for a moving phi: its range over the frames' times (a fading
// target then fades, instead of each frame stretching its own peak to the top colour).
struct Frames {
  std::vector<std::size_t> steps;
  std::optional<std::array<double, 2>> range;
};
Frames frames_of(const Region& region, const CostSeries& cost, const AnimationContent& content, int every) {
  Frames f{frame_steps(cost.t.size(), every), std::nullopt};
  if (content.density_over_time == nullptr || content.field) return f;
  std::array<double, 2> r{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (std::size_t s : f.steps) {
    for (double v : phi_at(region, *content.density_over_time, cost.t[s]).values) {
      if (std::isfinite(v)) r = {std::min(r[0], v), std::max(r[1], v)};
    }
  }
  if (r[0] <= r[1]) f.range = r;
  return f;
}

Image frame_of(const Region& region, int order, const Trajectories& trajectories, const CostSeries& cost,
               const FigureStyle& style, const AnimationContent& content, const Frames& frames, std::size_t s) {
  PartitionPicture picture;
  picture.density = content.density;
  picture.obstacles = content.obstacles;
  picture.title = title_line(cost.t[s], cost.H[s]);
  const Points now = present_positions(trajectories, s);  // the team of this step (events)
  ScalarField field;
  if (content.field) {
    field = content.field(now);
    picture.field = &field;
  } else if (content.density_over_time != nullptr) {  // phi at the frame's time, on the frames' scale
    field = phi_at(region, *content.density_over_time, cost.t[s]);
    field.range = frames.range;
    picture.field = &field;
  }
  Trajectories trail;
  if (content.trail) {
    trail.positions.assign(trajectories.positions.begin(), trajectories.positions.begin() + static_cast<std::ptrdiff_t>(s) + 1);
    picture.trail = &trail;
  }
  return render_partition(OrderKDiagram(now, region, order), style, picture);
}

}  // namespace

Image run_animation_frame(const Region& region, int order, const Trajectories& trajectories, const CostSeries& cost,
                          const FigureStyle& style, const AnimationContent& content, std::size_t step, int every) {
  check_run(trajectories, cost, every);
  const Frames frames = frames_of(region, cost, content, every);
  if (std::find(frames.steps.begin(), frames.steps.end(), step) == frames.steps.end()) {
    throw InvalidInput("animation: step " + std::to_string(step) + " is not a frame of " +
                       std::to_string(trajectories.positions.size()) + " steps, every " + std::to_string(every));
  }
  return frame_of(region, order, trajectories, cost, style, content, frames, step);
}

int write_run_animation(const std::string& path, const Region& region, int order,
                        const Trajectories& trajectories, const CostSeries& cost, const FigureStyle& style,
                        const AnimationContent& content, int fps, int every) {
  animation_format(path);  // a bad name fails before any drawing
  check_run(trajectories, cost, every);
  const Frames frames = frames_of(region, cost, content, every);
  std::optional<AnimationWriter> writer;
  for (std::size_t s : frames.steps) {
    const Image frame = frame_of(region, order, trajectories, cost, style, content, frames, s);
    if (!writer) writer.emplace(path, frame.width(), frame.height(), fps);
    writer->add_frame(frame);
  }
  writer->finish();
  return writer->frames();
}

ScalarField sample_cost_field(const ConvexPolygon& region, const Points& sites, int k, const CostFunction& cost, int n,
                              bool negate, std::string label) {
  if (k < 1 || static_cast<std::size_t>(k) > sites.size()) {
    throw InvalidInput("cost field: order " + std::to_string(k) + " with " + std::to_string(sites.size()) + " agents");
  }
  std::vector<double> d(sites.size());
  return sample_field(region, n, [&](const Vec2& q) {
    for (std::size_t i = 0; i < sites.size(); ++i) d[i] = (sites[i] - q).norm();
    std::partial_sort(d.begin(), d.begin() + k, d.end());
    const double f = cost.value(std::span<const double>(d.data(), static_cast<std::size_t>(k)));
    return negate ? -f : f;
  }, std::move(label));
}

}  // namespace hovcov::render
