// SPDX-License-Identifier: GPL-3.0-or-later
// Fuzz target: the order-k diagram builder on degenerate layouts.
//
// In: bytes decoded (decode_layout below) into a region Q, sites and an order k, with the
// layouts that break geometry code favoured: co-circular grids and circles, collinear rows,
// coincident sites, sites on and outside Q's boundary, ulp-sized nudges, and scales from 2^-20
// to 2^20 (exact powers of two, so the degeneracies stay exact). Out: nothing; the target aborts
// when the diagram fails its own check (is_valid()), when the cell areas do not sum to |Q|, when
// the split build (region_split.hpp) differs from the whole one, or, for small inputs, when the
// set of k-subsets with cells or an area differs from the independent brute-force oracle
// (tests/support).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "hovcov/config.hpp"
#include "hovcov/error.hpp"
#include "hovcov/geometry/convex_polygon.hpp"
#include "hovcov/voronoi/order_k_diagram.hpp"
#include "support/brute_force_oracle.hpp"
#include "support/built_diagram.hpp"

namespace {

using hovcov::Points;
using hovcov::Vec2;

// Reads the input front to back; past its end every read gives 0, so any prefix is an input.
class ByteReader {
 public:
  ByteReader(const std::uint8_t* data, std::size_t size) : p_(data), end_(data + size) {}
  std::uint8_t byte() { return p_ < end_ ? *p_++ : 0; }
  // A multiple of 2^-16 in [0, 1): exact in double, so grids and lines stay exact.
  double unit() {
    const int high = byte();  // read first: the operands of + are unsequenced
    return (high * 256.0 + byte()) / 65536.0;
  }
  // (unit(), unit()), x read first. Reads are sequenced statement by statement throughout:
  // the order of a call's arguments is unspecified (gcc reads them right to left, clang left to
  // right), so the replay build (gcc) would decode another input than the libFuzzer build (clang)
  // that found it.
  Vec2 unit_point() {
    const double x = unit();
    return {x, unit()};
  }
  bool empty() const { return p_ >= end_; }

