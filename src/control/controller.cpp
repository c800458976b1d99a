// SPDX-License-Identifier: GPL-3.0-or-later
// Control laws, the anti-collocation term, saturation, projection onto Q (controller.hpp).
#include "hovcov/control/controller.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <unordered_map>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include "hovcov/control/control_config.hpp"
#include "hovcov/error.hpp"

namespace hovcov::control {

void validate(const ControllerOptions& o) {
  if (!(o.gain > 0.0) || !std::isfinite(o.gain)) {
    throw InvalidInput("controller: gain must be finite and > 0, got " + std::to_string(o.gain));
  }
  if (o.max_speed && (!(*o.max_speed > 0.0) || std::isnan(*o.max_speed))) {
    throw InvalidInput("controller: max_speed must be > 0, got " + std::to_string(*o.max_speed));
  }
  if (o.tracking_terms < 0 || o.tracking_terms > config::max_tracking_terms) {
    throw InvalidInput("controller: tracking_terms must be in 0.." + std::to_string(config::max_tracking_terms));
  }
  if (o.separation) {
    if (!(o.separation->radius > 0.0) || !std::isfinite(o.separation->radius)) {
      throw InvalidInput("controller: separation.radius must be finite and > 0");
    }
    if (!(o.separation->gain >= 0.0) || !std::isfinite(o.separation->gain)) {
      throw InvalidInput("controller: separation.gain must be finite and >= 0");
    }
  }
}

Vec2 law_velocity(const ControllerOptions& o, const Vec2& p, const Vec2& gradient,
                  const Vec2& centroid_W) {
  switch (o.law) {
    case Law::gradient: return -o.gain * gradient;
    case Law::centroid:
    case Law::tracking: return o.gain * (centroid_W - p);
  }
  return Vec2::Zero();
}

Vec2 saturate(const Vec2& v, const std::optional<double>& max_speed) {
  if (!max_speed) return v;
  const double s = v.norm();
  if (s > *max_speed) return v * (*max_speed / s);
  return v;
}

namespace {

// Runs body(begin, end) over [0, n) in the current task arena, in chunks when n is large enough
// to pay for it. Each agent writes only its own slot, so the result does not depend on the split.
template <class Body>
void for_agents(int n, const Body& body) {
  if (n < config::control_parallel_min_agents) {
    body(0, n);
    return;
  }
  tbb::parallel_for(tbb::blocked_range<int>(0, n, config::control_parallel_grain),
                    [&](const tbb::blocked_range<int>& r) { body(r.begin(), r.end()); });
}

// Bucket key of a point for a grid of side h.
struct Grid {
  double h;
  Vec2 origin;
  std::unordered_map<std::uint64_t, std::vector<int>> buckets;
  static std::uint64_t key(std::int64_t cx, std::int64_t cy) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(cx)) << 32) |
           static_cast<std::uint32_t>(cy);
  }
  std::int64_t cell(double v, double o) const {
    return static_cast<std::int64_t>(std::floor((v - o) / h));
  }
  Grid(const Points& p, double side) : h(side), origin(p.empty() ? Vec2::Zero() : p[0]) {
    for (const auto& q : p) origin = origin.cwiseMin(q);
    buckets.reserve(p.size());
    for (int i = 0; i < static_cast<int>(p.size()); ++i) {
      buckets[key(cell(p[i].x(), origin.x()), cell(p[i].y(), origin.y()))].push_back(i);
    }
  }
  const std::vector<int>* at(std::int64_t cx, std::int64_t cy) const {
    auto it = buckets.find(key(cx, cy));
    return it == buckets.end() ? nullptr : &it->second;
  }
};

// One pair's push on agent i from agent j (see the file comment of controller.hpp).
Vec2 pair_push(int i, int j, const Vec2& pi, const Vec2& pj, const Separation& s) {
  const Vec2 d = pi - pj;
  const double r = d.norm();
  if (r >= s.radius) return Vec2::Zero();
  if (r == 0.0) return Vec2(i < j ? -s.gain : s.gain, 0.0);
  const double w = 1.0 - r / s.radius;
  return (s.gain * w * w / r) * d;
}

}  // namespace

