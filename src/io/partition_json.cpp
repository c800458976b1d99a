#include "hovcov/io/partition_json.hpp"

#include <nlohmann/json.hpp>

#include <string>

#include "hovcov/error.hpp"

namespace hovcov::io {
namespace {

using Json = nlohmann::ordered_json;

// -0.0 (a vertex on an axis, computed from the negative side) is written as 0.0.
double num(double x) { return x + 0.0; }

Json point(const Vec2& p) { return Json::array({num(p.x()), num(p.y())}); }

Json points(const Points& ps) {
  Json out = Json::array();
  for (const Vec2& p : ps) out.push_back(point(p));
  return out;
}

// `"key": [` + one dumped item per line + `]`, so that big documents stay readable and diffable.
void append_list(std::string& out, const char* key, const std::vector<std::string>& items,
                 bool last) {
  out += "  \"";
  out += key;
  out += "\": [";
  for (std::size_t i = 0; i < items.size(); ++i) {
    out += i == 0 ? "\n    " : ",\n    ";
    out += items[i];
  }
  out += items.empty() ? "]" : "\n  ]";
  out += last ? "\n" : ",\n";
}

}  // namespace

std::string partition_json(const OrderKDiagram& diagram, const std::vector<CellMass>& masses) {
  const auto& cells = diagram.cells();
  if (!masses.empty() && masses.size() != cells.size()) {
    throw InvalidInput("partition_json: " + std::to_string(masses.size()) + " masses for " +
                       std::to_string(cells.size()) + " cells");
  }

  std::vector<std::string> sites;
  for (const Vec2& p : diagram.sites()) sites.push_back(point(p).dump());

  std::vector<std::string> cell_lines;
  for (std::size_t c = 0; c < cells.size(); ++c) {
    const OrderKCell& cell = cells[c];
    const CellMass m = masses.empty() ? CellMass{cell.area, cell.centroid} : masses[c];
    Json j;
    j["sites"] = cell.sites;
    j["polygon"] = points(cell.polygon);
    j["area"] = num(cell.area);
    j["centroid"] = point(cell.centroid);
    j["mass"] = num(m.mass);
    j["mass_centroid"] = point(m.mass_centroid);
    cell_lines.push_back(j.dump());
  }

  std::vector<std::string> neighbors;
  for (int i = 0; i < diagram.num_sites(); ++i) neighbors.push_back(Json(diagram.neighbors(i)).dump());

  std::string out = "{\n";
  out += "  \"order\": " + Json(diagram.order()).dump() + ",\n";
  out += "  \"region\": " + points(diagram.region().vertices()).dump() + ",\n";
  append_list(out, "sites", sites, false);
  append_list(out, "cells", cell_lines, false);
  append_list(out, "neighbors", neighbors, true);
  out += "}\n";
  return out;
}

}  // namespace hovcov::io
