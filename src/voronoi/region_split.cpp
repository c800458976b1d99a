// SPDX-License-Identifier: GPL-3.0-or-later
#include "region_split.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <numeric>
#include <utility>

#include "hovcov/config.hpp"
#include "hovcov/geometry/clip_convex.hpp"
#include "for_chunks.hpp"

namespace hovcov::detail {

namespace {

double coord(const Vec2& v, int axis) { return axis == 0 ? v.x() : v.y(); }
Vec2 make(int axis, double along, double across) { return axis == 0 ? Vec2(along, across) : Vec2(across, along); }

// The point of edge a-b (crossing coordinate c strictly) at coordinate c, exactly on the edge,
// or nullopt when no double near the rounded crossing is.
std::optional<Vec2> exact_crossing(const Vec2& a, const Vec2& b, double c, int axis) {
  const int other = 1 - axis;
  const double t = (c - coord(a, axis)) / (coord(b, axis) - coord(a, axis));
  double y = coord(a, other) + t * (coord(b, other) - coord(a, other));
  using P = CGAL::Epick::Point_2;
  const P pa(a.x(), a.y()), pb(b.x(), b.y());
  auto on_edge = [&](double w) {
    const Vec2 p = make(axis, c, w);
    return CGAL::orientation(pa, pb, P(p.x(), p.y())) == CGAL::COLLINEAR;
  };
  if (on_edge(y)) return make(axis, c, y);
  double up = y, down = y;
  for (int step = 0; step < 4; ++step) {
    up = std::nextafter(up, HUGE_VAL);
    down = std::nextafter(down, -HUGE_VAL);
    if (on_edge(up)) return make(axis, c, up);
    if (on_edge(down)) return make(axis, c, down);
  }
  return std::nullopt;
}

// Q's part with coordinate <= c (keep_below) or >= c, counter-clockwise like Q; nullopt when a
// chord's end is no double point of Q's edge.
std::optional<Points> part_of(const Points& q, double c, int axis, bool keep_below) {
  Points out;
  // (The sign of a difference of doubles is exact.)
  auto side = [&](const Vec2& p) { return keep_below ? c - coord(p, axis) : coord(p, axis) - c; };
  auto cross = [&](const Vec2& a, const Vec2& b, double, double) { return exact_crossing(a, b, c, axis); };
  if (!clip_convex(q, side, out, cross)) return std::nullopt;
  if (out.size() < 3) return std::nullopt;
  return out;
}

}  // namespace

std::optional<RegionSplit> plan_split(const Points& sites, const Points& region_ccw, const BuildSettings& settings) {
  if (static_cast<int>(sites.size()) < settings.split_min_sites) return std::nullopt;
  double lo[2] = {HUGE_VAL, HUGE_VAL}, hi[2] = {-HUGE_VAL, -HUGE_VAL}, scale = 0.0;
  for (const Vec2& q : region_ccw)
    for (int a = 0; a < 2; ++a) {
      lo[a] = std::min(lo[a], coord(q, a));
      hi[a] = std::max(hi[a], coord(q, a));
      scale = std::max(scale, std::abs(coord(q, a)));
    }
  RegionSplit split;
  split.axis = hi[1] - lo[1] > hi[0] - lo[0] ? 1 : 0;  // across Q's longer extent
  const int axis = split.axis;
  const double extent = hi[axis] - lo[axis];
  // Two reports of one vertex: each within vertex_rounding_rel_precision * (|coordinate| +
  // scale) of the exact vertex, and |coordinate| <= scale inside Q.
  split.tolerance = 8 * config::vertex_rounding_rel_precision * scale;
  split.zone = std::ldexp(extent, -24);
  const double delta = std::ldexp(extent, -12);
  if (!(split.zone > 1e3 * split.tolerance)) return std::nullopt;  // Q too small for its offset

  double at;
  if (settings.split_at) {
    at = *settings.split_at;
  } else {
    // The sites' median (the parts' work grows with their sites), kept in Q's middle half.
    std::vector<double> c(sites.size());
    for (std::size_t i = 0; i < sites.size(); ++i) c[i] = coord(sites[i], axis);
    std::nth_element(c.begin(), c.begin() + c.size() / 2, c.end());
    at = std::clamp(c[c.size() / 2], lo[axis] + 0.25 * extent, hi[axis] - 0.25 * extent);
  }
  // A few nearby places where the chords' ends may be exact on Q's edges.
  for (int attempt = 0; attempt < 9; ++attempt) {
    const double shift = (attempt % 2 == 1 ? 1 : -1) * ((attempt + 1) / 2) * std::ldexp(extent, -8);
    const double middle = at + shift;
    if (!(lo[axis] < middle - delta && middle + delta < hi[axis])) continue;
    auto lower = part_of(region_ccw, middle + delta, axis, true);
    auto upper = part_of(region_ccw, middle - delta, axis, false);
    if (!lower || !upper) continue;
    split.at = middle;
    split.delta = delta;
    split.box_min = Vec2(lo[0], lo[1]);
    split.box_max = Vec2(hi[0], hi[1]);
    split.lower = std::move(*lower);
    split.upper = std::move(*upper);
    return split;
  }
  return std::nullopt;
}

constexpr int kMaxRestrictedOrder = 32;
constexpr int kMaxRings = 12;

std::vector<int> part_sites(const Points& sites, const RegionSplit& split, bool lower, int k, bool pass_over) {
  const int n = static_cast<int>(sites.size()), axis = split.axis, other = 1 - axis;
  // Mirror the upper part onto the lower one's orientation: "along" grows away from the part.
  const double sign = lower ? 1.0 : -1.0;
  const double chord = sign * (lower ? split.at + split.delta : split.at - split.delta);
  auto along = [&](const Vec2& p) { return sign * coord(p, axis); };
  const double a0 = lower ? split.box_min[axis] : -split.box_max[axis];  // the part's far end
  const double b0 = split.box_min[other], b1 = split.box_max[other];
  // Boxes over the part's bounding box, about two sites each (sites outside it go to the
  // nearest box: any k sites give an upper bound, near ones a tight one).
  auto all = [n] {  // no restriction
    std::vector<int> every(n);
    std::iota(every.begin(), every.end(), 0);
    return every;
  };
  // Beyond a few rings of boxes the search costs more than the sites it would leave out.
  if (k > kMaxRestrictedOrder) return all();
  const double len_a = chord - a0, len_b = b1 - b0;
  // At most n / 2 boxes, shaped like the part.
  const double boxes = std::max(1.0, n / 2.0), aspect = std::sqrt(len_a / len_b);
  const int na = static_cast<int>(std::clamp(std::round(std::sqrt(boxes) * aspect), 1.0, boxes));
  const int nb = static_cast<int>(std::clamp(std::floor(boxes / na), 1.0, boxes));
  const double ha = len_a / na, hb = len_b / nb;
  auto box_of = [&](const Vec2& p) {
    const int ia = std::clamp(static_cast<int>(std::floor((along(p) - a0) / ha)), 0, na - 1);
    const int ib = std::clamp(static_cast<int>(std::floor((coord(p, other) - b0) / hb)), 0, nb - 1);
    return ia * nb + ib;
  };
  std::vector<int> start(static_cast<std::size_t>(na) * nb + 1, 0), in_box(n), box_of_site(n);
  for (int i = 0; i < n; ++i) ++start[(box_of_site[i] = box_of(sites[i])) + 1];
  for (std::size_t i = 1; i < start.size(); ++i) start[i] += start[i - 1];
  {
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (int i = 0; i < n; ++i) in_box[fill[box_of_site[i]]++] = i;
  }
  // Per box, the extremes of its sites' coordinates: a bound of the farthest distance from a
  // box of the grid to its sites without visiting them (empty boxes keep +inf/-inf).
  const std::size_t num_boxes = static_cast<std::size_t>(na) * nb;
  std::vector<double> min_a(num_boxes, HUGE_VAL), max_a(num_boxes, -HUGE_VAL), min_b(num_boxes, HUGE_VAL),
      max_b(num_boxes, -HUGE_VAL);
  for (std::size_t box = 0; box < num_boxes; ++box)
    for (int t = start[box]; t < start[box + 1]; ++t) {
      const Vec2& p = sites[in_box[t]];
      min_a[box] = std::min(min_a[box], along(p)), max_a[box] = std::max(max_a[box], along(p));
      min_b[box] = std::min(min_b[box], coord(p, other)), max_b[box] = std::max(max_b[box], coord(p, other));
    }
  // Calls visit(box) for the boxes of ring r around (ia, ib): whole rows at distance r, the two
  // ends of the rows between.
  auto for_ring = [&](int ia, int ib, int r, auto&& visit) {
    const int ja0 = std::max(0, ia - r), ja1 = std::min(na - 1, ia + r);
    const int jb0 = std::max(0, ib - r), jb1 = std::min(nb - 1, ib + r);
    for (int ja = ja0; ja <= ja1; ++ja) {
      if (std::abs(ja - ia) == r) {
        for (int jb = jb0; jb <= jb1; ++jb) visit(ja * nb + jb);
      } else {
        if (ib - r >= 0) visit(ja * nb + ib - r);
        if (r > 0 && ib + r < nb) visit(ja * nb + ib + r);
      }
    }
  };
  // reach: the largest "along" any point of the part has its k nearest within. Per box: rings
  // of boxes around it until k sites are in, then one more ring, and the k-th smallest of the
  // distances from the box's farthest point to those sites.
  double reach = -HUGE_VAL;
  std::vector<double> far;
  // Rows nearest the chord first: they set the reach, and a box whose cheap bound (the rings'
  // coordinate extremes, no site visited) cannot raise it is passed over. Every operation of the
  // bound is monotone in rounding, so it is never below the box's own figure, and the reach is
  // the same as with every box visited.
  for (int ia = na - 1; ia >= 0; --ia)
    for (int ib = 0; ib < nb; ++ib) {
      const double lo_a = a0 + ia * ha, hi_a = ia + 1 == na ? chord : a0 + (ia + 1) * ha;
      const double lo_b = b0 + ib * hb, hi_b = ib + 1 == nb ? b1 : b0 + (ib + 1) * hb;
      int count = 0, r = 0;
      double bound_a = 0.0, bound_b = 0.0;
      for (;; ++r) {
        if (r + 1 > kMaxRings) return all();  // sparse sites near this box: no restriction
        for_ring(ia, ib, r, [&](int box) {
          if (start[box] == start[box + 1]) return;
          count += start[box + 1] - start[box];
          bound_a = std::max({bound_a, max_a[box] - lo_a, hi_a - min_a[box]});
          bound_b = std::max({bound_b, max_b[box] - lo_b, hi_b - min_b[box]});
        });
        if (count >= k) break;
      }
      if (pass_over && hi_a + std::sqrt(bound_a * bound_a + bound_b * bound_b) <= reach) continue;
      far.clear();
      for (int ring = 0; ring <= r + 1; ++ring)
        for_ring(ia, ib, ring, [&](int box) {
          for (int t = start[box]; t < start[box + 1]; ++t) {
            const Vec2& p = sites[in_box[t]];
            const double da = std::max(std::abs(along(p) - lo_a), std::abs(along(p) - hi_a));
            const double db = std::max(std::abs(coord(p, other) - lo_b), std::abs(coord(p, other) - hi_b));
            far.push_back(std::sqrt(da * da + db * db));
          }
        });
      std::nth_element(far.begin(), far.begin() + (k - 1), far.end());
      reach = std::max(reach, hi_a + far[k - 1]);
    }
  // Rounded up well beyond the rounding of the distances.
  reach += 1e-9 * (std::abs(reach) + len_a + len_b);
  std::vector<int> keep;
  keep.reserve(n);
  for (int i = 0; i < n; ++i)
    if (along(sites[i]) <= reach) keep.push_back(i);
  return keep;
}

namespace {

// The run of `poly`'s vertices that are not `beyond`, in order, starting after the beyond run;
// nullopt unless both runs are contiguous and non-empty.
template <class Beyond>
std::optional<Points> kept_run(const Points& poly, const Beyond& beyond) {
  const std::size_t m = poly.size();
  std::size_t start = m;
  for (std::size_t i = 0; i < m; ++i)
    if (beyond(poly[(i + m - 1) % m]) && !beyond(poly[i])) {
      if (start != m) return std::nullopt;  // two kept runs
      start = i;
    }
  if (start == m) return std::nullopt;
  Points run;
  for (std::size_t i = 0; i < m && !beyond(poly[(start + i) % m]); ++i) run.push_back(poly[(start + i) % m]);
  return run;
}

}  // namespace

std::optional<KSetResult> merge_parts(KSetResult& lower, KSetResult& upper, const RegionSplit& split, const Parallelism& parallel) {
  const int axis = split.axis;
  const double at = split.at, zone = split.zone;
  auto c = [axis](const Vec2& v) { return coord(v, axis); };
  // Which piece(s) each cell of Q comes from (both lists sorted by T, so is the merge).
  const int nl = static_cast<int>(lower.cells.size()), nu = static_cast<int>(upper.cells.size());
  std::vector<int> index_lower(nl), index_upper(nu);
  struct Source {
    int lower, upper;  // -1: not in that part
  };
  std::vector<Source> source;
  source.reserve(std::max(nl, nu));
  for (int a = 0, b = 0; a < nl || b < nu;) {
    const int r = static_cast<int>(source.size());
    if (b == nu || (a < nl && lower.cells[a].sites < upper.cells[b].sites)) {
      index_lower[a] = r;
      source.push_back({a++, -1});
    } else if (a == nl || upper.cells[b].sites < lower.cells[a].sites) {
      index_upper[b] = r;
      source.push_back({-1, b++});
    } else {
      index_lower[a] = r, index_upper[b] = r;
      source.push_back({a++, b++});
    }
  }
  const int cells = static_cast<int>(source.size());
  KSetResult out;
  out.cells.resize(cells);
  out.adjacency.resize(cells);
  std::vector<char> failed(cells, 0);
  auto remap = [](std::vector<int>& list, const std::vector<int>& index) {
    for (int& d : list) d = index[d];  // increasing: stays ascending
  };
  for_chunks(parallel, cells, 1024, [&](int begin, int end) {
    for (int r = begin; r < end; ++r) {
      const auto [a, b] = source[r];
      KSetCell& cell = out.cells[r];
      std::vector<int>& adj = out.adjacency[r];
      if (b < 0 || a < 0) {
        KSetResult& part = b < 0 ? lower : upper;
        const int i = b < 0 ? a : b;
        cell = std::move(part.cells[i]);
        adj = std::move(part.adjacency[i]);
        remap(adj, b < 0 ? index_lower : index_upper);
        continue;
      }
      std::vector<int>& lo_adj = lower.adjacency[a];
      std::vector<int>& up_adj = upper.adjacency[b];
      remap(lo_adj, index_lower);
      remap(up_adj, index_upper);
      adj.reserve(lo_adj.size() + up_adj.size());
      std::set_union(lo_adj.begin(), lo_adj.end(), up_adj.begin(), up_adj.end(), std::back_inserter(adj));
      KSetCell& lo = lower.cells[a];
      KSetCell& up = upper.cells[b];
      auto lo_beyond = [&](const Vec2& v) { return c(v) > at + zone; };
      auto up_beyond = [&](const Vec2& v) { return c(v) < at - zone; };
      // A piece that stays clear of its chord is the whole cell.
      if (std::none_of(lo.polygon.begin(), lo.polygon.end(), lo_beyond)) {
        cell = std::move(lo);
        continue;
      }
      if (std::none_of(up.polygon.begin(), up.polygon.end(), up_beyond)) {
        cell = std::move(up);
        continue;
      }
      auto left = kept_run(lo.polygon, lo_beyond);
      auto right = kept_run(up.polygon, up_beyond);
      if (lo.moments || up.moments || !left || !right) {
        failed[r] = 1;
        continue;
      }
      // Counter-clockwise the lower run, then the upper one, whose ends near the middle repeat
      // the lower run's ends.
      cell.sites = std::move(lo.sites);
      cell.polygon = std::move(*left);
      const std::size_t lower_count = cell.polygon.size();
      for (const Vec2& v : *right) {
        bool repeat = false;
        if (std::abs(c(v) - at) <= 2 * zone)
          for (std::size_t i = 0; i < lower_count && !repeat; ++i) {
            const Vec2& u = cell.polygon[i];
            repeat = std::abs(c(u) - at) <= 2 * zone && std::abs(u.x() - v.x()) <= split.tolerance &&
                     std::abs(u.y() - v.y()) <= split.tolerance;
          }
        if (!repeat) cell.polygon.push_back(v);
      }
    }
  });
  if (std::find(failed.begin(), failed.end(), 1) != failed.end()) return std::nullopt;
  return out;
}

}  // namespace hovcov::detail
