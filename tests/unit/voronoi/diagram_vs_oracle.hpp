// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Compares an `OrderKDiagram` with the brute-force oracle: the same set of k-subsets T, the same
/// adjacency (as pairs of T), the same P_i and N_i, and areas, centroids and vertices within the
/// tolerances below.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "hovcov/config.hpp"
#include "hovcov/voronoi/order_k_diagram.hpp"
#include "support/brute_force_oracle.hpp"
#include "voronoi_test_helpers.hpp"

namespace hovcov::test {

/// Tolerances, relative to stated scales. The oracle's values are the exact ones rounded once.
/// The library rounds each exact vertex to within config::vertex_rounding_rel_precision times
/// (|coordinate| + Q's largest |coordinate|), i.e. within 2 * that * L, and computes area and centroid in double from the rounded vertices; moving
/// every vertex by up to d = 1e-15 L moves each edge by up to d, so the area changes by up to
/// P d (P the cell's perimeter). Hence, with L = max(diam Q, max |coordinate of Q|):
///  - vertices: |dv| <= vertex_rel * L;
///  - areas: |dA| <= area_rel * A + d (P + 8 d m)   (A the exact area, d = rounding_rel L,
///    m the vertex count; the 8 d m term covers cells smaller than the rounding itself);
///  - centroids: |dc| <= centroid_rel * diam Q + min(1, 2 tol_A / A) * diam(cell), since the
///    centroid is a first moment (taken about a vertex) divided by the area;
///  - |W_i|: the sum of its cells' area tolerances (+ 1e-15 diam(Q)^2 for the summation): with
///    Q far from the origin, the rounding term d P outgrows diam(Q)^2.
/// The strict choice (area_rel relative to the cell's own area only, rounding_rel = 0) fails
/// for cells thinner than about 1e-4 for the reason above.
struct Tolerances {
  double vertex_rel = 1e-12;
  double area_rel = 1e-12;
  double rounding_rel = 2 * config::vertex_rounding_rel_precision;
  double centroid_rel = 1e-12;
};

inline double perimeter(const Points& p) {
  double s = 0;
  for (std::size_t i = 0; i < p.size(); ++i) s += (p[(i + 1) % p.size()] - p[i]).norm();
  return s;
}

inline std::string subset_string(const std::vector<int>& t) {
  std::ostringstream s;
  s << "{";
  for (std::size_t i = 0; i < t.size(); ++i) s << (i ? "," : "") << t[i];
  s << "}";
  return s.str();
}

inline std::string points_string(const Points& pts) {
  std::ostringstream s;
  s.precision(17);
  s << "{";
  for (std::size_t i = 0; i < pts.size(); ++i) {
    s << (i ? ", " : "") << "{" << pts[i].x() << ", " << pts[i].y() << "}";
  }
  s << "}";
  return s.str();
}

using SubsetPairs = std::set<std::pair<std::vector<int>, std::vector<int>>>;

template <class Cells>
SubsetPairs adjacent_subset_pairs(const Cells& cells, const std::vector<std::vector<int>>& adj) {
  SubsetPairs out;
  for (std::size_t a = 0; a < adj.size(); ++a) {
    for (int b : adj[a]) {
      const auto& ta = cells[a].sites;
      const auto& tb = cells[static_cast<std::size_t>(b)].sites;
      out.insert(ta < tb ? std::make_pair(ta, tb) : std::make_pair(tb, ta));
    }
  }
  return out;
}

/// N_i from the oracle, straight from docs/mathematics.md ("Order-k cells").
inline std::vector<std::vector<int>> oracle_neighbors(const OracleDiagram& o, int n) {
  std::vector<std::set<int>> nb(static_cast<std::size_t>(n));
  for (std::size_t c = 0; c < o.cells.size(); ++c) {
    for (int i : o.cells[c].sites) {
      auto& s = nb[static_cast<std::size_t>(i)];
      s.insert(o.cells[c].sites.begin(), o.cells[c].sites.end());
      for (int d : o.adjacency[c]) {
        const auto& t = o.cells[static_cast<std::size_t>(d)].sites;
        s.insert(t.begin(), t.end());
      }
    }
  }
  std::vector<std::vector<int>> out(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    auto& s = nb[static_cast<std::size_t>(i)];
    s.erase(i);
    out[static_cast<std::size_t>(i)].assign(s.begin(), s.end());
  }
  return out;
}

/// Everything the diagram reports, checked against the oracle. Stops at the first kind of
/// mismatch and describes it.
inline ::testing::AssertionResult matches_oracle(const OrderKDiagram& d, const OracleDiagram& o,
                                                 const Points& region, const Tolerances& tol = {}) {
  const double diam = diameter(region);
  double coord = 0;
  for (const Vec2& p : region) coord = std::max(coord, p.cwiseAbs().maxCoeff());
  const double length_scale = std::max(diam, coord);

  std::vector<std::vector<int>> got_t, want_t;
  for (const auto& c : d.cells()) got_t.push_back(c.sites);
  for (const auto& c : o.cells) want_t.push_back(c.sites);
  if (got_t != want_t) {
    std::ostringstream s;
    const std::set<std::vector<int>> g(got_t.begin(), got_t.end()), w(want_t.begin(), want_t.end());
    s << "k-subsets differ (" << got_t.size() << " cells, expected " << want_t.size() << ")";
    for (const auto& t : w) {
      if (!g.count(t)) {
        s << "\n  missing " << subset_string(t);
        const auto it = std::find_if(o.cells.begin(), o.cells.end(),
                                     [&](const OracleCell& c) { return c.sites == t; });
        s << " (area " << it->area << ")";
      }
    }
    for (const auto& t : g) {
      if (!w.count(t)) s << "\n  extra " << subset_string(t);
    }
    if (g.size() == got_t.size() && g == w) s << "\n  (same set, but not sorted lexicographically)";
    return ::testing::AssertionFailure() << s.str();
  }

  const SubsetPairs got_adj = adjacent_subset_pairs(d.cells(), d.adjacency());
  const SubsetPairs want_adj = adjacent_subset_pairs(o.cells, o.adjacency);
  if (got_adj != want_adj) {
    std::ostringstream s;
    s << "adjacency differs";
    for (const auto& p : want_adj) {
      if (!got_adj.count(p)) s << "\n  missing " << subset_string(p.first) << " - " << subset_string(p.second);
    }
    for (const auto& p : got_adj) {
      if (!want_adj.count(p)) s << "\n  extra " << subset_string(p.first) << " - " << subset_string(p.second);
    }
    return ::testing::AssertionFailure() << s.str();
  }
  if (d.adjacency() != o.adjacency) {
    return ::testing::AssertionFailure() << "adjacency lists are not ascending or not symmetric";
  }

  // Per-cell values: all mismatches are listed (up to a few), not just the first.
  std::ostringstream cell_errors;
  int num_cell_errors = 0;
  std::vector<double> area_tols(o.cells.size());  // per cell, for the sums |W_i| below
  for (std::size_t c = 0; c < o.cells.size(); ++c) {
    const OracleCell& want = o.cells[c];
    const OrderKCell& got = d.cells()[c];
    const std::string t = subset_string(want.sites);
    // Perimeter padded by the rounding itself, for cells smaller than the rounding (a cell of
    // diameter 1e-17 may round to any polygon within d of its vertices).
    const double d_round = tol.rounding_rel * length_scale;
    const double padded_perimeter = perimeter(want.polygon) + 8 * d_round * static_cast<double>(want.polygon.size());
    const double area_tol = tol.area_rel * want.area + d_round * padded_perimeter;
    area_tols[c] = area_tol;
    const double centroid_tol =
        tol.centroid_rel * diam + std::min(1.0, 2 * area_tol / want.area) * diameter(want.polygon);
    std::ostringstream e;
    e.precision(17);
    if (!(std::abs(got.area - want.area) <= area_tol)) {
      e << "\n  cell " << t << ": area " << got.area << ", expected " << want.area << " (error "
        << std::abs(got.area - want.area) << ", tolerance " << area_tol << ")";
    }
    if (!((got.centroid - want.centroid).norm() <= centroid_tol)) {
      e << "\n  cell " << t << ": centroid " << got.centroid.transpose() << ", expected "
        << want.centroid.transpose() << " (error " << (got.centroid - want.centroid).norm()
        << ", tolerance " << centroid_tol << ")";
    }
    // Vertices: each exact corner has a rounded vertex near it and vice versa. Counts may differ
    // only for corners closer than the rounding, which OrderKCell::polygon merges.
    auto hausdorff_side = [](const Points& from, const Points& to) {
      double worst = 0;
      for (const Vec2& v : from) {
        double best = std::numeric_limits<double>::infinity();
        for (const Vec2& g : to) best = std::min(best, (g - v).norm());
        worst = std::max(worst, best);
      }
      return worst;
    };
    const double vertex_tol = tol.vertex_rel * length_scale;
    const double far = std::max(hausdorff_side(want.polygon, got.polygon), hausdorff_side(got.polygon, want.polygon));
    if (!(far <= vertex_tol) || got.polygon.size() > want.polygon.size()) {
      e << "\n  cell " << t << ": vertices differ by " << far << "\n    got      " << points_string(got.polygon)
        << "\n    expected " << points_string(want.polygon);
    }
    if (!e.str().empty() && ++num_cell_errors <= 5) cell_errors << e.str();
  }
  if (num_cell_errors > 0) {
    return ::testing::AssertionFailure() << num_cell_errors << " of " << o.cells.size()
                                         << " cells differ in their values" << cell_errors.str();
  }

  const int n = d.num_sites();
  const std::vector<std::vector<int>> want_nb = oracle_neighbors(o, n);
  for (int i = 0; i < n; ++i) {
    std::vector<int> want_p;
    double want_w = 0, w_tol = 0;  // |W_i| is a sum of cell areas: their tolerances add up
    for (std::size_t c = 0; c < o.cells.size(); ++c) {
      const auto& s = o.cells[c].sites;
      if (std::binary_search(s.begin(), s.end(), i)) {
        want_p.push_back(static_cast<int>(c));
        want_w += o.cells[c].area;
        w_tol += area_tols[c];
      }
    }
    if (d.cells_of(i) != want_p) return ::testing::AssertionFailure() << "cells_of(" << i << ") differs";
    if (d.neighbors(i) != want_nb[static_cast<std::size_t>(i)]) {
      return ::testing::AssertionFailure() << "neighbors(" << i << ") differs";
    }
    if (std::abs(d.area_W(i) - want_w) > w_tol + 1e-15 * diam * diam) {
      return ::testing::AssertionFailure() << "area_W(" << i << ") = " << d.area_W(i) << ", expected " << want_w;
    }
  }
  return ::testing::AssertionSuccess();
}

}  // namespace hovcov::test
