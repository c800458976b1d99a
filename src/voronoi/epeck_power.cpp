// SPDX-License-Identifier: GPL-3.0-or-later
#include "epeck_power.hpp"

#include <algorithm>
#include <cmath>

#include "hovcov/config.hpp"
#include "hovcov/geometry/convex_polygon.hpp"

namespace hovcov::detail {

ExactWeights::ExactWeights(const LevelInput& in)
    : in_(in), j_(in.candidates.j), cache_(in.candidates.size()) {
  for (const Vec2& p : in.locations.position) {
    x_.emplace_back(p.x());
    y_.emplace_back(p.y());
  }
  for (const Vec2& q : in.region) scaled_region_.emplace_back(EFT(q.x()) * j_, EFT(q.y()) * j_);
}

const EWPoint& ExactWeights::operator()(int c) {
  auto& slot = cache_[c];
  if (!slot) {
    const int* t = in_.candidates.tuple(c);
    // w_T = |s|^2 - j sum |p|^2, written as |sum d|^2 - j sum |d|^2 with d = p - p_first so that
    // the interval filters see the cancellation at the scale of T's spread.
    EFT sx = x_[t[0]], sy = y_[t[0]], dx = 0, dy = 0, dd = 0;
    for (int i = 1; i < j_; ++i) {
      sx += x_[t[i]];
      sy += y_[t[i]];
      const EFT ex = x_[t[i]] - x_[t[0]], ey = y_[t[i]] - y_[t[0]];
      dx += ex;
      dy += ey;
      dd += ex * ex + ey * ey;
    }
    const EFT w = j_ == 1 ? EFT(0) : dx * dx + dy * dy - EFT(j_) * dd;
    slot.emplace(EPoint(sx, sy), w);
  }
  return *slot;
}

EPoint crossing_point(const Epeck::Line_2& l1, const Epeck::Line_2& l2) {
  // CGAL::intersection first (one lazy construction, cheap to re-evaluate); it reports no
  // point when the interval approximation of the point overflows, e.g. for a radical axis of
  // sites a subnormal distance apart: CGAL's line-line intersection then tests is_finite on the
  // intervals (regressions/order_k_diagram/subnormal_cluster_overflow). The point is then
  // formed from the coefficients, which lazy exact arithmetic gets right.
  const auto hit = CGAL::intersection(l1, l2);
  if (hit)
    if (const EPoint* p = boost::get<EPoint>(&*hit)) return *p;
  const EFT det = l1.a() * l2.b() - l2.a() * l1.b();
  return EPoint((l1.b() * l2.c() - l2.b() * l1.c()) / det, (l2.a() * l1.c() - l1.a() * l2.c()) / det);
}

std::vector<TaggedVertex> clip_power_cell(ExactWeights& w, int c, std::span<const int> neighbors) {
  const EWPoint wc = w(c);
  const auto& q = w.scaled_region();
  const int nq = static_cast<int>(q.size());
  std::vector<TaggedVertex> poly;
  for (int i = 0; i < nq; ++i) poly.push_back({q[i], {-1 - ((i + nq - 1) % nq), -1 - i}});
  const Epeck kernel;
  const auto compare = kernel.compare_power_distance_2_object();
  const auto radical_axis = kernel.construct_radical_axis_2_object();
  auto line_of = [&](const TaggedVertex& a, const TaggedVertex& b, int t) -> Epeck::Line_2 {
    if (t == kNoTag) return Epeck::Line_2(a.p, b.p);
    return t >= 0 ? radical_axis(wc, w(t)) : Epeck::Line_2(q[-1 - t], q[(-1 - t + 1) % nq]);
  };
  ClipBuffers<TaggedVertex> buffers;
  for (int u : neighbors) {
    const EWPoint& wu = w(u);
    std::optional<Epeck::Line_2> axis;  // built at the first crossing
    auto side = [&](const TaggedVertex& v) {
      const auto r = compare(v.p, wc, wu);
      return r == CGAL::SMALLER ? 1 : r == CGAL::EQUAL ? 0 : -1;
    };
    auto cut = [&](const TaggedVertex& a, const TaggedVertex& b, int t) -> std::optional<TaggedVertex> {
      if (!axis) axis = radical_axis(wc, wu);
      return TaggedVertex{crossing_point(line_of(a, b, t), *axis), {}};
    };
    if (clip_tagged(poly, u, side, cut, buffers) == ClipStep::empty) return {};
  }
  std::vector<EPoint> points;
  for (const auto& tv : poly) points.push_back(tv.p);
  if (!has_positive_area(points)) return {};
  return poly;
}

bool has_positive_area(const std::vector<EPoint>& poly) {
  for (std::size_t i = 1; i + 1 < poly.size(); ++i)
    if (CGAL::orientation(poly[0], poly[i], poly[i + 1]) == CGAL::LEFT_TURN) return true;
  return false;
}

double round_exact(const EFT& v, double scale) {
  const auto& a = CGAL::approx(v);
  const double mid = 0.5 * (a.inf() + a.sup());
  if (a.sup() - a.inf() <= config::vertex_rounding_rel_precision * (std::abs(mid) + scale)) return mid;
  return CGAL::to_double(CGAL::exact(v));
}

Points round_polygon(const std::vector<EPoint>& poly, int j, double scale) {
  Points out;
  const std::size_t m = poly.size();
  for (std::size_t i = 0; i < m; ++i)
    if (CGAL::orientation(poly[(i + m - 1) % m], poly[i], poly[(i + 1) % m]) == CGAL::LEFT_TURN)
      out.emplace_back(round_exact(poly[i].x(), j * scale) / j, round_exact(poly[i].y(), j * scale) / j);
  return out;
}

bool too_thin_for_rounding(const Points& poly, double scale) {
  const double rounding = config::vertex_rounding_rel_precision * 2.0 * scale;
  return !(polygon_area_centroid(poly).area > 1e3 * rounding * polygon_perimeter(poly));
}

void finish_final_cell(LevelCells& out, int c, const std::vector<EPoint>& exact, int j, double scale) {
  Points poly = round_polygon(exact, j, scale);
  poly.erase(std::unique(poly.begin(), poly.end()), poly.end());
  while (poly.size() > 1 && poly.back() == poly.front()) poly.pop_back();
  if (too_thin_for_rounding(poly, scale)) {
    // Shoelace on the exact corners (scaled by j), then unscaled.
    EFT twice_area = 0, mx = 0, my = 0;
    const std::size_t m = exact.size();
    for (std::size_t i = 1; i + 1 < m; ++i) {
      const EFT ax = exact[i].x() - exact[0].x(), ay = exact[i].y() - exact[0].y();
      const EFT bx = exact[i + 1].x() - exact[0].x(), by = exact[i + 1].y() - exact[0].y();
      const EFT cross = ax * by - ay * bx;
      twice_area += cross;
      mx += cross * (ax + bx);
      my += cross * (ay + by);
    }
    const EFT jj = EFT(j);
    const EFT area = twice_area / (2 * jj * jj);
    const EFT cx = (exact[0].x() + mx / (3 * twice_area)) / jj;
    const EFT cy = (exact[0].y() + my / (3 * twice_area)) / jj;
    out.moments[c] = std::make_pair(CGAL::to_double(CGAL::exact(area)),
                                    Vec2(CGAL::to_double(CGAL::exact(cx)), CGAL::to_double(CGAL::exact(cy))));
  }
  out.polygon[c] = std::move(poly);
}

double region_scale(const Points& region) { return largest_abs_coordinate(region); }

}  // namespace hovcov::detail
