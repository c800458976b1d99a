// SPDX-License-Identifier: GPL-3.0-or-later
#include "hovcov/render/run_animation.hpp"

#include <algorithm>
#include <optional>
#include <span>

#include "hovcov/error.hpp"
#include "hovcov/render/animation.hpp"
#include "hovcov/render/render_config.hpp"

namespace hovcov::render {

int write_run_animation(const std::string& path, const ConvexPolygon& region, int order,
                        const Trajectories& trajectories, const CostSeries& cost, const FigureStyle& style,
                        const AnimationContent& content, int fps, int every) {
  animation_format(path);  // a bad name fails before any drawing
  const std::size_t steps = trajectories.positions.size();
  if (steps == 0) throw InvalidInput("animation: no steps");
  if (cost.t.size() != steps || cost.H.size() != steps) {
    throw InvalidInput("animation: " + std::to_string(steps) + " steps but " + std::to_string(cost.t.size()) +
                       " cost samples");
  }
  if (every < 1) throw InvalidInput("animation: every = " + std::to_string(every) + " must be >= 1");
  std::vector<std::size_t> chosen;
  for (std::size_t s = 0; s < steps; s += static_cast<std::size_t>(every)) chosen.push_back(s);
  if (chosen.back() != steps - 1) chosen.push_back(steps - 1);
  std::optional<AnimationWriter> writer;
  Trajectories trail;
  for (std::size_t s : chosen) {
    PartitionPicture picture;
    picture.density = content.density;
    picture.obstacles = content.obstacles;
    picture.title = title_line(cost.t[s], cost.H[s]);
    ScalarField field;
    if (content.field) {
      field = content.field(trajectories.positions[s]);
      picture.field = &field;
    }
    if (content.trail) {
      trail.positions.assign(trajectories.positions.begin(), trajectories.positions.begin() + static_cast<std::ptrdiff_t>(s) + 1);
      picture.trail = &trail;
    }
    const Image frame = render_partition(OrderKDiagram(trajectories.positions[s], region, order), style, picture);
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
