#include "hovcov/io/evaluate_json.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <string>

#include "hovcov/error.hpp"

namespace hovcov::io {
namespace {

using Json = nlohmann::ordered_json;

// -0.0 is written as 0.0; NaN and infinities have no JSON form.
double num(double x, const char* what, int agent) {
  if (!std::isfinite(x)) {
    throw InvalidInput(std::string("evaluate_json: ") + what +
                       (agent >= 0 ? " of agent " + std::to_string(agent) : std::string()) +
                       " is not finite");
  }
  return x + 0.0;
}

Json point(const Vec2& p, const char* what, int agent) {
  return Json::array({num(p.x(), what, agent), num(p.y(), what, agent)});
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
  std::string out = "{\n  \"H\": " + Json(num(evaluation.H, "H", -1)).dump() + ",\n";
  out += "  \"agents\": [";
  for (int i = 0; i < n; ++i) {
    const auto s = static_cast<std::size_t>(i);
    Json a;
    a["position"] = point(diagram.sites()[s], "position", i);
    a["gradient"] = point(evaluation.gradient[s], "gradient", i);
    a["mass_W"] = num(evaluation.mass_W[s], "mass_W", i);
    a["centroid_W"] = point(evaluation.centroid_W[s], "centroid_W", i);
    a["neighbors"] = diagram.neighbors(i);
    out += i == 0 ? "\n    " : ",\n    ";
    out += a.dump();
  }
  out += n == 0 ? "]\n" : "\n  ]\n";
  out += "}\n";
  return out;
}

}  // namespace hovcov::io
