// SPDX-License-Identifier: GPL-3.0-or-later
// Exact path of a level: CGAL Regular_triangulation_2 over Epeck, so co-circular, collinear and
// coincident configurations are decided exactly.
#include <CGAL/Regular_triangulation_2.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <numeric>

#include "canonical_edges.hpp"
#include "epeck_power.hpp"
#include "insert_in_hilbert_order.hpp"

namespace hovcov::detail {
namespace {

using Vb = CGAL::Triangulation_vertex_base_with_info_2<int, Epeck, CGAL::Regular_triangulation_vertex_base_2<Epeck>>;
using Fb = CGAL::Triangulation_face_base_with_info_2<int, Epeck, CGAL::Regular_triangulation_face_base_2<Epeck>>;
using RT = CGAL::Regular_triangulation_2<Epeck, CGAL::Triangulation_data_structure_2<Vb, Fb>>;

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(int n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int f) {
    while (parent[f] != f) f = parent[f] = parent[parent[f]];
    return f;
  }
  void unite(int a, int b) { parent[find(a)] = find(b); }
};

bool strictly_inside(const std::vector<EPoint>& q, const EPoint& p) {
  for (std::size_t i = 0; i < q.size(); ++i)
    if (CGAL::orientation(q[i], q[(i + 1) % q.size()], p) != CGAL::LEFT_TURN) return false;
  return true;
}
// Cells a and b (closed) share a point iff a vertex x of a has pow(x, a) = pow(x, b): on a,
// pow_a <= pow_b everywhere, so a ∩ {pow_a = pow_b} is a face of a, and there pow_b is minimal
// too. Tested exactly for every pair whose rounded bounding boxes overlap, which also catches
// cells that meet only through a zero-area power cell (coincident groups) or a co-circular point.
std::vector<std::pair<int, int>> touching_pairs(ExactWeights& w, const std::vector<char>& has_cell,
                                                const std::vector<std::vector<EPoint>>& exact,
                                                const std::vector<Points>& rounded, double scale) {
  struct Box {
    double x0, x1, y0, y1;
    int c;
  };
  const double slack = 1e-9 * (scale + 1e-300);
  std::vector<Box> boxes;
  for (int c = 0; c < static_cast<int>(has_cell.size()); ++c) {
    if (!has_cell[c]) continue;
    Box b{HUGE_VAL, -HUGE_VAL, HUGE_VAL, -HUGE_VAL, c};
    for (const Vec2& p : rounded[c]) {
      b.x0 = std::min(b.x0, p.x()), b.x1 = std::max(b.x1, p.x());
      b.y0 = std::min(b.y0, p.y()), b.y1 = std::max(b.y1, p.y());
    }
    b.x0 -= slack, b.x1 += slack, b.y0 -= slack, b.y1 += slack;
    boxes.push_back(b);
  }
  std::sort(boxes.begin(), boxes.end(), [](const Box& a, const Box& b) { return a.x0 < b.x0; });
  const auto compare = Epeck().compare_power_distance_2_object();
  std::vector<std::pair<int, int>> pairs;
  for (std::size_t i = 0; i < boxes.size(); ++i)
    for (std::size_t k = i + 1; k < boxes.size() && boxes[k].x0 <= boxes[i].x1; ++k) {
      if (boxes[k].y0 > boxes[i].y1 || boxes[k].y1 < boxes[i].y0) continue;
      const int a = boxes[i].c, b = boxes[k].c;
      const EWPoint &wa = w(a), &wb = w(b);
      for (const EPoint& x : exact[a])
        if (compare(x, wa, wb) == CGAL::EQUAL) {
          pairs.emplace_back(std::min(a, b), std::max(a, b));
          break;
        }
    }
  return pairs;
}

}  // namespace

