// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Internal: the one tagged half-plane clip of the construction, written once over its
// arithmetic. A convex polygon whose vertices carry tags (the lines through them: a neighbour
// u >= 0's radical axis, Q's edge e as -1-e) is cut by one more half-plane, whose tag the new
// vertices and the vertices on its line receive. A new vertex is where the cutting line meets
// the line of a tag that both ends of the cut edge share: intersections are always taken
// between primitive lines, never through constructed points, which keeps enclosures tight.
//
// The arithmetic comes in as two callables:
//   side(v)      +1 inside, 0 on the line, -1 outside, or kUncertainSide;
//   cut(a, b, t) the vertex (tags not needed) where the edge a-b, on tag t's line (kNoTag when
//                a and b share none), meets the cutting line; nullopt when that is uncertain.
// The interval policy (certified_cells.cpp) answers kUncertainSide for every sign it cannot
// certify, so it never sees a vertex on the line; the exact policy (epeck_power.cpp) never
// answers uncertain.
#include <boost/container/small_vector.hpp>

#include <algorithm>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

namespace hovcov::detail {

// Lines through a clipped vertex: neighbour ids u >= 0 (radical axis with u) and Q's edges e
// as -1-e.
using Tags = boost::container::small_vector<int, 4>;

inline constexpr int kUncertainSide = 2;
inline constexpr int kNoTag = std::numeric_limits<int>::min();

enum class ClipStep {
  kept,       // the polygon is the part inside (perhaps all of it)
  empty,      // no interior left (the polygon is cleared)
  uncertain,  // a sign or a crossing was uncertain (the polygon is unspecified)
};

// Working space of clip_tagged, reused across calls.
template <class Vertex>
struct ClipBuffers {
  std::vector<Vertex> next;
  std::vector<int> side;
};

// `poly` (convex, ccw, tagged) becomes its part in the closed half-plane side >= 0; vertices on
// the line and new vertices receive `tag`.
template <class Vertex, class Side, class Cut>
ClipStep clip_tagged(std::vector<Vertex>& poly, int tag, const Side& side_of, const Cut& cut,
                     ClipBuffers<Vertex>& buffers) {
  std::vector<int>& side = buffers.side;
  side.clear();
  bool any_in = false, any_out = false;
  for (const Vertex& v : poly) {
    const int s = side_of(v);
    if (s == kUncertainSide) return ClipStep::uncertain;
    side.push_back(s);
    any_in |= s > 0;
    any_out |= s < 0;
  }
  if (!any_in) {  // in the closed outer half-plane: no interior left
    poly.clear();
    return ClipStep::empty;
  }
  if (!any_out) {
    for (std::size_t i = 0; i < poly.size(); ++i)
      if (side[i] == 0) poly[i].tags.push_back(tag);
    return ClipStep::kept;
  }
  std::vector<Vertex>& next = buffers.next;
  next.clear();
  const std::size_t m = poly.size();
  for (std::size_t i = 0; i < m; ++i) {
    const std::size_t i1 = (i + 1) % m;
    if (side[i] >= 0) {
      next.push_back(poly[i]);
      if (side[i] == 0) next.back().tags.push_back(tag);
    }
    if (side[i] * side[i1] >= 0) continue;  // no strict crossing
    Tags common;  // the new vertex lies on every line through both ends
    for (int t : poly[i].tags)
      if (std::find(poly[i1].tags.begin(), poly[i1].tags.end(), t) != poly[i1].tags.end()) common.push_back(t);
    std::optional<Vertex> v = cut(poly[i], poly[i1], common.empty() ? kNoTag : common.front());
    if (!v) return ClipStep::uncertain;
    v->tags = std::move(common);
    v->tags.push_back(tag);
    next.push_back(std::move(*v));
  }
  std::swap(poly, next);
  return ClipStep::kept;
}

}  // namespace hovcov::detail
