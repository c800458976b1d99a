// SPDX-License-Identifier: GPL-3.0-or-later
// PowerSideFilter: the sign it reports for exact weighted points known only by enclosures must be
// the exact sign (Epick's exact predicate on the exact points, which are doubles here), whatever
// the points' place in their enclosures. Nearly co-circular quadruples whose exact points lie on
// the other side of the power circle than their midpoints show that the bound is needed in full:
// the same filter with its bound made 1000 times smaller reports the midpoints' (wrong) sign.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "../../../src/voronoi/power_side_filter.hpp"

namespace hovcov::detail {
namespace {

using I = CGAL::Interval_nt<false>;
using WP = CGAL::Epick::Weighted_point_2;
using P = CGAL::Epick::Point_2;

struct Candidate {
  WP exact;     // the exact weighted point
  WeightedEnclosure box;
  WP midpoint;  // what the triangulation holds: the enclosure's midpoints
};

Candidate enclose(double x, double y, double w, double below, double above, double shift = 0) {
  // [v - below, v + above] around the exact value v, shifted by `shift` (keeping v inside).
  auto box = [&](double v) { return I(v - below + shift, v + above + shift); };
  Candidate c{WP(P(x, y), w), {box(x), box(y), box(w)}, WP()};
  c.midpoint = WP(P(CGAL::median(c.box.x), CGAL::median(c.box.y)), CGAL::median(c.box.w));
  return c;
}

int exact_sign(const WP& p, const WP& q, const WP& r, const WP& t) {
  return static_cast<int>(CGAL::Epick().power_side_of_oriented_power_circle_2_object()(p, q, r, t));
}

// Every ordered quadruple of distinct, non-collinear candidates: the filter's answers (when
// certain) against the exact sign. Returns {certain answers, wrong answers}.
std::pair<int, int> compare(const std::vector<Candidate>& cands, double bound_scale) {
  std::vector<WeightedEnclosure> boxes;
  for (const auto& c : cands) boxes.push_back(c.box);
  const auto filter = PowerSideFilter::for_enclosures(boxes, bound_scale);
  const int n = static_cast<int>(cands.size());
  int certain = 0, wrong = 0;
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b)
      for (int c = 0; c < n; ++c)
        for (int d = 0; d < n; ++d) {
          if (a == b || a == c || b == c || a == d || b == d || c == d) continue;
          if (CGAL::orientation(cands[a].exact.point(), cands[b].exact.point(), cands[c].exact.point()) ==
              CGAL::COLLINEAR)
            continue;
          const int s = filter.sign(cands[a].midpoint, cands[b].midpoint, cands[c].midpoint, cands[d].midpoint);
          if (s == 0) continue;
          ++certain;
          wrong += s != exact_sign(cands[a].exact, cands[b].exact, cands[c].exact, cands[d].exact);
        }
  return {certain, wrong};
}

TEST(PowerSideFilter, RandomEnclosuresGiveTheExactSign) {
  std::mt19937_64 rng(11);
  for (double scale : {1e-3, 1.0, 1e3}) {
    for (double width : {0.0, 1e-15, 1e-9}) {
      std::uniform_real_distribution<double> coord(0.0, scale), weight(-0.05 * scale * scale, 0.0),
          slack(0.0, width * scale);
      std::vector<Candidate> cands;
      for (int i = 0; i < 12; ++i) cands.push_back(enclose(coord(rng), coord(rng), weight(rng), slack(rng), slack(rng)));
      const auto [certain, wrong] = compare(cands, 1.0);
      EXPECT_EQ(wrong, 0) << "scale " << scale << " width " << width;
      // Ordinary quadruples are decided by the filter (it is useful, not only safe).
      EXPECT_GT(certain, 9000) << "scale " << scale << " width " << width;
    }
  }
}

TEST(PowerSideFilter, MidpointsOnTheWrongSideNeedTheWholeBound) {
  // A unit square's corners (co-circular) with one corner's enclosure shifted by r/2 off the
  // circle while its exact point is r/4 on the other side: the midpoints' determinant has the
  // wrong sign, by about the enclosure's width. Moved in y, and (second set) in the weight.
  int wrong_small = 0;
  for (double r : {1e-12, 1e-8, 1e-4}) {
    for (int moved : {0, 1}) {
      for (double sign : {-1.0, 1.0}) {
        const double s = -sign * r / 4;  // exact offset; the enclosure's centre is at +sign r/2
        std::vector<Candidate> cands{enclose(0, 0, 0, 0, 0), enclose(1, 0, 0, 0, 0), enclose(1, 1, 0, 0, 0)};
        // The enclosure of y (moved 0) or of w (moved 1): [-r, r] around +sign r/2; exact at s.
        const I box(sign * r / 2 - r, sign * r / 2 + r);
        Candidate last;
        if (moved == 0) {
          last = {WP(P(0, 1 + s), 0), {I(0), box + 1, I(0)}, WP()};
        } else {
          last = {WP(P(0, 1), s), {I(0), I(1), box}, WP()};
        }
        last.midpoint = WP(P(0, CGAL::median(last.box.y)), CGAL::median(last.box.w));
        cands.push_back(last);
        for (const auto& c : cands) {  // the exact points lie in their enclosures
          ASSERT_TRUE(c.box.x.inf() <= c.exact.x() && c.exact.x() <= c.box.x.sup());
          ASSERT_TRUE(c.box.y.inf() <= c.exact.y() && c.exact.y() <= c.box.y.sup());
          ASSERT_TRUE(c.box.w.inf() <= c.exact.weight() && c.exact.weight() <= c.box.w.sup());
        }
        EXPECT_EQ(compare(cands, 1.0).second, 0) << "r " << r << " moved " << moved;
        wrong_small += compare(cands, 1e-3).second;
      }
    }
  }
  EXPECT_GT(wrong_small, 0) << "a 1000 times smaller bound should give wrong signs here";
}

TEST(PowerSideFilter, NoBoundWhereItWouldOverflow) {
  const std::vector<WeightedEnclosure> huge{{I(0), I(0), I(0)}, {I(1e120), I(0), I(0)}, {I(0), I(1e120), I(0)}};
  EXPECT_EQ(PowerSideFilter::for_enclosures(huge).bound(), 0.0);
  const std::vector<WeightedEnclosure> none;
  EXPECT_EQ(PowerSideFilter::for_enclosures(none).bound(), 0.0);
  const WP p(P(0, 0), 0);
  EXPECT_EQ(PowerSideFilter::for_enclosures(none).sign(p, p, p, p), 0);
}

}  // namespace
}  // namespace hovcov::detail