Points separation_term(const Points& p, const Separation& s) {
  const int n = static_cast<int>(p.size());
  Points u(n, Vec2::Zero());
  if (n < 2 || s.gain == 0.0) return u;
  const Grid grid(p, s.radius);
  for_agents(n, [&](int begin, int end) {
    std::vector<int> near;
    for (int i = begin; i < end; ++i) {
      const auto cx = grid.cell(p[i].x(), grid.origin.x()), cy = grid.cell(p[i].y(), grid.origin.y());
      near.clear();
      for (std::int64_t dx = -1; dx <= 1; ++dx) {
        for (std::int64_t dy = -1; dy <= 1; ++dy) {
          if (const auto* b = grid.at(cx + dx, cy + dy)) near.insert(near.end(), b->begin(), b->end());
        }
      }
      std::sort(near.begin(), near.end());  // ascending j: the same sum for any bucket layout
      Vec2 acc = Vec2::Zero();
      for (int j : near) {
        if (j != i) acc += pair_push(i, j, p[i], p[j], s);
      }
      u[i] = acc;
    }
  });
  return u;
}

Points velocities(const ControllerOptions& o, const Points& p, const coverage::Evaluation& e,
                  const Points* feedforward) {
  const int n = static_cast<int>(p.size());
  Points v(n);
  const Points u = o.separation ? separation_term(p, *o.separation) : Points{};
  for_agents(n, [&](int begin, int end) {
    for (int i = begin; i < end; ++i) {
      Vec2 vi = law_velocity(o, p[i], e.gradient[i], e.centroid_W[i]);
      if (o.separation) vi += u[i];
      if (feedforward != nullptr) vi += (*feedforward)[i];
      v[i] = saturate(vi, o.max_speed);
    }
  });
  return v;
}

Vec2 project_onto(const ConvexPolygon& region, const Vec2& q) {
  if (region.contains(q)) return q;
  const Points& V = region.vertices();
  const std::size_t m = V.size();
  Vec2 best = V[0];
  double best_d2 = std::numeric_limits<double>::infinity();
  for (std::size_t a = 0; a < m; ++a) {
    const Vec2& A = V[a];
    const Vec2& B = V[(a + 1) % m];
    const Vec2 e = B - A;
    const double t = std::clamp((q - A).dot(e) / e.squaredNorm(), 0.0, 1.0);
    // Axis-aligned edges give exact clamps; otherwise the foot is rounded.
    Vec2 f = A + t * e;
    if (e.x() == 0.0) f.x() = A.x();
    if (e.y() == 0.0) f.y() = A.y();
    const double d2 = (q - f).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best = f;
    }
  }
  // A rounded foot can lie a few ulp outside: pull it towards the centroid until it is inside.
  const Vec2& c = region.centroid();
  double shrink = 1e-15;
  for (int it = 0; it < 60 && !region.contains(best); ++it) {
    best = c + (1.0 - shrink) * (best - c);
    shrink *= 2.0;
  }
  return region.contains(best) ? best : c;
}

double min_separation(const Points& p) {
  const int n = static_cast<int>(p.size());
  if (n < 2) return std::numeric_limits<double>::infinity();
  Vec2 lo = p[0], hi = p[0];
  for (const auto& q : p) {
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  const double extent = std::max(hi.x() - lo.x(), hi.y() - lo.y());
  if (extent == 0.0) return 0.0;
  const double side = std::max(extent / std::sqrt(static_cast<double>(n)), extent * 1e-9);
  const Grid grid(p, side);
  // The nearest other agent of agents [begin, end), pruned by the best distance of the range so
  // far. A minimum is exact in any grouping, so the chunks do not change the result.
  auto nearest_in = [&](int begin, int end) {
    double best = std::numeric_limits<double>::infinity();
    for (int i = begin; i < end; ++i) {
      const auto cx = grid.cell(p[i].x(), grid.origin.x()), cy = grid.cell(p[i].y(), grid.origin.y());
      // Rings of buckets until the ring is farther than the best distance so far.
      for (std::int64_t ring = 0;; ++ring) {
        if (ring >= 1 && (ring - 1) * side > best) break;
        if (ring * side > 2.0 * extent + side) break;
        for (std::int64_t dx = -ring; dx <= ring; ++dx) {
          for (std::int64_t dy = -ring; dy <= ring; ++dy) {
            if (std::max(std::abs(dx), std::abs(dy)) != ring) continue;
            if (const auto* b = grid.at(cx + dx, cy + dy)) {
              for (int j : *b) {
                if (j != i) best = std::min(best, (p[i] - p[j]).norm());
              }
            }
          }
        }
      }
      if (best == 0.0) return 0.0;
    }
    return best;
  };
  if (n < config::control_parallel_min_agents) return nearest_in(0, n);
  return tbb::parallel_reduce(
      tbb::blocked_range<int>(0, n, config::control_parallel_grain),
      std::numeric_limits<double>::infinity(),
      [&](const tbb::blocked_range<int>& r, double best) {
        return std::min(best, nearest_in(r.begin(), r.end()));
      },
      [](double a, double b) { return std::min(a, b); });
}

}  // namespace hovcov::control
