// SPDX-License-Identifier: GPL-3.0-or-later
#include "figure_options.hpp"

#include <algorithm>

#include "hovcov/render/render_config.hpp"

namespace hovcov::cli {

render::FigureStyle figure_style(const io::FigureSpec& spec) {
  render::FigureStyle style;
  style.width = spec.width;
  style.height = spec.height;
  style.dpi = spec.dpi;
  auto has = [&](const char* name) { return std::find(spec.layers.begin(), spec.layers.end(), name) != spec.layers.end(); };
  render::FigureLayers& l = style.layers;
  l.cells = has("cells"), l.agents = has("agents"), l.numbers = has("numbers"), l.heat_map = has("heat_map");
  l.colour_bar = has("colour_bar"), l.axes = has("axes"), l.title = has("title"), l.obstacles = has("obstacles");
  style.colour_map = render::parse_colour_map(spec.colour_map);
  return style;
}

std::vector<render::FigureFormat> figure_formats(const io::OutputSpec& spec) {
  std::vector<render::FigureFormat> out;
  for (const std::string& f : spec.formats) out.push_back(render::parse_figure_format(f));
  return out;
}

render::ScalarField cost_field(const io::Scenario& scenario, const CostFunction& cost, const Points& positions) {
  const bool radar = cost.name() == "bistatic_radar";
  return render::sample_cost_field(scenario.region_shape().hull(), positions, scenario.order, cost,
                                   render::config::density_samples, radar, radar ? "P_D" : "f(q)");
}

render::AnimationContent animation_content(const io::Scenario& scenario, const Density& density,
                                           const CostFunction& cost, const DensityOverTime* moving) {
  render::AnimationContent c;  // frames are drawn in Q itself: its holes come with the diagram
  if (scenario.output.figure.heat_map == "cost") {
    c.field = [&scenario, &cost](const Points& p) { return cost_field(scenario, cost, p); };
  } else if (moving != nullptr) {
    c.density_over_time = moving;
  } else if (!density.is_uniform()) {
    c.density = &density;
  }
  return c;
}

}  // namespace hovcov::cli
