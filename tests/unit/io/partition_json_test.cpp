// SPDX-License-Identifier: GPL-3.0-or-later
// Tests of hovcov/io/partition_json.hpp: the document's shape (docs/output-formats.md) and round-trip
// precision, checked against the diagram it was made from.
#include "hovcov/io/partition_json.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "hovcov/error.hpp"

namespace hovcov::io {
namespace {

using nlohmann::json;

OrderKDiagram small_diagram(int order) {
  const Points sites = {{0.1, 0.2}, {0.7, 0.3}, {0.4, 0.9}, {1.0 / 3.0, 0.5}};
  return OrderKDiagram(sites, ConvexPolygon({{0, 0}, {0, 1}, {1, 1}, {1, 0}}), order);  // cw input
}

Vec2 as_point(const json& j) {
  EXPECT_TRUE(j.is_array() && j.size() == 2) << j.dump();
  return Vec2(j[0].get<double>(), j[1].get<double>());
}

TEST(PartitionJson, ShapeAndValuesMatchTheDiagram) {
  for (int order = 1; order <= 3; ++order) {
    const OrderKDiagram d = small_diagram(order);
    const json doc = json::parse(partition_json(d));
    std::vector<std::string> keys;
    for (const auto& [k, v] : doc.items()) keys.push_back(k);
    EXPECT_EQ(keys.size(), 5u);
    EXPECT_EQ(doc.at("order").get<int>(), order);

    ASSERT_EQ(doc.at("region").size(), 4u);
    for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(as_point(doc["region"][i]), d.region().vertices()[i]);

    ASSERT_EQ(doc.at("sites").size(), 4u);
    for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(as_point(doc["sites"][i]), d.sites()[i]);  // bit-exact

    const json& cells = doc.at("cells");
    ASSERT_EQ(cells.size(), d.cells().size());
    for (std::size_t c = 0; c < cells.size(); ++c) {
      const OrderKCell& cell = d.cells()[c];
      EXPECT_EQ(cells[c].at("sites").get<std::vector<int>>(), cell.sites);
      ASSERT_EQ(cells[c].at("polygon").size(), cell.polygon.size());
      for (std::size_t v = 0; v < cell.polygon.size(); ++v) {
        EXPECT_EQ(as_point(cells[c]["polygon"][v]), cell.polygon[v]);
      }
      EXPECT_EQ(cells[c].at("area").get<double>(), cell.area);
      EXPECT_EQ(as_point(cells[c].at("centroid")), cell.centroid);
      EXPECT_EQ(cells[c].at("mass").get<double>(), cell.area);  // uniform density
      EXPECT_EQ(as_point(cells[c].at("mass_centroid")), cell.centroid);
    }
    const json& neighbors = doc.at("neighbors");
    ASSERT_EQ(neighbors.size(), 4u);
    for (int i = 0; i < 4; ++i) EXPECT_EQ(neighbors[static_cast<std::size_t>(i)].get<std::vector<int>>(), d.neighbors(i));
  }
}

TEST(PartitionJson, KeysInDocumentedOrder) {
  const std::string text = partition_json(small_diagram(2));
  const auto order = text.find("\"order\"");
  const auto region = text.find("\"region\"");
  const auto sites = text.find("\"sites\"");
  const auto cells = text.find("\"cells\"");
  const auto neighbors = text.find("\"neighbors\"");
  EXPECT_LT(order, region);
  EXPECT_LT(region, sites);
  EXPECT_LT(sites, cells);
  EXPECT_LT(cells, neighbors);
  const auto cell = text.find("{\"sites\":");
  ASSERT_NE(cell, std::string::npos);
  const std::string first = text.substr(cell, text.find('\n', cell) - cell);
  EXPECT_LT(first.find("\"polygon\""), first.find("\"area\""));
  EXPECT_LT(first.find("\"area\""), first.find("\"centroid\""));
  EXPECT_LT(first.find("\"centroid\""), first.find("\"mass\""));
  EXPECT_LT(first.find("\"mass\""), first.find("\"mass_centroid\""));
  EXPECT_EQ(text.back(), '\n');
}

TEST(PartitionJson, ShortestRoundTripNumbers) {
  const std::string text = partition_json(small_diagram(1));
  EXPECT_NE(text.find("[0.1,0.2]"), std::string::npos);                  // not 0.10000000000000001
  EXPECT_NE(text.find("[0.3333333333333333,0.5]"), std::string::npos);   // all 16 digits of 1/3
}

TEST(PartitionJson, GivenMasses) {
  const OrderKDiagram d = small_diagram(1);
  std::vector<CellMass> masses(d.cells().size(), CellMass{0.125, Vec2(0.25, 0.75)});
  const json doc = json::parse(partition_json(d, masses));
  for (const json& cell : doc["cells"]) {
    EXPECT_EQ(cell["mass"].get<double>(), 0.125);
    EXPECT_EQ(as_point(cell["mass_centroid"]), Vec2(0.25, 0.75));
  }
  masses.pop_back();
  EXPECT_THROW(partition_json(d, masses), InvalidInput);
}

}  // namespace
}  // namespace hovcov::io
