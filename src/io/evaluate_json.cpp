// SPDX-License-Identifier: GPL-3.0-or-later
#include "hovcov/io/evaluate_json.hpp"

#include <cmath>
#include <string>

#include "hovcov/error.hpp"
#include "hovcov/io/text_buffer.hpp"

namespace hovcov::io {
namespace {

// -0.0 is written as 0.0; NaN and infinities have no JSON form.
double num(double x, const char* what, int agent) {
  if (!std::isfinite(x)) {
    throw InvalidInput(std::string("evaluate_json: ") + what +
                       (agent >= 0 ? " of agent " + std::to_string(agent) : std::string()) +
                       " is not finite");
  }
  return x + 0.0;
}

void point(TextBuffer& out, const Vec2& p, const char* what, int agent) {
  out.point(Vec2(num(p.x(), what, agent), num(p.y(), what, agent)));
}

}  // namespace

std::string evaluate_json(const OrderKDiagram& diagram, const coverage::Evaluation& evaluation) {
  const int n = diagram.num_sites();
  const auto size = static_cast<std::size_t>(n);
  if (evaluation.gradient.size() != size || evaluation.mass_W.size() != size ||
      evaluation.centroid_W.size() != size) {
    throw InvalidInput("evaluate_json: the evaluation has " +
                       std::to_string(evaluation.gradient.size()) + " agents, the diagram " +
                       std::to_string(n));
  }
  TextBuffer out(200 * size + 64);
  out << "{\n  \"H\": ";
  out.number(num(evaluation.H, "H", -1));
  out << ",\n  \"agents\": [";
  for (int i = 0; i < n; ++i) {
    const auto s = static_cast<std::size_t>(i);
    out << (i == 0 ? "\n    " : ",\n    ") << "{\"position\":";
    point(out, diagram.sites()[s], "position", i);
    out << ",\"gradient\":";
    point(out, evaluation.gradient[s], "gradient", i);
    out << ",\"mass_W\":";
    out.number(num(evaluation.mass_W[s], "mass_W", i));
    out << ",\"centroid_W\":";
    point(out, evaluation.centroid_W[s], "centroid_W", i);
    out << ",\"neighbors\":[";
    const std::vector<int>& nb = diagram.neighbors(i);
    for (std::size_t j = 0; j < nb.size(); ++j) {
      if (j) out << ',';
      out.integer(nb[j]);
    }
    out << "]}";
  }
  out << (n == 0 ? "]\n" : "\n  ]\n") << "}\n";
  return out.take();
}

}  // namespace hovcov::io
