// SPDX-License-Identifier: GPL-3.0-or-later
#include "direct_clip.hpp"

#include <CGAL/Polygon_2_algorithms.h>

#include <algorithm>
#include <numeric>
#include <optional>

namespace hovcov::detail {
namespace {

using EPolygon = CGAL::Polygon_2<Epeck>;
using EPwh = CGAL::Polygon_with_holes_2<Epeck>;

// A proper crossing of P's edge `p_edge` with edge `chain_edge` of chain `chain` (from point
// chain_edge to the next), the chain going into P there (`entering`) or out of it.
struct Crossing {
  EPoint x;
  int p_edge = 0, chain = 0, chain_edge = 0;
  bool entering = false;
};

// The sides of every chain vertex to every line of P (index v * m + i); a vertex on no
// negative side lies in closed P.
struct ChainSides {
  std::vector<std::vector<CGAL::Oriented_side>> side;
  bool on_cell_boundary = false;  // some vertex lies on P's boundary
};

ChainSides sides_of_chains(const std::vector<Epeck::Line_2>& edge, const std::vector<BoundaryChain>& chains) {
  const std::size_t m = edge.size();
  ChainSides out;
  for (const BoundaryChain& c : chains) {
    std::vector<CGAL::Oriented_side>& s = out.side.emplace_back(c.points.size() * m);
    for (std::size_t v = 0; v < c.points.size(); ++v) {
      bool outside = false, on_line = false;
      for (std::size_t i = 0; i < m; ++i) {
        s[v * m + i] = edge[i].oriented_side(c.points[v]);
        outside |= s[v * m + i] == CGAL::ON_NEGATIVE_SIDE;
        on_line |= s[v * m + i] == CGAL::ON_ORIENTED_BOUNDARY;
      }
      out.on_cell_boundary |= on_line && !outside;
    }
  }
  return out;
}

bool strictly_inside(const ChainSides& s, std::size_t chain, std::size_t v, std::size_t m) {
  for (std::size_t i = 0; i < m; ++i)
    if (s.side[chain][v * m + i] != CGAL::ON_POSITIVE_SIDE) return false;
  return true;
}

// Every meeting of a chain edge with an edge of P, each a proper crossing; nullopt (with the
// reason) when some corner of P lies on a chain edge or a chain edge overlaps an edge of P.
std::optional<std::vector<Crossing>> crossings(const std::vector<EPoint>& corner, const std::vector<Epeck::Line_2>& edge,
                                               const std::vector<BoundaryChain>& chains, const ChainSides& sides) {
  const std::size_t m = corner.size();
  std::vector<Crossing> out;
  for (std::size_t c = 0; c < chains.size(); ++c) {
    const std::vector<EPoint>& pts = chains[c].points;
    const std::size_t n = pts.size(), edges = chains[c].closed ? n : n - 1;
    for (std::size_t j = 0; j < edges; ++j) {
      const EPoint &a = pts[j], &b = pts[(j + 1) % n];
      for (std::size_t i = 0; i < m; ++i) {
        const CGAL::Oriented_side sa = sides.side[c][j * m + i], sb = sides.side[c][((j + 1) % n) * m + i];
        const EPoint &p = corner[i], &q = corner[(i + 1) % m];
        if (sa == CGAL::ON_ORIENTED_BOUNDARY && sb == CGAL::ON_ORIENTED_BOUNDARY) {
          // Along P's line: neither end is on P's boundary, but the edge may still overlap it.
          if (CGAL::do_intersect(Epeck::Segment_2(a, b), Epeck::Segment_2(p, q))) return std::nullopt;
          continue;
        }
        // An end on the line but off P's boundary: the edge meets the line there only.
        if (sa == CGAL::ON_ORIENTED_BOUNDARY || sb == CGAL::ON_ORIENTED_BOUNDARY || sa == sb) continue;
        const CGAL::Orientation op = CGAL::orientation(a, b, p), oq = CGAL::orientation(a, b, q);
        if (op == CGAL::COLLINEAR || oq == CGAL::COLLINEAR) return std::nullopt;  // a corner on the edge
        if (op == oq) continue;
        out.push_back({crossing_point(edge[i], Epeck::Line_2(a, b)), static_cast<int>(i), static_cast<int>(c),
                       static_cast<int>(j), sa == CGAL::ON_NEGATIVE_SIDE});
      }
    }
  }
  return out;
}

// The crossings' indices in the order along P's boundary (ccw from corner 0) and along the
// chains. No two crossings coincide in general position (Q's rings are disjoint and no chain
// vertex lies on P's boundary), so the order is strict.
std::vector<int> order_along_cell(const std::vector<Crossing>& x, const std::vector<EPoint>& corner) {
  std::vector<int> order(x.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    const Crossing &u = x[static_cast<std::size_t>(a)], &v = x[static_cast<std::size_t>(b)];
    if (u.p_edge != v.p_edge) return u.p_edge < v.p_edge;
    return CGAL::has_smaller_distance_to_point(corner[static_cast<std::size_t>(u.p_edge)], u.x, v.x);
  });
  return order;
}

std::vector<int> order_along_chains(const std::vector<Crossing>& x, const std::vector<BoundaryChain>& chains) {
  std::vector<int> order(x.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    const Crossing &u = x[static_cast<std::size_t>(a)], &v = x[static_cast<std::size_t>(b)];
    if (u.chain != v.chain) return u.chain < v.chain;
    if (u.chain_edge != v.chain_edge) return u.chain_edge < v.chain_edge;
    const EPoint& from = chains[static_cast<std::size_t>(u.chain)].points[static_cast<std::size_t>(u.chain_edge)];
    return CGAL::has_smaller_distance_to_point(from, u.x, v.x);
  });
  return order;
}

