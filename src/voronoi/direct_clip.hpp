// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Internal: a convex cell P (exact, ccw) cut by the nearby boundary of a region Q without the
// Boolean operations, when the configuration is in general position (region_cut.cpp keeps
// CGAL's Boolean operations as the exact path for every other one). Q's boundary near P comes
// as chains with Q on their left: holes (closed, clockwise), the outer ring (closed, ccw), or
// the runs of the outer ring's edges off C's boundary (open: their ends lie on C's boundary).
// General position, decided with exact predicates: no chain vertex on P's boundary, no corner
// of P on a chain edge. Then every meeting of P's boundary with a chain is a proper crossing,
// and the boundary of P ∩ Q is P's arcs inside Q and the chains' arcs inside P, joined at the
// crossings (Weiler-Atherton for a convex window); each crossing is formed once, as the meeting
// of a line of P with a chain edge's line, so that its lazy value stays shallow.
#include <CGAL/Polygon_with_holes_2.h>

#include <array>
#include <climits>
#include <vector>

#include "epeck_power.hpp"

namespace hovcov::detail {

// The line an edge lies on, as the pair of sites whose bisector it is (ascending), {-1 - i,
// -1 - i} for C's edge i, or unknown (an edge the Boolean operations made): two edges with the
// same known label are collinear by construction.
using LineLabel = std::array<int, 2>;
inline constexpr LineLabel kUnknownLine = {INT_MIN, INT_MIN};

struct BoundaryChain {
  std::vector<EPoint> points;
  bool closed = true;  // a ring; else a run from one point of C's boundary to another
  bool hole = false;
};

// What the direct clip found: the pieces, P whole (in closed Q), nothing of positive area, or
// a configuration it leaves to the Boolean operations (and why).
enum class ClipOutcome : char {
  pieces,
  whole,
  empty,
  straight_corner,          // P has a corner in the middle of a straight edge
  vertex_on_cell_boundary,  // a chain vertex lies on P's boundary
  corner_on_chain,          // a corner of P lies on a chain edge (or an edge overlaps one of P's)
  unpaired_crossings,       // the crossings do not alternate (never seen: a safety net)
  not_tried                 // (region_cut.cpp: a cell the clip was not asked about)
};

struct DirectClip {
  ClipOutcome outcome = ClipOutcome::empty;
  // outcome == pieces: the pieces of P ∩ Q (outer ring ccw, holes clockwise), as the Boolean
  // operations give them before canonical_parts (region_cut.cpp)
  std::vector<CGAL::Polygon_with_holes_2<Epeck>> parts;
  // outcome == pieces or whole: the pieces' boundary edges along P's boundary. The others lie
  // along Q's boundary, where two cells' pieces (both on Q's side of it, interiors disjoint)
  // never share a segment of positive length: the adjacency test needs only these.
  std::vector<Epeck::Segment_2> cell_arcs;
  std::vector<LineLabel> arc_lines;  // the label of each arc's line (P's edge's)
};

// `corner` (>= 3, ccw, positive area) and `edge` (edge i, from corner i to corner i + 1, with P
// on its positive side, labelled `label[i]`) are P; `chains` are Q's boundary near P (every chain that meets P);
// `outer_ring` is Q's outer ring (ccw), empty when it is convex.
DirectClip clip_convex_cell(const std::vector<EPoint>& corner, const std::vector<Epeck::Line_2>& edge,
                            const std::vector<LineLabel>& label, const std::vector<BoundaryChain>& chains,
                            const std::vector<EPoint>& outer_ring);

}  // namespace hovcov::detail
