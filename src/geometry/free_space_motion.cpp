// SPDX-License-Identifier: GPL-3.0-or-later
#include "hovcov/geometry/free_space_motion.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace hovcov {
namespace {

struct Edge {
  Vec2 a, b;
};

std::vector<Edge> edges_of(const Region& q) {
  std::vector<Edge> out;
  auto add = [&](const Points& ring) {
    for (std::size_t i = 0; i < ring.size(); ++i) out.push_back({ring[i], ring[(i + 1) % ring.size()]});
  };
  add(q.outer());
  for (const Points& h : q.holes()) add(h);
  return out;
}

double cross(const Vec2& u, const Vec2& v) { return u.x() * v.y() - u.y() * v.x(); }

// In Q up to the slack.
bool in_free_space(const Region& q, const Vec2& p, double slack) {
  return q.contains(p) || (nearest_point_in(q, p) - p).norm() <= slack;
}

// Parameters t in [0, 1] where the path a + t (b - a) meets the edge (the ends of a collinear
// overlap included), each with the edge.
void crossings(const Vec2& a, const Vec2& b, const Edge& e, int edge, std::vector<std::pair<double, int>>& out) {
  const Vec2 d = b - a, f = e.b - e.a, w = e.a - a;
  const double den = cross(d, f);
  const double len2 = d.squaredNorm();
  if (den != 0.0) {
    const double t = cross(w, f) / den, s = cross(w, d) / den;
    if (t >= 0.0 && t <= 1.0 && s >= -1e-12 && s <= 1.0 + 1e-12) out.emplace_back(t, edge);
    return;
  }
  if (std::abs(cross(w, d)) > 1e-12 * std::sqrt(len2) * std::max(1.0, w.norm())) return;  // parallel, apart
  for (const Vec2& end : {e.a, e.b}) {
    const double t = (end - a).dot(d) / len2;
    if (t >= 0.0 && t <= 1.0) out.emplace_back(t, edge);
  }
}

// The straight part: where the path from a to b first leaves Q (t = 1: never), with the edge
// it meets there (-1 for none).
std::pair<double, int> first_exit(const Region& q, const std::vector<Edge>& edges, const Vec2& a, const Vec2& b,
                                  double slack) {
  if (a == b) return {1.0, -1};
  std::vector<std::pair<double, int>> ts{{0.0, -1}, {1.0, -1}};
  for (std::size_t e = 0; e < edges.size(); ++e) crossings(a, b, edges[e], static_cast<int>(e), ts);
  std::sort(ts.begin(), ts.end());
  for (std::size_t i = 0; i + 1 < ts.size(); ++i) {
    const double t0 = ts[i].first, t1 = ts[i + 1].first;
    if (!(t1 > t0)) continue;
    if (!in_free_space(q, a + 0.5 * (t0 + t1) * (b - a), slack)) {
      // The edge met at t0 (any edge through that parameter).
      int edge = -1;
      for (std::size_t j = 0; j <= i; ++j)
        if (ts[j].first == t0 && ts[j].second >= 0) edge = ts[j].second;
      return {t0, edge};
    }
  }
  return {1.0, -1};
}

// a + t (b - a), pulled back towards a until it is in Q up to the slack (a is).
Vec2 stop_at(const Region& q, const Vec2& a, const Vec2& b, double t, double slack) {
  Vec2 p = a + t * (b - a);
  for (int i = 0; i < 60 && !in_free_space(q, p, slack); ++i) {
    t *= 0.5;
    p = a + t * (b - a);
  }
  return in_free_space(q, p, slack) ? p : a;
}

}  // namespace

Vec2 move_in_free_space(const Region& region, const Vec2& from, const Vec2& to) {
  const double slack = config::free_space_slack * std::max(1.0, largest_abs_coordinate(region.outer()));
  const Vec2 start = in_free_space(region, from, slack) ? from : nearest_point_in(region, from);
  const std::vector<Edge> edges = edges_of(region);
  const auto [t, edge] = first_exit(region, edges, start, to, slack);
  if (edge < 0 && t >= 1.0) return in_free_space(region, to, slack) ? to : stop_at(region, start, to, 1.0, slack);
  const Vec2 stop = stop_at(region, start, to, t, slack);
  const Vec2 rest = to - stop;
  // Slide along the edge met (at a corner: the one of the edges through the stop that goes
  // farther), itself stopped where it would leave Q.
  Vec2 best = stop;
  for (std::size_t e = 0; e < edges.size(); ++e) {
    if (static_cast<int>(e) != edge) {
      const Vec2 f = edges[e].b - edges[e].a;
      const double s = (stop - edges[e].a).dot(f) / f.squaredNorm();
      if (s < 0 || s > 1 || (edges[e].a + s * f - stop).norm() > slack) continue;  // not through the stop
    }
    const Vec2 f = (edges[e].b - edges[e].a).normalized();
    const Vec2 slide_to = stop + rest.dot(f) * f;
    const auto [ts, unused] = first_exit(region, edges, stop, slide_to, slack);
    (void)unused;
    const Vec2 end = stop_at(region, stop, slide_to, ts, slack);
    if ((end - stop).squaredNorm() > (best - stop).squaredNorm()) best = end;
  }
  return best;
}

Vec2 stop_in_free_space(const Region& region, const Vec2& from, const Vec2& to) {
  const double slack = config::free_space_slack * std::max(1.0, largest_abs_coordinate(region.outer()));
  const Vec2 start = in_free_space(region, from, slack) ? from : nearest_point_in(region, from);
  const auto [t, edge] = first_exit(region, edges_of(region), start, to, slack);
  if (edge < 0 && t >= 1.0 && in_free_space(region, to, slack)) return to;
  return stop_at(region, start, to, std::min(t, 1.0), slack);
}

}  // namespace hovcov
