// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// clip_convex: the plain double half-plane clip of a convex polygon (one Sutherland-Hodgman
/// step), for every consumer that needs no certificate (figures, raster pieces, bisector pieces,
/// the parts of a split build). The order-k construction's certified clip is another one
/// (src/voronoi/tagged_clip.hpp): it must know which lines a vertex lies on.
///
/// In: a convex polygon (any orientation, no closing repeat), an affine `side` (side(p) >= 0:
/// keep), optionally a `cross(a, b, sa, sb)` giving the point of the edge a-b where the side is 0
/// (std::optional<Vec2>; nullopt makes the clip fail). Out: the kept part, in the same
/// orientation: every vertex with side >= 0 in order, and on each edge whose ends lie strictly on
/// opposite sides the crossing point. No vertex is merged or dropped here: merge_repeats removes
/// consecutive repeats for the consumers that want them gone.
#include <optional>

#include "hovcov/geometry/vec2.hpp"

namespace hovcov {

/// The default crossing: a + (b - a) sa / (sa - sb).
struct LinearCrossing {
  std::optional<Vec2> operator()(const Vec2& a, const Vec2& b, double sa, double sb) const {
    return a + (sa / (sa - sb)) * (b - a);
  }
};

/// `out` (cleared first; its capacity is reused) becomes the part of `poly` where side >= 0.
/// Poly: Points, or any type with size(), operator[], clear() and push_back(Vec2).
/// @return false when `cross` gave no point (then `out` is unspecified).
template <class Poly, class Side, class Cross = LinearCrossing>
bool clip_convex(const Poly& poly, const Side& side, Poly& out, const Cross& cross = {}) {
  out.clear();
  const std::size_t n = poly.size();
  if (n == 0) return true;
  double s_first = side(poly[0]), s_here = s_first;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[(i + 1) % n];
    const double sa = s_here, sb = i + 1 < n ? side(b) : s_first;
    if (sa >= 0) out.push_back(a);
    if ((sa < 0 && sb > 0) || (sa > 0 && sb < 0)) {
      const std::optional<Vec2> x = cross(a, b, sa, sb);
      if (!x) return false;
      out.push_back(*x);
    }
    s_here = sb;
  }
  return true;
}

/// Removes consecutive repeated vertices of a closed polygon (the last one against the first too).
template <class Poly>
void merge_repeats(Poly& poly) {
  Poly kept;
  for (std::size_t i = 0; i < poly.size(); ++i)
    if (kept.size() == 0 || !(kept[kept.size() - 1] == poly[i])) kept.push_back(poly[i]);
  while (kept.size() > 1 && kept[0] == kept[kept.size() - 1]) kept.pop_back();
  poly = kept;
}

}  // namespace hovcov