// Points from + 1 to `to` (indices mod n); all n of them when from == to and `all_around`.
void append_run(const std::vector<EPoint>& pts, int from, int to, bool all_around, std::vector<EPoint>& out) {
  if (from == to && !all_around) return;
  const int n = static_cast<int>(pts.size());
  int k = from;
  do {
    k = (k + 1) % n;
    out.push_back(pts[static_cast<std::size_t>(k)]);
  } while (k != to);
}

// How the crossings join: exit_of[e] for an entering crossing (the next crossing along its
// chain, where the chain leaves P) and enter_after[x] for an exit (the next crossing along P's
// boundary, where the next chain comes in). Empty when they do not alternate as they must.
struct Links {
  std::vector<int> exit_of, enter_after, pos_cell, pos_chain;
};

std::optional<Links> link(const std::vector<Crossing>& x, const std::vector<BoundaryChain>& chains,
                          const std::vector<EPoint>& corner) {
  const std::size_t n = x.size();
  Links l{std::vector<int>(n, -1), std::vector<int>(n, -1), std::vector<int>(n), std::vector<int>(n)};
  const std::vector<int> cell = order_along_cell(x, corner), chain = order_along_chains(x, chains);
  for (std::size_t s = 0; s < n; ++s) l.pos_cell[static_cast<std::size_t>(cell[s])] = static_cast<int>(s);
  for (std::size_t s = 0; s < n; ++s) l.pos_chain[static_cast<std::size_t>(chain[s])] = static_cast<int>(s);
  for (std::size_t s = 0; s < n; ++s) {
    const Crossing& a = x[static_cast<std::size_t>(chain[s])];
    if (!a.entering) continue;
    // The next crossing of the same chain; a closed chain wraps, an open one starts outside P.
    std::size_t t = s + 1;
    if (t == n || x[static_cast<std::size_t>(chain[t])].chain != a.chain) {
      if (!chains[static_cast<std::size_t>(a.chain)].closed) return std::nullopt;
      t = s;
      while (t > 0 && x[static_cast<std::size_t>(chain[t - 1])].chain == a.chain) --t;
    }
    if (x[static_cast<std::size_t>(chain[t])].entering) return std::nullopt;
    l.exit_of[static_cast<std::size_t>(chain[s])] = chain[t];
  }
  for (std::size_t s = 0; s < n; ++s) {
    const int e = cell[(s + 1) % n];
    if (x[static_cast<std::size_t>(cell[s])].entering || !x[static_cast<std::size_t>(e)].entering) {
      if (x[static_cast<std::size_t>(cell[s])].entering == x[static_cast<std::size_t>(e)].entering) return std::nullopt;
      continue;
    }
    l.enter_after[static_cast<std::size_t>(cell[s])] = e;
  }
  for (std::size_t e = 0; e < n; ++e)
    if (x[e].entering != (l.exit_of[e] >= 0)) return std::nullopt;
  return l;
}

// The outer rings of the pieces (ccw): from each entering crossing along its chain inside P to
// the exit, then along P's boundary inside Q to the next entering crossing, until closed; the
// edges along P's boundary go to `arcs` too.
std::optional<std::vector<std::vector<EPoint>>> trace_rings(const std::vector<Crossing>& x, const Links& l,
                                                            const std::vector<BoundaryChain>& chains,
                                                            const std::vector<EPoint>& corner,
                                                            const std::vector<LineLabel>& label,
                                                            std::vector<Epeck::Segment_2>& arcs,
                                                            std::vector<LineLabel>& arc_lines) {
  std::vector<std::vector<EPoint>> rings;
  std::vector<char> done(x.size(), 0);
  for (std::size_t start = 0; start < x.size(); ++start) {
    if (!x[start].entering || done[start]) continue;
    std::vector<EPoint>& ring = rings.emplace_back();
    std::size_t e = start;
    do {
      if (done[e]) return std::nullopt;  // a loop that does not come back to its start
      done[e] = 1;
      const auto out = static_cast<std::size_t>(l.exit_of[e]);
      const Crossing &in = x[e], &ex = x[out];
      ring.push_back(in.x);
      append_run(chains[static_cast<std::size_t>(in.chain)].points, in.chain_edge, ex.chain_edge,
                 l.pos_chain[out] < l.pos_chain[e], ring);
      ring.push_back(ex.x);
      const auto next = static_cast<std::size_t>(l.enter_after[out]);
      const std::size_t arc = ring.size() - 1;
      append_run(corner, ex.p_edge, x[next].p_edge, l.pos_cell[next] < l.pos_cell[out], ring);
      ring.push_back(x[next].x);  // (taken off again below: the loop adds it as the next start)
      for (std::size_t v = arc; v + 1 < ring.size(); ++v) {  // along P's edges ex.p_edge, ex.p_edge + 1, ...
        arcs.emplace_back(ring[v], ring[v + 1]);
        arc_lines.push_back(label[(static_cast<std::size_t>(ex.p_edge) + v - arc) % corner.size()]);
      }
      ring.pop_back();
      e = next;
    } while (e != start);
  }
  return rings;
}

