// SPDX-License-Identifier: GPL-3.0-or-later
#include "support/configurations.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

namespace hovcov::test {
namespace {

struct Box {
  Vec2 lo, hi;
  Vec2 extent() const { return hi - lo; }
  Vec2 middle() const { return 0.5 * (lo + hi); }
};

Box bounding_box(const Points& pts) {
  Box b{pts.front(), pts.front()};
  for (const Vec2& p : pts) {
    b.lo = b.lo.cwiseMin(p);
    b.hi = b.hi.cwiseMax(p);
  }
  return b;
}

/// Largest power of two <= x (x > 0).
double power_of_two_below(double x) { return std::exp2(std::floor(std::log2(x))); }

/// Rounds x to a multiple of `step` (a power of two), so that sums with multiples of `step`
/// stay exact.
double snap(double x, double step) { return std::round(x / step) * step; }

/// Closed-region membership in double (the sampling does not need exactness).
bool inside(const Points& ccw, const Vec2& q) {
  for (std::size_t i = 0; i < ccw.size(); ++i) {
    const Vec2& a = ccw[i];
    const Vec2& b = ccw[(i + 1) % ccw.size()];
    const double cross = (b.x() - a.x()) * (q.y() - a.y()) - (b.y() - a.y()) * (q.x() - a.x());
    if (cross < 0) return false;
  }
  return true;
}

}  // namespace

std::vector<RegionKind> all_region_kinds() {
  return {RegionKind::square, RegionKind::triangle, RegionKind::hexagon, RegionKind::sliver};
}

std::string to_string(RegionKind kind) {
  switch (kind) {
    case RegionKind::square: return "square";
    case RegionKind::triangle: return "triangle";
    case RegionKind::hexagon: return "hexagon";
    case RegionKind::sliver: return "sliver";
  }
  return "?";
}

Points region_outline(RegionKind kind) {
  switch (kind) {
    case RegionKind::square: return {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    case RegionKind::triangle: return {{0, 0}, {1, 0}, {0.375, 0.875}};
    case RegionKind::hexagon: {
      Points h;
      for (int i = 0; i < 6; ++i) {
        const double a = i * std::numbers::pi / 3;
        h.emplace_back(0.5 + std::cos(a), 0.5 + std::sin(a));
      }
      return h;
    }
    case RegionKind::sliver: return {{0, 0}, {1, 0}, {1, 0.001}, {0, 0.001}};
  }
  throw std::logic_error("region_outline: unknown kind");
}

Points random_sites_in(const Points& region, int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const Box b = bounding_box(region);
  std::uniform_real_distribution<double> ux(b.lo.x(), b.hi.x()), uy(b.lo.y(), b.hi.y());
  Points sites;
  while (static_cast<int>(sites.size()) < n) {
    const Vec2 q(ux(rng), uy(rng));
    if (inside(region, q)) sites.push_back(q);
  }
  return sites;
}

Points perturbed(const Points& sites, double eps, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-eps, eps);
  double scale = 0;
  for (const Vec2& p : sites) scale = std::max(scale, p.cwiseAbs().maxCoeff());
  scale = std::max(scale, 1.0);
  Points out = sites;
  for (Vec2& p : out) p += scale * Vec2(u(rng), u(rng));
  return out;
}

Points grid_sites(const Points& region, int per_side) {
  const Box b = bounding_box(region);
  Points sites;
  for (int j = 0; j < per_side; ++j) {
    for (int i = 0; i < per_side; ++i) {
      sites.emplace_back(b.lo.x() + (i + 0.5) / per_side * b.extent().x(),
                         b.lo.y() + (j + 0.5) / per_side * b.extent().y());
    }
  }
  return sites;
}

Points circle_sites(const Points& region, bool with_centre) {
  const Box b = bounding_box(region);
  // Radius 5 * step fits in 0.4 of the smaller extent; centre snapped to the step grid.
  const double step = power_of_two_below(0.4 * b.extent().minCoeff() / 5);
  const Vec2 c(snap(b.middle().x(), step), snap(b.middle().y(), step));
  const int pts[12][2] = {{5, 0}, {4, 3}, {3, 4}, {0, 5}, {-3, 4}, {-4, 3},
                          {-5, 0}, {-4, -3}, {-3, -4}, {0, -5}, {3, -4}, {4, -3}};
  Points sites;
  for (const auto& p : pts) sites.emplace_back(c.x() + p[0] * step, c.y() + p[1] * step);
  if (with_centre) sites.push_back(c);
  return sites;
}

Points collinear_row_sites(const Points& region, int n) {
  const Box b = bounding_box(region);
  const double step = power_of_two_below(b.extent().x() / (n + 1));
  const double y = b.middle().y();
  const double x0 = snap(b.middle().x(), step) - step * (n / 2);
  Points sites;
  for (int i = 0; i < n; ++i) sites.emplace_back(x0 + i * step, y);
  return sites;
}

Points collinear_diagonal_sites(const Points& region, int n) {
  const Box b = bounding_box(region);
  const double step = power_of_two_below(b.extent().minCoeff() / (n + 1));
  const Vec2 c(snap(b.middle().x(), step), snap(b.middle().y(), step));
  Points sites;
  // Shuffled order, so that index order differs from position order.
  for (int i = 0; i < n; ++i) {
    const int t = (i * 3) % n - n / 2;
    sites.emplace_back(c.x() + t * step, c.y() + t * step);
  }
  return sites;
}

Points coincident_pair_sites(const Points& region, std::uint64_t seed) {
  const Points base = random_sites_in(region, 6, seed);
  // Locations 0, 2 and 5 carry two agents; copies are not adjacent in index order.
  return {base[0], base[1], base[2], base[0], base[3], base[2], base[4], base[5], base[5]};
}

Points coincident_triple_sites(const Points& region, std::uint64_t seed) {
  const Points base = random_sites_in(region, 4, seed);
  return {base[0], base[1], base[0], base[2], base[1], base[0], base[3], base[1]};
}

Points corner_and_edge_sites(const Points& region, std::uint64_t seed) {
  Points sites = region;  // the corners
  for (std::size_t i = 0; i < region.size(); i += 2) {
    sites.push_back(0.5 * (region[i] + region[(i + 1) % region.size()]));  // edge midpoints
  }
  for (const Vec2& p : random_sites_in(region, 2, seed)) sites.push_back(p);
  return sites;
}

Points outside_sites(const Points& region, std::uint64_t seed) {
  const Box b = bounding_box(region);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(b.lo.x() - 1.5 * b.extent().x(), b.hi.x() + 1.5 * b.extent().x());
  std::uniform_real_distribution<double> uy(b.lo.y() - 1.5 * b.extent().y(), b.hi.y() + 1.5 * b.extent().y());
  Points sites;
  while (sites.size() < 4) {
    const Vec2 q(ux(rng), uy(rng));
    if (!inside(region, q)) sites.push_back(q);
  }
  for (const Vec2& p : random_sites_in(region, 4, seed + 1)) sites.push_back(p);
  return sites;
}

std::vector<Layout> degenerate_layouts(const Points& region, std::uint64_t seed) {
  std::vector<Layout> layouts = {
      {"grid5x5", grid_sites(region, 5)},
      {"circle12", circle_sites(region, false)},
      {"circle12+centre", circle_sites(region, true)},
      {"collinear_row8", collinear_row_sites(region, 8)},
      {"collinear_diagonal7", collinear_diagonal_sites(region, 7)},
      {"coincident_pairs", coincident_pair_sites(region, seed)},
      {"coincident_triples", coincident_triple_sites(region, seed + 1)},
      {"corners_and_edges", corner_and_edge_sites(region, seed + 2)},
      {"outside", outside_sites(region, seed + 3)},
  };
  const std::size_t base = layouts.size();
  for (std::size_t i = 0; i < base; ++i) {
    layouts.push_back({layouts[i].name + "+perturbed", perturbed(layouts[i].sites, 1e-12, seed + 100 + i)});
  }
  return layouts;
}

Points scaled(const Points& points, double s) {
  Points out;
  out.reserve(points.size());
  for (const Vec2& v : points) out.push_back(s * v);
  return out;
}

}  // namespace hovcov::test