LevelCells exact_level(const LevelInput& in) {
  const int m = in.candidates.size();
  const int j = in.candidates.j;
  ExactWeights weights(in);
  RT rt;
  {
    std::vector<std::pair<EWPoint, int>> input;
    input.reserve(m);
    for (int c = 0; c < m; ++c) input.emplace_back(weights(c), c);
    insert_in_hilbert_order(rt, input);
  }
  std::vector<RT::Vertex_handle> vertex_of(m);
  for (auto v : rt.finite_vertex_handles()) vertex_of[v->info()] = v;
  std::vector<std::vector<int>> neighbors(m);
  for_each_finite_edge(rt, [&](const RT::Edge& e) {
    const int a = e.first->vertex(RT::cw(e.second))->info();
    const int b = e.first->vertex(RT::ccw(e.second))->info();
    neighbors[a].push_back(b);
    neighbors[b].push_back(a);
  });

  LevelCells out;
  out.has_cell.assign(m, 0);
  out.interior.assign(m, 0);  // not used: the next level takes the full Delaunay rule
  if (in.final_level) {
    out.polygon.assign(m, {});
    out.moments.assign(m, std::nullopt);
  }
  std::vector<std::vector<EPoint>> exact_polygon(in.final_level ? m : 0);
  const auto& scaled_region = weights.scaled_region();
  const double scale = region_scale(in.region);

  // Power centres; faces with one centre (co-circular weighted points) form a cluster whose
  // vertices' cells all meet there.
  std::vector<EPoint> center;
  std::vector<char> inside;
  std::vector<std::vector<int>> clusters;
  UnionFind uf(0);
  if (rt.dimension() == 2) {
    int id = 0;
    for (auto f : rt.all_face_handles()) f->info() = -1;
    const auto circumcenter = rt.geom_traits().construct_weighted_circumcenter_2_object();
    for (auto f : rt.finite_face_handles()) {
      f->info() = id++;
      center.push_back(circumcenter(f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point()));
      inside.push_back(strictly_inside(scaled_region, center.back()));
    }
    uf = UnionFind(id);
    for_each_finite_edge(rt, [&](const RT::Edge& e) {
      auto f = e.first, g = e.first->neighbor(e.second);
      if (!rt.is_infinite(f) && !rt.is_infinite(g) && center[f->info()] == center[g->info()])
        uf.unite(f->info(), g->info());
    });
    std::vector<std::vector<int>> members(id);
    for (auto f : rt.finite_face_handles())
      for (int i = 0; i < 3; ++i) members[uf.find(f->info())].push_back(f->vertex(i)->info());
    for (int r = 0; r < id; ++r) {
      auto& mem = members[r];
      std::sort(mem.begin(), mem.end());
      mem.erase(std::unique(mem.begin(), mem.end()), mem.end());
      if (mem.size() <= 3) continue;
      for (int a : mem)
        for (int b : mem)
          if (a < b) {
            neighbors[a].push_back(b);  // share an empty power circle
            neighbors[b].push_back(a);
          }
    }
  }
  for (auto& nb : neighbors) {
    std::sort(nb.begin(), nb.end());
    nb.erase(std::unique(nb.begin(), nb.end()), nb.end());
  }

  for (int c = 0; c < m; ++c) {
    const auto v = vertex_of[c];
    if (v == RT::Vertex_handle()) continue;
    if (!in.final_level) {
      out.has_cell[c] = 1;  // between levels a superset of the cells in Q suffices
      continue;
    }
    // Interior cell: every incident face finite with its centre strictly inside Q; the cell is
    // then the polygon of centres and touches every triangulation neighbour.
    std::vector<int> faces;
    bool interior = rt.dimension() == 2;
    if (interior) {
      auto fc = rt.incident_faces(v), done = fc;
      do {
        if (rt.is_infinite(fc) || !inside[fc->info()]) {
          interior = false;
          break;
        }
        faces.push_back(fc->info());
      } while (++fc != done);
    }
    if (interior) {
      if (!in.final_level) {
        out.has_cell[c] = 1;  // a superset suffices between levels
        continue;
      }
      std::vector<EPoint> poly;
      for (std::size_t i = 0; i < faces.size(); ++i)
        if (uf.find(faces[(i + faces.size() - 1) % faces.size()]) != uf.find(faces[i]))
          poly.push_back(center[faces[i]]);
      if (!has_positive_area(poly)) continue;
      out.has_cell[c] = 1;
      exact_polygon[c] = std::move(poly);
      continue;
    }
    // Boundary cell: Q clipped by the power half-planes of the neighbours.
    const auto tagged = clip_power_cell(weights, c, neighbors[c]);
    if (tagged.empty()) continue;
    out.has_cell[c] = 1;
    if (!in.final_level) continue;
    for (const auto& tv : tagged) exact_polygon[c].push_back(tv.p);
  }
  if (in.final_level) {
    for (int c = 0; c < m; ++c)
      if (out.has_cell[c]) finish_final_cell(out, c, exact_polygon[c], j, scale);
    out.touching = touching_pairs(weights, out.has_cell, exact_polygon, out.polygon, scale);
  }
  for (const auto& nb : neighbors) out.empty_circle_neighbors.push_back(nb);
  return out;
}

}  // namespace hovcov::detail