 private:
  const std::uint8_t* p_;
  const std::uint8_t* end_;
};

Points region_of(ByteReader& in) {
  switch (in.byte() % 5) {
    case 0: return {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    case 1: return {{0, 0}, {1, 0}, {0.375, 0.875}};
    case 2: return {{0, 0}, {1, 0}, {1, 0x1p-20}, {0, 0x1p-20}};  // sliver, aspect ratio 2^20
    case 3: {  // an octagon with dyadic corners
      return {{0.25, 0}, {0.75, 0}, {1, 0.25}, {1, 0.75}, {0.75, 1}, {0.25, 1}, {0, 0.75}, {0, 0.25}};
    }
    default: {  // a triangle from the bytes (may be degenerate: then Q is rejected, as it must be)
      const Vec2 a = in.unit_point(), b = in.unit_point(), c = in.unit_point();
      return {a, b, c};
    }
  }
}

// The 12 integer points of radius 5, exactly co-circular once scaled by a power of two.
const int circle5[12][2] = {{5, 0}, {4, 3}, {3, 4}, {0, 5}, {-3, 4}, {-4, 3},
                            {-5, 0}, {-4, -3}, {-3, -4}, {0, -5}, {3, -4}, {4, -3}};

Points sites_of(ByteReader& in, int n) {
  Points s;
  const int kind = in.byte() % 6;
  const double step = 1.0 / (1 << (1 + in.byte() % 5));  // grid spacing 1/2 .. 1/32
  const int line_dir = in.byte() % 3;
  for (int i = 0; i < n; ++i) {
    switch (kind) {
      case 0: s.push_back(in.unit_point()); break;                              // random
      case 1: s.emplace_back(step * (i % 5), step * (i / 5 % 5)); break;        // grid
      case 2: {                                                                 // circle
        const int* c = circle5[i % 12];
        s.emplace_back(0.5 + c[0] / 16.0, 0.5 + c[1] / 16.0);
        break;
      }
      case 3: {  // a line: horizontal, vertical or diagonal
        const double t = in.unit();
        if (line_dir == 0) s.emplace_back(t, 0.5);
        else if (line_dir == 1) s.emplace_back(0.5, t);
        else s.emplace_back(t, t);
        break;
      }
      case 4: {  // duplicates: copies of a few locations
        if (i < 3) s.push_back(in.unit_point());
        else s.push_back(s[in.byte() % i]);
        break;
      }
      default: {  // mixed, one choice per site, some outside Q (coordinates in [-0.5, 1.5))
        const int choice = in.byte() % 4;
        if (choice == 0 || i == 0) {
          s.push_back(2 * in.unit_point() - Vec2(0.5, 0.5));
        } else if (choice == 1) {
          s.push_back(s[in.byte() % i]);
        } else if (choice == 2) {
          const int gx = in.byte() % 8;
          s.emplace_back(step * gx, step * (in.byte() % 8));
        } else {
          s.emplace_back(circle5[i % 12][0] / 16.0 + 0.5, circle5[i % 12][1] / 16.0 + 0.5);
        }
      }
    }
  }
  // Nudges of about one ulp to a few sites: near-degenerate, but not exactly.
  const int nudges = in.byte() % 4;
  for (int j = 0; j < nudges; ++j) {
    Vec2& p = s[in.byte() % n];
    p.x() = std::nextafter(p.x(), in.byte() % 2 ? 2.0 : -2.0);
    p.y() += (in.byte() % 3 - 1) * 1e-13;
  }
  return s;
}

std::string exact_digits(double v) {
  std::ostringstream o;
  o.precision(17);
  o << v;
  return o.str();
}

std::string describe(const Points& region, const Points& sites, int k) {
  std::string s = "k = " + std::to_string(k) + "\nregion:";
  for (const Vec2& v : region) s += " (" + exact_digits(v.x()) + ", " + exact_digits(v.y()) + ")";
  s += "\nsites:";
  for (const Vec2& v : sites) s += " (" + exact_digits(v.x()) + ", " + exact_digits(v.y()) + ")";
  return s;
}

[[noreturn]] void fail(const std::string& what, const Points& region, const Points& sites, int k) {
  std::fprintf(stderr, "fuzz_order_k_diagram: %s\n%s\n", what.c_str(),
               describe(region, sites, k).c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ByteReader in(data, size);
  // 2..20 sites; any k for n <= 8, k <= 4 beyond. Degenerate layouts take the exact path, and
  // a coincident co-circular layout of 25 sites at k = 5 took 16 s with ASan: small inputs keep
  // the runs per second up. (k = n - 1 at n = 30 and 10^5 sites are extreme-input unit tests.)
  const int n = 2 + in.byte() % 19;
  const int k = 1 + in.byte() % (n <= 8 ? n - 1 : 4);
  Points region = region_of(in);
  Points sites = sites_of(in, n);
  // A common power-of-two scale 2^-20..2^20, with an offset: exact, so degeneracies survive.
  const int e = in.byte() % 41 - 20;
  const double scale = std::ldexp(1.0, e);
  const Vec2 offset(in.byte() % 2 ? std::ldexp(1.0, e + 2) : 0.0, 0.0);
  for (Vec2& v : region) v = v * scale + offset;
  for (Vec2& v : sites) v = v * scale + offset;

  std::optional<hovcov::ConvexPolygon> q;
  try {
    q.emplace(region);
  } catch (const hovcov::InvalidInput&) {
    return 0;  // a degenerate triangle from the bytes: rejected, as documented
  }
  const hovcov::OrderKDiagram diagram(sites, *q, k);  // valid input: must not throw

  const hovcov::ValidityReport report = diagram.check();
  if (!report.ok()) fail("check() failed: " + report.problems.front(), region, sites, k);
  // Areas come from corners rounded within 4 config::vertex_rounding_rel_precision times Q's
  // largest |coordinate|: each is off by up to that times the cell's perimeter, more than
  // 1e-9 |Q| for a thin Q far from the origin (regressions/order_k_diagram/
  // offset_thin_triangle_area_sum).
  const double q_scale = hovcov::largest_abs_coordinate(region);
  auto slack = [&](const hovcov::OrderKCell& c) {
    return 4 * hovcov::config::vertex_rounding_rel_precision * q_scale * hovcov::polygon_perimeter(c.polygon);
  };
  const double area_tol = 1e-9 * q->area();
  double sum = 0, sum_slack = 0;
  for (const hovcov::OrderKCell& c : diagram.cells()) {
    // area 0 only for a cell below the double range, which check() has already vetted
    // (regressions/order_k_diagram/subnormal_offset_grid).
    if (!(c.area >= 0) || !c.centroid.allFinite()) fail("cell with bad area or centroid", region, sites, k);
    sum += c.area;
    sum_slack += slack(c);
  }
  if (std::abs(sum - q->area()) > area_tol + sum_slack)
    fail("cell areas sum to " + exact_digits(sum) + ", |Q| = " + exact_digits(q->area()), region, sites, k);

  // The same input built split into two parts of Q (src/voronoi/region_split.hpp; forced for
  // any number of sites): at the sites' median (also past the input's end), at a place from the
  // bytes, or not. Where Q allows the split, the same cells, adjacency and areas as whole.
  const int split_mode = in.byte() % 3;
  if (split_mode != 1) {
    const double at = region.front().x() + (q->vertices().back().x() - region.front().x()) * in.unit();
    const hovcov::OrderKDiagram split(
        sites, *q, k, hovcov::test::split_options(2, split_mode == 2 ? std::optional<double>(at) : std::nullopt));
    const hovcov::ValidityReport split_report = split.check();
    if (!split_report.ok()) fail("split build: check() failed: " + split_report.problems.front(), region, sites, k);
    if (split.cells().size() != diagram.cells().size()) fail("split build: other number of cells", region, sites, k);
    for (std::size_t c = 0; c < split.cells().size(); ++c) {
      const hovcov::OrderKCell &a = split.cells()[c], &b = diagram.cells()[c];
      if (a.sites != b.sites) fail("split build: cell " + std::to_string(c) + ": other k-subset", region, sites, k);
      if (std::abs(a.area - b.area) > area_tol + slack(a) + slack(b))
        fail("split build: cell " + std::to_string(c) + ": other area", region, sites, k);
    }
    if (split.adjacency() != diagram.adjacency()) fail("split build: other adjacency", region, sites, k);
  }

  // Small inputs: the same cells as the brute-force oracle.
  if (hovcov::test::binomial(n, k) <= 120) {
    const hovcov::test::OracleDiagram o = hovcov::test::brute_force_order_k(sites, region, k);
    if (o.cells.size() != diagram.cells().size())
      fail("oracle has " + std::to_string(o.cells.size()) + " cells, diagram " +
               std::to_string(diagram.cells().size()), region, sites, k);
    for (std::size_t c = 0; c < o.cells.size(); ++c) {
      const hovcov::OrderKCell& d = diagram.cells()[c];
      if (d.sites != o.cells[c].sites) fail("cell " + std::to_string(c) + ": other k-subset", region, sites, k);
      if (std::abs(d.area - o.cells[c].area) > area_tol + slack(d))
        fail("cell " + std::to_string(c) + ": area differs from the oracle's", region, sites, k);
    }
  }
  return 0;
}
