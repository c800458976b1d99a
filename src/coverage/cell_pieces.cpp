// SPDX-License-Identifier: GPL-3.0-or-later
#include "cell_pieces.hpp"

#include "hovcov/geometry/clip_convex.hpp"

namespace hovcov::coverage::detail {
namespace {

void finish(Points& piece) {
  while (piece.size() > 1 && piece.front() == piece.back()) piece.pop_back();
  if (piece.size() < 3 || !(twice_signed_area(piece) > 0)) piece.clear();
}

}  // namespace

double twice_signed_area(const Points& p) {
  double s = 0;
  for (std::size_t i = 1; i + 1 < p.size(); ++i) {
    const Vec2 u = p[i] - p[0], v = p[i + 1] - p[0];
    s += u.x() * v.y() - u.y() * v.x();
  }
  return s;
}

void split_by_bisector(const Points& polygon, const Vec2& a, const Vec2& b, Points& near_a,
                       Points& near_b) {
  const Vec2 mid = 0.5 * (a + b), normal = b - a;
  // side(v) <= 0: v is at least as close to a as to b.
  auto side = [&](const Vec2& v) { return (v - mid).dot(normal); };
  clip_convex(polygon, [&](const Vec2& v) { return -side(v); }, near_a);
  clip_convex(polygon, side, near_b);
  merge_repeats(near_a);
  merge_repeats(near_b);
  finish(near_a);
  finish(near_b);
}

std::vector<Points> cut_by_bisectors(const Points& polygon, const Points& sites) {
  std::vector<Points> pieces{polygon};
  std::vector<Points> next;
  Points near_a, near_b;
  for (std::size_t s = 0; s < sites.size(); ++s)
    for (std::size_t t = s + 1; t < sites.size(); ++t) {
      if (sites[s] == sites[t]) continue;
      next.clear();
      for (const Points& piece : pieces) {
        split_by_bisector(piece, sites[s], sites[t], near_a, near_b);
        if (!near_a.empty()) next.push_back(near_a);
        if (!near_b.empty()) next.push_back(near_b);
      }
      pieces.swap(next);
    }
  return pieces;
}

}  // namespace hovcov::coverage::detail