// P ∩ Q when no chain crosses P's boundary: P with the holes inside it, or nothing, as corner
// 0 (on no chain) lies in Q or not. It may lie on C's boundary, and so on an edge of the outer
// ring that is no chain: that is inside the outer ring locally, so inside it.
DirectClip without_crossings(const std::vector<EPoint>& corner, const std::vector<LineLabel>& label,
                             const std::vector<BoundaryChain>& chains,
                             const std::vector<char>& inside_cell, const std::vector<EPoint>& outer_ring) {
  DirectClip out;
  if (!outer_ring.empty() &&
      CGAL::bounded_side_2(outer_ring.begin(), outer_ring.end(), corner[0], Epeck()) == CGAL::ON_UNBOUNDED_SIDE)
    return out;
  EPwh part{EPolygon(corner.begin(), corner.end())};
  for (std::size_t c = 0; c < chains.size(); ++c) {
    const std::vector<EPoint>& pts = chains[c].points;
    if (inside_cell[c]) {
      part.add_hole(EPolygon(pts.begin(), pts.end()));
    } else if (chains[c].hole &&
               CGAL::bounded_side_2(pts.begin(), pts.end(), corner[0], Epeck()) == CGAL::ON_BOUNDED_SIDE) {
      return out;  // P inside a hole
    }
  }
  for (std::size_t i = 0; i < corner.size(); ++i) out.cell_arcs.emplace_back(corner[i], corner[(i + 1) % corner.size()]);
  out.arc_lines = label;
  out.outcome = part.has_holes() ? ClipOutcome::pieces : ClipOutcome::whole;
  if (part.has_holes()) out.parts.push_back(std::move(part));
  return out;
}

}  // namespace

DirectClip clip_convex_cell(const std::vector<EPoint>& corner, const std::vector<Epeck::Line_2>& edge,
                            const std::vector<LineLabel>& label, const std::vector<BoundaryChain>& chains,
                            const std::vector<EPoint>& outer_ring) {
  const std::size_t m = corner.size();
  for (std::size_t i = 0; i < m; ++i)
    if (CGAL::orientation(corner[(i + m - 1) % m], corner[i], corner[(i + 1) % m]) != CGAL::LEFT_TURN)
      return {ClipOutcome::straight_corner, {}, {}, {}};
  const ChainSides sides = sides_of_chains(edge, chains);
  if (sides.on_cell_boundary) return {ClipOutcome::vertex_on_cell_boundary, {}, {}, {}};
  const auto x = crossings(corner, edge, chains, sides);
  if (!x) return {ClipOutcome::corner_on_chain, {}, {}, {}};
  // A hole without crossings lies wholly inside P or outside it (its vertex 0 says).
  std::vector<char> crossed(chains.size(), 0), inside_cell(chains.size(), 0);
  for (const Crossing& c : *x) crossed[static_cast<std::size_t>(c.chain)] = 1;
  for (std::size_t c = 0; c < chains.size(); ++c)
    inside_cell[c] = !crossed[c] && chains[c].hole && strictly_inside(sides, c, 0, m);
  if (x->empty()) return without_crossings(corner, label, chains, inside_cell, outer_ring);
  const auto links = link(*x, chains, corner);
  if (!links) return {ClipOutcome::unpaired_crossings, {}, {}, {}};
  DirectClip out{ClipOutcome::pieces, {}, {}, {}};
  const auto rings = trace_rings(*x, *links, chains, corner, label, out.cell_arcs, out.arc_lines);
  if (!rings) return {ClipOutcome::unpaired_crossings, {}, {}, {}};
  for (const std::vector<EPoint>& r : *rings) out.parts.emplace_back(EPolygon(r.begin(), r.end()));
  // Each hole inside P lies in one piece (it meets no piece's boundary): the one around its
  // vertex 0, or none when it lies in the part of P outside Q.
  for (std::size_t c = 0; c < chains.size(); ++c) {
    if (!inside_cell[c]) continue;
    const std::vector<EPoint>& pts = chains[c].points;
    for (EPwh& part : out.parts) {
      const EPolygon& b = part.outer_boundary();
      if (CGAL::bounded_side_2(b.vertices_begin(), b.vertices_end(), pts[0], Epeck()) == CGAL::ON_BOUNDED_SIDE) {
        part.add_hole(EPolygon(pts.begin(), pts.end()));
        break;
      }
    }
  }
  return out;
}

}  // namespace hovcov::detail
