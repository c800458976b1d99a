// SPDX-License-Identifier: GPL-3.0-or-later
// Bad input to OrderKDiagram and ConvexPolygon throws hovcov::InvalidInput whose message names
// the offending value (error.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "hovcov/error.hpp"
#include "hovcov/geometry/convex_polygon.hpp"
#include "hovcov/voronoi/order_k_diagram.hpp"

namespace hovcov {
namespace {

const Points kSquare = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

/// The InvalidInput message thrown by `f`, or "<no exception>" / "<other exception>".
template <class F>
std::string invalid_input_message(F&& f) {
  try {
    f();
  } catch (const InvalidInput& e) {
    return e.what();
  } catch (...) {
    return "<other exception>";
  }
  return "<no exception>";
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

Points five_sites() { return {{0.1, 0.1}, {0.9, 0.2}, {0.5, 0.5}, {0.2, 0.8}, {0.7, 0.9}}; }

TEST(OrderKDiagramInput, OrderZero) {
  const std::string m = invalid_input_message([] { OrderKDiagram(five_sites(), ConvexPolygon(kSquare), 0); });
  EXPECT_TRUE(contains(m, "k") && contains(m, "0")) << m;
}

TEST(OrderKDiagramInput, OrderNegative) {
  const std::string m = invalid_input_message([] { OrderKDiagram(five_sites(), ConvexPolygon(kSquare), -3); });
  EXPECT_TRUE(contains(m, "k") && contains(m, "-3")) << m;
}

TEST(OrderKDiagramInput, OrderEqualToN) {
  const std::string m = invalid_input_message([] { OrderKDiagram(five_sites(), ConvexPolygon(kSquare), 5); });
  EXPECT_TRUE(contains(m, "k") && contains(m, "5")) << m;
  const std::string m2 = invalid_input_message([] { OrderKDiagram(five_sites(), ConvexPolygon(kSquare), 6); });
  EXPECT_TRUE(contains(m2, "k") && contains(m2, "6")) << m2;
}

TEST(OrderKDiagramInput, OrderNMinusOneIsAccepted) {
  EXPECT_NO_THROW(OrderKDiagram(five_sites(), ConvexPolygon(kSquare), 4));
  EXPECT_NO_THROW(OrderKDiagram({{0.2, 0.2}, {0.7, 0.6}}, ConvexPolygon(kSquare), 1));
}

TEST(OrderKDiagramInput, FewerThanTwoSites) {
  const std::string m1 = invalid_input_message([] { OrderKDiagram({{0.5, 0.5}}, ConvexPolygon(kSquare), 1); });
  EXPECT_TRUE(contains(m1, "site") && contains(m1, "1")) << m1;
  const std::string m0 = invalid_input_message([] { OrderKDiagram(Points{}, ConvexPolygon(kSquare), 1); });
  EXPECT_TRUE(contains(m0, "site") && contains(m0, "0")) << m0;
}

TEST(OrderKDiagramInput, NonFiniteSites) {
  for (const Vec2& bad : {Vec2(kNaN, 0.5), Vec2(0.5, kNaN), Vec2(kInf, 0.5), Vec2(0.5, -kInf)}) {
    Points sites = five_sites();
    sites[3] = bad;
    const std::string m = invalid_input_message([&] { OrderKDiagram(sites, ConvexPolygon(kSquare), 2); });
    // Names the site: its index.
    EXPECT_TRUE(contains(m, "site") && contains(m, "3")) << m;
  }
}

TEST(ConvexPolygonInput, FewerThanThreeVertices) {
  const std::string m2 = invalid_input_message([] { ConvexPolygon({{0, 0}, {1, 0}}); });
  EXPECT_TRUE(contains(m2, "2")) << m2;
  EXPECT_NE(invalid_input_message([] { ConvexPolygon(Points{}); }), "<no exception>");
  EXPECT_NE(invalid_input_message([] { ConvexPolygon({{0, 0}}); }), "<no exception>");
  // Three vertices but two of them equal: fewer than 3 distinct.
  EXPECT_NE(invalid_input_message([] { ConvexPolygon({{0, 0}, {1, 0}, {1, 0}}); }), "<no exception>");
}

TEST(ConvexPolygonInput, NonConvex) {
  // An L-shape and a dart (reflex vertex at index 2).
  const std::string m = invalid_input_message([] { ConvexPolygon({{0, 0}, {2, 0}, {1, 1}, {2, 2}, {0, 2}}); });
  EXPECT_NE(m, "<no exception>");
  EXPECT_NE(m, "<other exception>");
  EXPECT_NE(invalid_input_message([] { ConvexPolygon({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}); }),
            "<no exception>");
  // Reflex by one ulp.
  EXPECT_NE(invalid_input_message([] {
              ConvexPolygon({{0, 0}, {1, 0}, {1, 1}, {0.5, std::nextafter(1.0, 0.0)}, {0, 1}});
            }),
            "<no exception>");
}

TEST(ConvexPolygonInput, SelfIntersecting) {
  // Bow-tie: the turns alternate in sign.
  const std::string bowtie = invalid_input_message([] { ConvexPolygon({{0, 0}, {1, 1}, {1, 0}, {0, 1}}); });
  EXPECT_NE(bowtie, "<no exception>");
  EXPECT_NE(bowtie, "<other exception>");
  // Pentagram: all turns have the same sign, yet the outline winds twice.
  Points star;
  for (int i = 0; i < 5; ++i) {
    const double a = 2 * 3.141592653589793 * (2 * i) / 5;
    star.emplace_back(std::cos(a), std::sin(a));
  }
  const std::string pentagram = invalid_input_message([&] { ConvexPolygon{star}; });
  EXPECT_NE(pentagram, "<no exception>");
  EXPECT_NE(pentagram, "<other exception>");
  // A square traversed twice.
  EXPECT_NE(invalid_input_message([] {
              ConvexPolygon({{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}, {1, 0}, {1, 1}, {0, 1}});
            }),
            "<no exception>");
}

TEST(ConvexPolygonInput, ZeroArea) {
  EXPECT_NE(invalid_input_message([] { ConvexPolygon({{0, 0}, {1, 1}, {2, 2}}); }), "<no exception>");
  EXPECT_NE(invalid_input_message([] { ConvexPolygon({{0, 0}, {1, 0}, {2, 0}, {3, 0}}); }), "<no exception>");
  // Goes out and back along a line.
  EXPECT_NE(invalid_input_message([] { ConvexPolygon({{0, 0}, {1, 0}, {2, 0}, {1, 0}}); }), "<no exception>");
}

TEST(ConvexPolygonInput, NonFiniteVertex) {
  const std::string m = invalid_input_message([] { ConvexPolygon({{0, 0}, {1, 0}, {kNaN, 1}, {0, 1}}); });
  EXPECT_TRUE(contains(m, "2")) << "names vertex 2: " << m;
  const std::string m2 = invalid_input_message([] { ConvexPolygon({{0, 0}, {1, 0}, {1, 1}, {0, kInf}}); });
  EXPECT_TRUE(contains(m2, "3")) << "names vertex 3: " << m2;
}

TEST(ConvexPolygonInput, ValidOutlinesAreAccepted) {
  EXPECT_NO_THROW(ConvexPolygon({{0, 0}, {0, 1}, {1, 1}, {1, 0}}));                   // clockwise
  EXPECT_NO_THROW(ConvexPolygon({{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}}));           // closing repeat
  const ConvexPolygon p({{0, 0}, {0.5, 0}, {1, 0}, {1, 1}, {0, 1}});                  // collinear corner
  EXPECT_EQ(p.size(), 4u);
  EXPECT_DOUBLE_EQ(p.area(), 1.0);
}

}  // namespace
}  // namespace hovcov
