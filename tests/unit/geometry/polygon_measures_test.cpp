// SPDX-License-Identifier: GPL-3.0-or-later
// polygon_area_centroid and polygon_perimeter on polygons whose measures are known in closed form.
#include <gtest/gtest.h>

#include <cmath>

#include "hovcov/geometry/convex_polygon.hpp"

namespace hovcov {
namespace {

TEST(PolygonMeasures, RightTriangle345) {
  const Points ccw = {{0, 0}, {4, 0}, {0, 3}};
  const AreaCentroid ac = polygon_area_centroid(ccw);
  EXPECT_DOUBLE_EQ(ac.area, 6.0);
  EXPECT_DOUBLE_EQ(ac.centroid.x(), 4.0 / 3.0);
  EXPECT_DOUBLE_EQ(ac.centroid.y(), 1.0);
  EXPECT_DOUBLE_EQ(polygon_perimeter(ccw), 12.0);
}

TEST(PolygonMeasures, ClockwiseGivesNegativeAreaAndTheSamePerimeter) {
  const Points cw = {{0, 0}, {0, 2}, {5, 2}, {5, 0}};
  EXPECT_DOUBLE_EQ(polygon_area_centroid(cw).area, -10.0);
  EXPECT_DOUBLE_EQ(polygon_perimeter(cw), 14.0);
}

TEST(PolygonMeasures, FarFromTheOrigin) {
  // A unit square at 2^30: the shoelace about the first corner keeps the area exact.
  const double o = std::ldexp(1.0, 30);
  const Points ccw = {{o, o}, {o + 1, o}, {o + 1, o + 1}, {o, o + 1}};
  const AreaCentroid ac = polygon_area_centroid(ccw);
  EXPECT_EQ(ac.area, 1.0);
  EXPECT_EQ(ac.centroid.x(), o + 0.5);
  EXPECT_EQ(polygon_perimeter(ccw), 4.0);
}

TEST(PolygonMeasures, LargestAbsCoordinate) {
  EXPECT_EQ(largest_abs_coordinate(Points{}), 0.0);
  EXPECT_EQ(largest_abs_coordinate({{0.5, -3.0}, {2.0, 1.0}}), 3.0);
  EXPECT_EQ(largest_abs_coordinate({{-7.0, 0.0}, {6.0, 6.5}}), 7.0);
}

TEST(PolygonMeasures, DegenerateInputs) {
  EXPECT_EQ(polygon_perimeter(Points{}), 0.0);
  EXPECT_EQ(polygon_perimeter(Points{{1, 2}}), 0.0);
  // A segment is closed back to its start: twice its length.
  EXPECT_DOUBLE_EQ(polygon_perimeter(Points{{0, 0}, {3, 4}}), 10.0);
  const AreaCentroid seg = polygon_area_centroid({{0, 0}, {2, 0}, {4, 0}});
  EXPECT_EQ(seg.area, 0.0);
  EXPECT_DOUBLE_EQ(seg.centroid.x(), 2.0);
}

}  // namespace
}  // namespace hovcov
