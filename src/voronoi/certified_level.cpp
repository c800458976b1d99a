// SPDX-License-Identifier: GPL-3.0-or-later
// Fast path of a level: its stages (certified_triangulation.hpp) in order. Level 1 between
// levels is CGAL's plain Delaunay triangulation (first_level: exact predicates on the sites
// themselves); every other level is a double-precision regular triangulation certified for the
// exact weighted points (certify_triangulation), whose cells are decided in intervals and,
// where those are uncertain, exactly (certified_cells). Any uncertain certificate makes the
// level fall back to the exact path (exact_level), with the reason.
#include "certified_triangulation.hpp"
#include "scratch_pool.hpp"

namespace hovcov::detail {
namespace {

// Q scaled by j in intervals, with its edge vectors.
void scale_region(const Points& region, int j, ScaledRegion& q) {
  q.x.clear(), q.y.clear(), q.dx.clear(), q.dy.clear();
  CGAL::Protect_FPU_rounding<true> upward;
  for (const Vec2& p : region) {
    q.x.push_back(I(p.x()) * j);
    q.y.push_back(I(p.y()) * j);
  }
  const std::size_t nq = q.x.size();
  for (std::size_t i = 0; i < nq; ++i) {
    q.dx.push_back(q.x[(i + 1) % nq] - q.x[i]);
    q.dy.push_back(q.y[(i + 1) % nq] - q.y[i]);
  }
}

}  // namespace

Certified<LevelCells> certified_level(const LevelInput& in) {
  const int m = in.candidates.size();
  Lease<CertifiedScratch> lease;
  CertifiedScratch& work = *lease;
  if (m > kKeptScratchItems) lease.discard();
  scale_region(in.region, in.candidates.j, work.q);
  if (in.candidates.j == 1 && !in.final_level) {
    if (auto first = first_level(in, work.q)) return std::move(*first);
    if (in.hint_faces != nullptr) return Fallback{"warm start"};
  }
  auto input = weighted_midpoints(in, work);
  if (!input) return input.fallback();
  std::vector<RT::Weighted_point> points;
  points.reserve(m);
  for (const auto& entry : *input) points.push_back(entry.first);
  LevelTriangulation lt(points, work);
  if (auto certified = certify_triangulation(in, *input, points, lt); !certified) return certified.fallback();
  return certified_cells(in, lt);
}

}  // namespace hovcov::detail
