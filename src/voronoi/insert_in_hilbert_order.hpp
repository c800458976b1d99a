// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Internal: inserts weighted points into a CGAL regular triangulation in a spatially coherent
// order, without the random shuffle that CGAL's range insertion does (its generator's state
// would make two builds of the same input insert in different orders, and so start cell
// outlines differently):
//  - insert_in_candidate_order: in the candidates' own order. The certified levels use it: the
//    locations are numbered along a Hilbert curve and each level's candidates come out in the
//    order of the cells they are derived from (k_set_construction.cpp), so the order is already
//    coherent, and sorting it again cost about 5% of an order-5 build.
//  - insert_in_hilbert_order: sorted along a Hilbert curve first, whatever the input order. The
//    exact level keeps it: it is rare, and its exact arithmetic outweighs a sort.
//  - hilbert_order: that sort, for the locations' numbering (group_locations) and the
//    benchmarks' all-subsets peer too.
#include <CGAL/Spatial_sort_traits_adapter_2.h>
#include <CGAL/hilbert_sort.h>
#include <CGAL/property_map.h>

#include <utility>
#include <vector>

namespace hovcov::detail {

// The indices of `points` in the order of a Hilbert curve through them. The middle policy
// (halving boxes) rather than the median one: the same locality for insertion, and no
// nth_element passes over the points (5% of a build's time at 10^4 sites).
template <class Traits>
std::vector<int> hilbert_order(const std::vector<typename Traits::Point_2>& points, const Traits& traits = Traits()) {
  using Entry = std::pair<typename Traits::Point_2, int>;
  std::vector<Entry> curve;
  curve.reserve(points.size());
  for (std::size_t c = 0; c < points.size(); ++c) curve.emplace_back(points[c], static_cast<int>(c));
  using Map = CGAL::First_of_pair_property_map<Entry>;
  CGAL::hilbert_sort(curve.begin(), curve.end(), CGAL::Spatial_sort_traits_adapter_2<Traits, Map>(Map(), traits),
                     CGAL::Hilbert_sort_middle_policy());
  std::vector<int> order;
  order.reserve(curve.size());
  for (const Entry& e : curve) order.push_back(e.second);
  return order;
}

// `input[c] = (weighted point, c)`; every vertex (hidden ones too) gets info c.
template <class RT>
void insert_in_hilbert_order(RT& rt, const std::vector<std::pair<typename RT::Weighted_point, int>>& input) {
  std::vector<typename RT::Bare_point> bare_points;
  bare_points.reserve(input.size());
  const auto bare = rt.geom_traits().construct_point_2_object();
  for (const auto& entry : input) bare_points.push_back(bare(entry.first));
  typename RT::Face_handle hint;
  for (int c : hilbert_order(bare_points, rt.geom_traits())) {
    const auto v = rt.insert(input[c].first, hint);
    if (v != typename RT::Vertex_handle()) {
      v->info() = input[c].second;
      hint = v->face();
    }
  }
}

// `input[c] = (weighted point, c)`, inserted in order c = 0, 1, ...; every vertex (hidden ones
// too) gets info c.
template <class RT>
void insert_in_candidate_order(RT& rt, const std::vector<std::pair<typename RT::Weighted_point, int>>& input) {
  typename RT::Face_handle hint;
  for (const auto& [wp, c] : input) {
    const auto v = rt.insert(wp, hint);
    if (v != typename RT::Vertex_handle()) {
      v->info() = c;
      hint = v->face();
    }
  }
}

}  // namespace hovcov::detail
