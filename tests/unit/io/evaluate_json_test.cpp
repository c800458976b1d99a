// SPDX-License-Identifier: GPL-3.0-or-later
// Tests of hovcov/io/evaluate_json.hpp: the document's shape (docs/output-formats.md), bit-exact round
// trip of the numbers, and the refusal of values JSON cannot hold.
#include "hovcov/io/evaluate_json.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <limits>

#include "hovcov/cost/max.hpp"
#include "hovcov/cost/sum_sq.hpp"
#include "hovcov/density/uniform_density.hpp"
#include "hovcov/error.hpp"

namespace hovcov::io {
namespace {

using json = nlohmann::ordered_json;  // keeps the document's key order

OrderKDiagram small_diagram(int order) {
  const Points sites = {{0.1, 0.2}, {0.7, 0.3}, {0.4, 0.9}, {1.0 / 3.0, 0.5}, {0.9, 0.8}};
  return OrderKDiagram(sites, ConvexPolygon({{0, 0}, {1, 0}, {1, 1}, {0, 1}}), order);
}

Vec2 as_point(const json& j) {
  EXPECT_TRUE(j.is_array() && j.size() == 2) << j.dump();
  return Vec2(j[0].get<double>(), j[1].get<double>());
}

TEST(EvaluateJson, ShapeAndBitExactValues) {
  for (int order = 1; order <= 3; ++order) {
    const OrderKDiagram d = small_diagram(order);
    const coverage::Evaluation e = coverage::evaluate(d, UniformDensity(), MaxCost());
    const std::string text = evaluate_json(d, e);
    EXPECT_EQ(text.back(), '\n');
    const json doc = json::parse(text);
    std::vector<std::string> keys;
    for (const auto& [k, v] : doc.items()) keys.push_back(k);
    EXPECT_EQ(keys, (std::vector<std::string>{"H", "agents"}));
    EXPECT_EQ(doc["H"].get<double>(), e.H);
    ASSERT_EQ(doc["agents"].size(), 5u);
    double sum_mass = 0;
    for (int i = 0; i < 5; ++i) {
      const json& a = doc["agents"][static_cast<std::size_t>(i)];
      std::vector<std::string> agent_keys;
      for (const auto& [k, v] : a.items()) agent_keys.push_back(k);
      EXPECT_EQ(agent_keys, (std::vector<std::string>{"position", "gradient", "mass_W", "centroid_W",
                                                      "neighbors"}));
      const auto s = static_cast<std::size_t>(i);
      EXPECT_EQ(as_point(a["position"]), d.sites()[s]);
      EXPECT_EQ(as_point(a["gradient"]), e.gradient[s] + Vec2::Zero());  // -0 written as 0
      EXPECT_EQ(a["mass_W"].get<double>(), e.mass_W[s]);
      EXPECT_EQ(as_point(a["centroid_W"]), e.centroid_W[s]);
      EXPECT_EQ(a["neighbors"].get<std::vector<int>>(), d.neighbors(i));
      sum_mass += e.mass_W[s];
    }
    EXPECT_NEAR(sum_mass, order * 1.0, 1e-12);
  }
}

TEST(EvaluateJson, OneAgentPerLineAndNoNegativeZero) {
  const OrderKDiagram d(Points{{0.25, 0.5}, {0.75, 0.5}}, ConvexPolygon({{0, 0}, {1, 0}, {1, 1}, {0, 1}}), 1);
  coverage::Evaluation e = coverage::evaluate(d, UniformDensity(), SumSqCost());
  e.gradient[0] = Vec2(-0.0, -0.0);
  const std::string text = evaluate_json(d, e);
  EXPECT_EQ(text.find("-0.0"), std::string::npos) << text;
  EXPECT_EQ(text.rfind("{\n  \"H\": ", 0), 0u) << text;
  EXPECT_NE(text.find("\"agents\": [\n    {\"position\":[0.25,0.5]"), std::string::npos) << text;
  EXPECT_NE(text.find("},\n    {\"position\":[0.75,0.5]"), std::string::npos) << text;
}

TEST(EvaluateJson, RefusesNonFiniteValuesAndMismatchedSizes) {
  const OrderKDiagram d = small_diagram(2);
  const coverage::Evaluation good = coverage::evaluate(d, UniformDensity(), SumSqCost());
  coverage::Evaluation e = good;
  e.H = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(evaluate_json(d, e), InvalidInput);
  e = good;
  e.gradient[3].y() = std::numeric_limits<double>::infinity();
  try {
    evaluate_json(d, e);
    ADD_FAILURE();
  } catch (const InvalidInput& err) {
    EXPECT_NE(std::string(err.what()).find("gradient of agent 3"), std::string::npos) << err.what();
  }
  e = good;
  e.mass_W.pop_back();
  EXPECT_THROW(evaluate_json(d, e), InvalidInput);
}

}  // namespace
}  // namespace hovcov::io
