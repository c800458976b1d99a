// FilteredPowerTraits' power test, with and without its semi-static bound, against Epick's
// (filtered exact) predicate: the same answer on every quadruple, in particular on the nearly
// co-circular ones where a too small error bound would return the rounded determinant's sign.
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

TEST(FilteredPowerTraits, NoStaticBoundWhereItWouldOverflow) {
  const std::vector<WP> huge{WP(P(0, 0), 0), WP(P(1e100, 0), 0), WP(P(0, 1e100), 0)};
  EXPECT_EQ(FilteredPowerTraits::for_points(huge).static_bound, 0.0);
  const std::vector<WP> none;
  EXPECT_EQ(FilteredPowerTraits::for_points(none).static_bound, 0.0);
}

}  // namespace
}  // namespace hovcov::detail
