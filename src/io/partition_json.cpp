// SPDX-License-Identifier: GPL-3.0-or-later
#include "hovcov/io/partition_json.hpp"

#include <string>

#include "hovcov/error.hpp"
#include "hovcov/io/text_buffer.hpp"

namespace hovcov::io {
namespace {

// -0.0 (a vertex on an axis, computed from the negative side) is written as 0.0 (TextBuffer).
void points(TextBuffer& out, const Points& ps) {
  out << '[';
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (i) out << ',';
    out.point(ps[i]);
  }
  out << ']';
}

void integers(TextBuffer& out, const std::vector<int>& v) {
  out << '[';
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i) out << ',';
    out.integer(v[i]);
  }
  out << ']';
}

// `"key": [` + one item per line + `]`, so that big documents stay readable and diffable.
template <class Item>
void append_list(TextBuffer& out, const char* key, std::size_t count, const Item& item, bool last) {
  out << "  \"" << key << "\": [";
  for (std::size_t i = 0; i < count; ++i) {
    out << (i == 0 ? "\n    " : ",\n    ");
    item(i);
  }
  out << (count == 0 ? "]" : "\n  ]") << (last ? "\n" : ",\n");
}

// [[ring], [ring], ...]
void rings(TextBuffer& out, const std::vector<Points>& rs) {
  out << '[';
  for (std::size_t i = 0; i < rs.size(); ++i) {
    if (i) out << ',';
    points(out, rs[i]);
  }
  out << ']';
}

// [{"outer": ring, "holes": [ring, ...]}, ...]
void pieces(TextBuffer& out, const std::vector<CellPiece>& ps) {
  out << '[';
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (i) out << ',';
    out << "{\"outer\":";
    points(out, ps[i].outer);
    out << ",\"holes\":";
    rings(out, ps[i].holes);
    out << '}';
  }
  out << ']';
}

}  // namespace

std::string partition_json(const OrderKDiagram& diagram, const std::vector<CellMass>& masses) {
  const auto& cells = diagram.cells();
  if (!masses.empty() && masses.size() != cells.size()) {
    throw InvalidInput("partition_json: " + std::to_string(masses.size()) + " masses for " +
                       std::to_string(cells.size()) + " cells");
  }
  // Reserved once, a little above the usual size (doubles of ~18 digits: ~42 bytes a point, ~8
  // an index), so that the buffer is not regrown: regrowing a 10^8-byte buffer doubles the peak.
  std::size_t bytes = 1024 + 100 * diagram.sites().size();
  for (const OrderKCell& cell : cells) {
    bytes += 170 + 44 * cell.polygon.size() + 8 * cell.sites.size();
    for (const CellPiece& p : cell.pieces) {
      bytes += 40 + 44 * p.outer.size();
      for (const Points& h : p.holes) bytes += 4 + 44 * h.size();
    }
  }
  const bool convex = diagram.domain().is_convex();
  for (int i = 0; i < diagram.num_sites(); ++i) bytes += 8 * diagram.neighbors(i).size();
  TextBuffer out(bytes);
  out << "{\n  \"order\": ";
  out.integer(diagram.order());
  out << ",\n  \"region\": ";
  if (convex) {
    points(out, diagram.region().vertices());
  } else {
    out << "{\"polygon\":";
    points(out, diagram.domain().outer());
    out << ",\"holes\":";
    rings(out, diagram.domain().holes());
    out << '}';
  }
  out << ",\n";
  append_list(out, "sites", diagram.sites().size(), [&](std::size_t i) { out.point(diagram.sites()[i]); }, false);
  append_list(out, "cells", cells.size(), [&](std::size_t c) {
    const OrderKCell& cell = cells[c];
    const CellMass m = masses.empty() ? CellMass{cell.area, cell.centroid} : masses[c];
    out << "{\"sites\":";
    integers(out, cell.sites);
    if (convex) {
      out << ",\"polygon\":";
      points(out, cell.polygon);
    } else {
      out << ",\"pieces\":";
      pieces(out, cell.pieces);
    }
    out << ",\"area\":";
    out.number(cell.area);
    out << ",\"centroid\":";
    out.point(cell.centroid);
    out << ",\"mass\":";
    out.number(m.mass);
    out << ",\"mass_centroid\":";
    out.point(m.mass_centroid);
    out << '}';
  }, false);
  append_list(out, "neighbors", static_cast<std::size_t>(diagram.num_sites()), [&](std::size_t i) {
    integers(out, diagram.neighbors(static_cast<int>(i)));
  }, true);
  out << "}\n";
  return out.take();
}

}  // namespace hovcov::io
