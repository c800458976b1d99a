// SPDX-License-Identifier: GPL-3.0-or-later
// FilteredPowerTraits' power test, with and without its semi-static bound, against Epick's
// (filtered exact) predicate: the same answer on every quadruple, in particular on the nearly
// co-circular ones where a too small error bound would return the rounded determinant's sign.
// Likewise its orientation test on every triple, nearly collinear ones in particular.
// (The certified level re-checks every triangulation it builds, so a wrong answer would not
// show in the diagrams, only here.)
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "../../../src/voronoi/filtered_power_traits.hpp"

namespace hovcov::detail {
namespace {

using WP = CGAL::Epick::Weighted_point_2;
using P = CGAL::Epick::Point_2;

// Every ordered choice of four of `pts` (up to `limit`), compared with Epick; returns how many
// answers were on the boundary (exact zero), so callers can check that they tested some.
int expect_same_as_epick(const std::vector<WP>& pts, int limit = 20000) {
  const auto fast = FilteredPowerTraits::for_points(pts).power_side_of_oriented_power_circle_2_object();
  const auto plain = FilteredPowerTraits().power_side_of_oriented_power_circle_2_object();
  const auto epick = CGAL::Epick().power_side_of_oriented_power_circle_2_object();
  const int n = static_cast<int>(pts.size());
  int tried = 0, zeros = 0;
  for (int a = 0; a < n && tried < limit; ++a)
    for (int b = 0; b < n && tried < limit; ++b)
      for (int c = 0; c < n && tried < limit; ++c)
        for (int d = 0; d < n && tried < limit; ++d) {
          if (a == b || a == c || b == c) continue;
          if (CGAL::orientation(pts[a].point(), pts[b].point(), pts[c].point()) == CGAL::COLLINEAR) continue;
          const auto want = epick(pts[a], pts[b], pts[c], pts[d]);
          EXPECT_EQ(fast(pts[a], pts[b], pts[c], pts[d]), want) << a << " " << b << " " << c << " " << d;
          EXPECT_EQ(plain(pts[a], pts[b], pts[c], pts[d]), want) << a << " " << b << " " << c << " " << d;
          zeros += want == CGAL::ON_ORIENTED_BOUNDARY;
          ++tried;
        }
  return zeros;
}

TEST(FilteredPowerTraits, RandomWeightedPointsAgreeWithEpick) {
  std::mt19937_64 rng(7);
  for (double scale : {1e-6, 1.0, 1e6}) {
    std::uniform_real_distribution<double> coord(0.0, scale), weight(-0.01 * scale * scale, 0.0);
    std::vector<WP> pts;
    for (int i = 0; i < 14; ++i) pts.emplace_back(P(coord(rng), coord(rng)), weight(rng));
    EXPECT_GT(FilteredPowerTraits::for_points(pts).static_bound, 0.0);
    expect_same_as_epick(pts);
  }
}

TEST(FilteredPowerTraits, NearlyCoCircularPointsAgreeWithEpick) {
  // Points on the unit circle rounded to double (nearly co-circular), some moved by one ulp, and
  // a co-circular grid square (exactly zero): the determinants are at the rounding level.
  std::vector<WP> pts;
  for (int i = 0; i < 10; ++i) {
    const double t = 0.61 * i;
    double x = std::cos(t), y = std::sin(t);
    if (i % 3 == 0) x = std::nextafter(x, 2.0);
    pts.emplace_back(P(x, y), 0.0);
  }
  for (auto [x, y] : {std::pair{0.25, 0.25}, {0.75, 0.25}, {0.75, 0.75}, {0.25, 0.75}}) pts.emplace_back(P(x, y), 0.0);
  EXPECT_GT(expect_same_as_epick(pts, 30000), 0);
}

// Every ordered triple of `pts`' bare points, the semi-static orientation against Epick's.
// Counts, for callers to check that they tested something: exactly collinear triples, and
// (for a bound scaled by `bound_scale` < 1, without expecting agreement) wrong answers.
struct OrientationCounts {
  int collinear = 0, wrong = 0;
};
OrientationCounts compare_orientation_with_epick(const std::vector<WP>& pts, bool all_triples,
                                                 double bound_scale = 1.0) {
  FilteredPowerTraits traits = FilteredPowerTraits::for_points(pts);
  traits.orientation_bound *= bound_scale;
  const auto fast = traits.orientation_2_object();
  OrientationCounts counts;
  auto compare = [&](const P& a, const P& b, const P& c) {
    const auto want = CGAL::orientation(a, b, c);
    const auto got = fast(a, b, c);
    counts.wrong += got != want;
    counts.collinear += want == CGAL::COLLINEAR;
    if (bound_scale == 1.0) {
      EXPECT_EQ(got, want) << a << " | " << b << " | " << c;
    }
  };
  const int n = static_cast<int>(pts.size());
  if (all_triples) {
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b)
        for (int c = 0; c < n; ++c) compare(pts[a].point(), pts[b].point(), pts[c].point());
  } else {  // pts[0], pts[1] and each other point, in all six orders
    const P &q = pts[0].point(), &r = pts[1].point();
    for (int a = 2; a < n; ++a) {
      const P& p = pts[a].point();
      compare(p, q, r), compare(q, r, p), compare(r, p, q), compare(p, r, q), compare(r, q, p), compare(q, p, r);
    }
  }
  return counts;
}

// Kettner et al.'s classroom example of a rounded orientation going wrong: q = (12, 12) and
// r = (24, 24) first, then p on the grid of 128 x 128 doubles next to (0.5, 0.5); all times s.
std::vector<WP> nearly_collinear(double s) {
  std::vector<WP> pts{WP(P(12 * s, 12 * s), 0.0), WP(P(24 * s, 24 * s), 0.0)};
  double x = 0.5 * s;
  for (int i = 0; i < 128; ++i, x = std::nextafter(x, 1e300)) {
    double y = 0.5 * s;
    for (int j = 0; j < 128; ++j, y = std::nextafter(y, 1e300)) pts.emplace_back(P(x, y), 0.0);
  }
  return pts;
}

TEST(FilteredPowerTraits, OrientationAgreesWithEpick) {
  std::mt19937_64 rng(11);
  for (double scale : {1e-6, 1.0, 1e6}) {
    std::uniform_real_distribution<double> coord(0.0, scale);
    std::vector<WP> pts;
    for (int i = 0; i < 14; ++i) pts.emplace_back(P(coord(rng), coord(rng)), 0.0);
    EXPECT_GT(FilteredPowerTraits::for_points(pts).orientation_bound, 0.0);
    compare_orientation_with_epick(pts, true);
    EXPECT_GT(compare_orientation_with_epick(nearly_collinear(scale), false).collinear, 0);
  }
}

TEST(FilteredPowerTraits, OrientationTestCanSeeATooSmallBound) {
  // The nearly collinear triples need the bound: a hundredth of it gives wrong answers, so the
  // test above would catch a bound that is too small.
  EXPECT_GT(compare_orientation_with_epick(nearly_collinear(1.0), false, 1e-2).wrong, 0);
}

TEST(FilteredPowerTraits, NoStaticBoundWhereItWouldOverflow) {
  const std::vector<WP> huge{WP(P(0, 0), 0), WP(P(1e100, 0), 0), WP(P(0, 1e100), 0)};
  EXPECT_EQ(FilteredPowerTraits::for_points(huge).static_bound, 0.0);
  const std::vector<WP> huger{WP(P(0, 0), 0), WP(P(1e160, 0), 0), WP(P(0, 1e160), 0)};
  EXPECT_EQ(FilteredPowerTraits::for_points(huger).orientation_bound, 0.0);
  const std::vector<WP> none;
  EXPECT_EQ(FilteredPowerTraits::for_points(none).static_bound, 0.0);
  EXPECT_EQ(FilteredPowerTraits::for_points(none).orientation_bound, 0.0);
  // Below 1e-200 square units, underflow: no bound either.
  const std::vector<WP> tiny{WP(P(0, 0), 0), WP(P(1e-110, 0), 0), WP(P(0, 1e-110), 0)};
  EXPECT_EQ(FilteredPowerTraits::for_points(tiny).orientation_bound, 0.0);
  EXPECT_EQ(FilteredPowerTraits::for_points(tiny).orientation_2_object()(tiny[0].point(), tiny[1].point(), tiny[2].point()),
            CGAL::LEFT_TURN);
}

}  // namespace
}  // namespace hovcov::detail
