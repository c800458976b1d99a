// SPDX-License-Identifier: GPL-3.0-or-later
#include "hovcov/render/run_animation.hpp"

#include <algorithm>
#include <memory>
#include <optional>
#include <span>

#include "hovcov/error.hpp"
#include "hovcov/render/animation.hpp"
#include "hovcov/render/render_config.hpp"

namespace hovcov::render {

namespace {

void check_run(const Trajectories& trajectories, const CostSeries& cost) {
  const std::size_t steps = trajectories.positions.size();
  if (steps == 0) throw InvalidInput("animation: no steps");
  if (cost.t.size() != steps || cost.H.size() != steps) {
    throw InvalidInput("animation: " + std::to_string(steps) + " steps but " + std::to_string(cost.t.size()) +
                       " cost samples");
  }
}

Image frame_of(const Region& region, int order, const Trajectories& trajectories, const CostSeries& cost,
               const FigureStyle& style, const AnimationContent& content, std::size_t s) {
  PartitionPicture picture;
  std::shared_ptr<const Density> now;  // phi at the frame's time, when it moves
  if (content.density_over_time != nullptr) now = content.density_over_time->at(cost.t[s]);
  picture.density = now ? now.get() : content.density;
  picture.obstacles = content.obstacles;
  picture.title = title_line(cost.t[s], cost.H[s]);
  ScalarField field;
  if (content.field) {
    field = content.field(trajectories.positions[s]);
    picture.field = &field;
  }
  Trajectories trail;
  if (content.trail) {
    trail.positions.assign(trajectories.positions.begin(), trajectories.positions.begin() + static_cast<std::ptrdiff_t>(s) + 1);
    picture.trail = &trail;
  }
  return render_partition(OrderKDiagram(trajectories.positions[s], region, order), style, picture);
}

}  // namespace

Image run_animation_frame(const Region& region, int order, const Trajectories& trajectories, const CostSeries& cost,
                          const FigureStyle& style, const AnimationContent& content, std::size_t step) {
  check_run(trajectories, cost);
  if (step >= trajectories.positions.size()) {
    throw InvalidInput("animation: step " + std::to_string(step) + " of " + std::to_string(trajectories.positions.size()));
  }
  return frame_of(region, order, trajectories, cost, style, content, step);
}

int write_run_animation(const std::string& path, const Region& region, int order,
                        const Trajectories& trajectories, const CostSeries& cost, const FigureStyle& style,
                        const AnimationContent& content, int fps, int every) {
  animation_format(path);  // a bad name fails before any drawing
  check_run(trajectories, cost);
  if (every < 1) throw InvalidInput("animation: every = " + std::to_string(every) + " must be >= 1");
  const std::size_t steps = trajectories.positions.size();
  std::vector<std::size_t> chosen;
  for (std::size_t s = 0; s < steps; s += static_cast<std::size_t>(every)) chosen.push_back(s);
  if (chosen.back() != steps - 1) chosen.push_back(steps - 1);
  std::optional<AnimationWriter> writer;
  for (std::size_t s : chosen) {
    const Image frame = frame_of(region, order, trajectories, cost, style, content, s);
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
