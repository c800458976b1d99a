// SPDX-License-Identifier: GPL-3.0-or-later
// `region.holes` and non-convex `region.polygon` in scenario files: valid input, broken input
// (the message names the file, line and column of the ring or vertex), the JSON document with
// pieces, and scenario.yaml round trips.
#include <gtest/gtest.h>

#include <string>

#include "hovcov/io/error.hpp"
#include "hovcov/io/partition_json.hpp"
#include "hovcov/io/scenario_loader.hpp"
#include "hovcov/io/scenario_yaml.hpp"
#include "located_error.hpp"

namespace hovcov::io {
namespace {

const std::filesystem::path kFile = "scenarios/holes.yaml";

void expect_error(const std::string& yaml, int line, int column, const std::string& fragment) {
  test::expect_located_error([&] { (void)parse_scenario(yaml, kFile); }, yaml, line, column, fragment);
}

const std::string kAgents = "order: 1\nagents:\n  positions: [[0.1, 0.1], [0.9, 0.9], [0.9, 0.1]]\n";

TEST(RegionHolesYaml, LoadsAnLShapeWithAHole) {
  const Scenario s = parse_scenario(
      "region:\n"
      "  polygon: [[0, 0], [4, 0], [4, 3], [2, 3], [2, 1.5], [0, 1.5]]\n"
      "  holes:\n"
      "    - [[0.5, 0.5], [0.5, 0.8], [0.8, 0.8], [0.8, 0.5]]\n"
      "order: 2\nagents:\n  random: {count: 20, seed: 3}\n",
      kFile);
  EXPECT_EQ(s.region.size(), 6u);
  ASSERT_EQ(s.holes.size(), 1u);
  const Region q = s.region_shape();
  EXPECT_NEAR(q.area(), 12 - 3 - 0.09, 1e-12);
  for (const Vec2& p : s.agents.positions) EXPECT_TRUE(q.contains(p)) << p.transpose();
  // scenario.yaml (what a run writes and resumes from) keeps the holes.
  const Scenario again = parse_scenario(scenario_yaml(s), kFile);
  EXPECT_EQ(again.region, s.region);
  EXPECT_EQ(again.holes, s.holes);
  EXPECT_EQ(again.agents.positions, s.agents.positions);
}

TEST(RegionHolesYaml, ConvexRegionWithoutHolesIsUnchanged) {
  const Scenario s = parse_scenario("region:\n  polygon: [[0, 0], [0, 1], [1, 1], [1, 0]]\n" + kAgents, kFile);
  EXPECT_TRUE(s.holes.empty());
  EXPECT_EQ(s.region, ConvexPolygon(Points{{0, 0}, {0, 1}, {1, 1}, {1, 0}}).vertices());
}

TEST(RegionHolesYaml, BrokenInputNamesTheRingAndVertex) {
  // A hole vertex outside: the error points at that vertex (line 4, its column).
  expect_error("region:\n  polygon: [[0, 0], [1, 0], [1, 1], [0, 1]]\n  holes:\n    - [[2, 2], [3, 2], [3, 3]]\n" + kAgents,
               4, 8, "region.holes[0]: not inside the outer boundary (vertex 0 (2, 2)");
  // Two holes that touch.
  expect_error("region:\n  polygon: [[0, 0], [1, 0], [1, 1], [0, 1]]\n  holes:\n"
               "    - [[0.2, 0.2], [0.4, 0.2], [0.4, 0.4], [0.2, 0.4]]\n"
               "    - [[0.4, 0.2], [0.6, 0.2], [0.6, 0.4]]\n" + kAgents,
               5, 8, "region.holes[1]: not disjoint from the hole 0");
  // A self-intersecting outer ring: names the vertex where the crossing edge starts.
  expect_error("region:\n  polygon: [[0, 0], [1, 1], [1, 0], [0, 1]]\n" + kAgents, 2, 29,
               "region.polygon: not simple");
  // A hole that is not a list of points, a hole point that is not a pair, a hole of 2 points.
  expect_error("region:\n  polygon: [[0, 0], [1, 0], [1, 1], [0, 1]]\n  holes: 3\n" + kAgents, 3, 10,
               "region.holes: must be a list of rings");
  expect_error("region:\n  polygon: [[0, 0], [1, 0], [1, 1], [0, 1]]\n  holes:\n    - [[0.2, 0.2], [0.4], [0.3, 0.3]]\n" +
                   kAgents,
               4, 20, "point");
  expect_error("region:\n  polygon: [[0, 0], [1, 0], [1, 1], [0, 1]]\n  holes:\n    - [[0.2, 0.2], [0.4, 0.2]]\n" + kAgents,
               4, 7, "region.holes[0]: a ring needs at least 3 vertices");
  // An agent inside an obstacle.
  expect_error("region:\n  polygon: [[0, 0], [1, 0], [1, 1], [0, 1]]\n  holes:\n    - [[0.2, 0.2], [0.4, 0.2], [0.4, 0.4], [0.2, 0.4]]\n"
               "order: 1\nagents:\n  positions: [[0.3, 0.3], [0.9, 0.9]]\n",
               7, 15, "agent 0 lies outside the region");
  // An unknown key beside polygon and holes.
  expect_error("region:\n  polygon: [[0, 0], [1, 0], [1, 1], [0, 1]]\n  hole: []\n" + kAgents, 3, 3, "unknown key");
}

TEST(RegionHolesYaml, PartitionJsonHasPiecesAndTheRegionsRings) {
  const Scenario s = parse_scenario(
      "region:\n  polygon: [[0, 0], [1, 0], [1, 1], [0, 1]]\n  holes:\n    - [[0.4, 0.4], [0.6, 0.4], [0.6, 0.6], [0.4, 0.6]]\n" +
          kAgents,
      kFile);
  const OrderKDiagram d(s.agents.positions, s.region_shape(), s.order);
  const std::string json = partition_json(d);
  EXPECT_NE(json.find("\"region\": {\"polygon\":[[0.0,0.0],[1.0,0.0],[1.0,1.0],[0.0,1.0]],"
                      "\"holes\":[[[0.4,0.6],[0.6,0.6],[0.6,0.4],[0.4,0.4]]]}"),
            std::string::npos)
      << json;
  EXPECT_NE(json.find("\"pieces\":[{\"outer\":"), std::string::npos);
  EXPECT_EQ(json.find("\"polygon\""), json.rfind("\"polygon\""));  // only the region's
  // A convex region keeps `polygon` and has no `pieces`.
  const OrderKDiagram convex(s.agents.positions, ConvexPolygon(s.region), s.order);
  EXPECT_EQ(partition_json(convex).find("pieces"), std::string::npos);
}

}  // namespace
}  // namespace hovcov::io
