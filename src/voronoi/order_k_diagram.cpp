// SPDX-License-Identifier: GPL-3.0-or-later
#include "hovcov/voronoi/order_k_diagram.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <tbb/enumerable_thread_specific.h>

#include "hovcov/config.hpp"
#include "hovcov/error.hpp"
#include "diagram_build.hpp"
#include "for_chunks.hpp"
#include "k_set_construction.hpp"
#include "region_cut.hpp"

namespace hovcov {
namespace {

// Exact values are formed from squares of coordinates; keep them far from overflow.
constexpr double max_abs_coordinate = 1e150;

void validate_sites(const Points& sites, int order) {
  const int n = static_cast<int>(sites.size());
  if (n < 2) throw InvalidInput("sites: at least 2 sites are needed (got " + std::to_string(n) + ")");
  if (order < 1 || order > n - 1)
    throw InvalidInput("order k = " + std::to_string(order) + " is out of range 1.." +
                       std::to_string(n - 1) + " for " + std::to_string(n) + " sites");
  for (int i = 0; i < n; ++i) {
    const Vec2& p = sites[i];
    if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || std::abs(p.x()) > max_abs_coordinate ||
        std::abs(p.y()) > max_abs_coordinate) {
      std::ostringstream s;
      s.precision(17);
      s << "sites: site " << i << " (" << p.x() << ", " << p.y() << ") is not finite or exceeds "
        << max_abs_coordinate << " in magnitude";
      throw InvalidInput(s.str());
    }
  }
}

// The least, over the polygon's edges of positive length, of the farthest vertex from the
// edge's line; 0 for a point or a segment.
double polygon_width(const Points& polygon) {
  double width = 0.0;
  bool any_edge = false;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Vec2 a = polygon[i], e = polygon[(i + 1) % polygon.size()] - a;
    const double length = e.norm();
    if (!(length > 0.0)) continue;
    double farthest = 0.0;
    for (const Vec2& v : polygon) {
      const Vec2 w = v - a;
      farthest = std::max(farthest, std::abs(e.x() * w.y() - e.y() * w.x()) / length);
    }
    width = any_edge ? std::min(width, farthest) : farthest;
    any_edge = true;
  }
  return width;
}

}  // namespace

namespace detail {

void validate_build(const Points& sites, int order, const OrderKOptions& options) {
  validate_sites(sites, order);
  if (options.threads < 0)
    throw InvalidInput("OrderKDiagram: threads = " + std::to_string(options.threads) +
                       " must be >= 0 (0: oneTBB's default)");
  const OrderKTuning& t = options.tuning;
  if (t.split_min_sites < 2)
    throw InvalidInput("OrderKDiagram: tuning.split_min_sites = " + std::to_string(t.split_min_sites) + " must be >= 2");
  if (t.parallel_grain < 0)
    throw InvalidInput("OrderKDiagram: tuning.parallel_grain = " + std::to_string(t.parallel_grain) + " must be >= 0");
  if (t.split_at && !std::isfinite(*t.split_at)) throw InvalidInput("OrderKDiagram: tuning.split_at must be finite");
}

BuildSettings settings_of(const OrderKOptions& options) {
  BuildSettings settings;
  settings.parallel = {options.threads != 1, options.tuning.parallel_grain};
  settings.split_min_sites = options.tuning.split_min_sites;
  settings.split_at = options.tuning.split_at;
  return settings;
}

}  // namespace detail

OrderKDiagram::OrderKDiagram(Points sites, ConvexPolygon region, int order, const OrderKOptions& options)
    : sites_(std::move(sites)), region_(std::move(region)), domain_(region_), order_(order) {
  detail::validate_build(sites_, order_, options);
  const detail::BuildSettings settings = detail::settings_of(options);
  detail::in_arena(options.threads, [&] {
    finish(detail::build_order_k(sites_, region_.vertices(), order_, settings), settings.parallel);
  });
}

OrderKDiagram::OrderKDiagram(Points sites, const Region& region, int order, const OrderKOptions& options)
    : OrderKDiagram(std::move(sites), region, order, Unbuilt{}) {
  detail::validate_build(sites_, order_, options);
  const detail::BuildSettings settings = detail::settings_of(options);
  detail::in_arena(options.threads, [&] {
    finish(detail::build_order_k(sites_, region_.vertices(), order_, settings), settings.parallel);
  });
}

OrderKDiagram::OrderKDiagram(Points sites, ConvexPolygon region, int order, Unbuilt)
    : sites_(std::move(sites)), region_(std::move(region)), domain_(region_), order_(order) {}

OrderKDiagram::OrderKDiagram(Points sites, const Region& region, int order, Unbuilt)
    : sites_(std::move(sites)), region_(region.hull()), domain_(region), order_(order) {}

void OrderKDiagram::finish(detail::KSetResult&& raw, const detail::Parallelism& par) {
  using detail::for_chunks;
  // Q not convex: the cells of its hull, cut exactly to Q.
  if (!domain_.is_convex()) detail::cut_to_region(raw, sites_, domain_, par);
  const int num_cells = static_cast<int>(raw.cells.size());
  // The cells come sorted by T, with their adjacency lists.
  cells_.resize(num_cells);
  for_chunks(par, num_cells, 1024, [&](int begin, int end) {
    for (int r = begin; r < end; ++r) {
      auto& src = raw.cells[r];
      OrderKCell& cell = cells_[r];
      cell.sites = std::move(src.sites);
      cell.polygon = std::move(src.polygon);
      // Canonical start (the lowest-leftmost corner), so that outputs do not depend on where the
      // construction happened to start an outline.
      std::rotate(cell.polygon.begin(),
                  std::min_element(cell.polygon.begin(), cell.polygon.end(),
                                   [](const Vec2& a, const Vec2& b) {
                                     return a.y() != b.y() ? a.y() < b.y() : a.x() < b.x();
                                   }),
                  cell.polygon.end());
      if (src.moments) {
        cell.area = src.moments->first;
        cell.centroid = src.moments->second;
      } else {
        const AreaCentroid ac = polygon_area_centroid(cell.polygon);
        cell.area = ac.area;
        cell.centroid = ac.centroid;
      }
      cell.pieces = std::move(src.pieces);
      cell.triangles = std::move(src.triangles);
      if (!domain_.is_convex() && cell.pieces.empty()) cell.pieces.push_back({cell.polygon, {}});
    }
  });
  adjacency_ = std::move(raw.adjacency);
  index_cells();
  find_neighbors(par);
}

// P_i: the cells of each agent, ascending.
void OrderKDiagram::index_cells() {
  const int n = num_sites();
  cells_of_.resize(n);
  for (auto& list : cells_of_) list.clear();
  std::vector<int> count(n, 0);
  for (const OrderKCell& cell : cells_)
    for (int i : cell.sites) ++count[i];
  for (int i = 0; i < n; ++i) cells_of_[i].reserve(count[i]);
  for (int c = 0; c < static_cast<int>(cells_.size()); ++c)
    for (int i : cells_[c].sites) cells_of_[i].push_back(c);
}

// N_i: agents sharing a cell with i, and members of cells adjacent to a cell of P_i.
void OrderKDiagram::find_neighbors(const detail::Parallelism& parallel) {
  using detail::for_chunks;
  const int n = num_sites(), k = order_;
  const int num_cells = static_cast<int>(cells_.size());
  std::vector<int> flat_t(static_cast<std::size_t>(num_cells) * k);  // T of cell c at c * k
  for (int c = 0; c < num_cells; ++c)
    std::copy(cells_[c].sites.begin(), cells_[c].sites.end(), flat_t.begin() + static_cast<std::ptrdiff_t>(c) * k);
  neighbors_.resize(n);  // each assigned below
  // Stamp arrays per thread: they only remove repeats of agents, and of cells (a cell adjacent
  // to several cells of P_i is read once).
  struct Stamps {
    std::vector<int> agent, cell;
  };
  auto make_stamps = [n, num_cells] { return Stamps{std::vector<int>(n, -1), std::vector<int>(num_cells, -1)}; };
  auto neighbours_of = [&](Stamps& stamp, int begin, int end) {
    std::vector<int> nb;  // collected here, then copied once into N_i (one allocation)
    for (int i = begin; i < end; ++i) {
      nb.clear();
      stamp.agent[i] = i;
      auto add_members = [&](int c) {
        if (stamp.cell[c] == i) return;
        stamp.cell[c] = i;
        // (From one array: each cell's own T is a separate allocation, a cache miss each.)
        for (const int* t = flat_t.data() + static_cast<std::ptrdiff_t>(c) * k, *e = t + k; t != e; ++t)
          if (stamp.agent[*t] != i) {
            stamp.agent[*t] = i;
            nb.push_back(*t);
          }
      };
      for (int c : cells_of_[i]) {
        add_members(c);
        for (int d : adjacency_[c]) add_members(d);
      }
      std::sort(nb.begin(), nb.end());
      neighbors_[i].assign(nb.begin(), nb.end());
    }
  };
  constexpr int grain = 512;
  if (detail::one_chunk(parallel, n, grain)) {  // no per-thread storage to set up
    Stamps stamp = make_stamps();
    neighbours_of(stamp, 0, n);
  } else {
    tbb::enumerable_thread_specific<Stamps> stamps(make_stamps);
    for_chunks(parallel, n, grain, [&](int begin, int end) { neighbours_of(stamps.local(), begin, end); });
  }
}

const std::vector<int>& OrderKDiagram::cells_of(int agent) const {
  if (agent < 0 || agent >= num_sites())
    throw InvalidInput("agent index " + std::to_string(agent) + " is out of range 0.." +
                       std::to_string(num_sites() - 1));
  return cells_of_[agent];
}

const std::vector<int>& OrderKDiagram::neighbors(int agent) const {
  if (agent < 0 || agent >= num_sites())
    throw InvalidInput("agent index " + std::to_string(agent) + " is out of range 0.." +
                       std::to_string(num_sites() - 1));
  return neighbors_[agent];
}

double OrderKDiagram::area_W(int agent) const {
  double a = 0.0;
  for (int c : cells_of(agent)) a += cells_[c].area;
  return a;
}

// One cell's invariants; adds the rounding slack of its area to `slack`.
void OrderKDiagram::check_cell(std::size_t c, double tol, double rounding, double& slack,
                               ValidityReport& report) const {
  auto problem = [&](const std::string& s) { report.problems.push_back(s); };
  const int n = num_sites();
  const OrderKCell& cell = cells_[c];
  const std::string name = "cell " + std::to_string(c);
  if (static_cast<int>(cell.sites.size()) != order_) problem(name + ": |T| != k");
  for (std::size_t i = 0; i < cell.sites.size(); ++i) {
    if (cell.sites[i] < 0 || cell.sites[i] >= n) problem(name + ": site index out of range");
    if (i > 0 && cell.sites[i] <= cell.sites[i - 1]) problem(name + ": T not ascending/distinct");
  }
  if (c > 0 && !(cells_[c - 1].sites < cell.sites)) problem(name + ": cells not sorted by T");
  if (!domain_.is_convex() && cell.pieces.empty()) problem(name + ": no pieces in a region that is not convex");
  if (!cell.triangles.empty()) {
    // Cut by Q's boundary: the triangles cover it.
    double area = 0.0, perimeter = 0.0;
    for (const Points& t : cell.triangles) {
      area += polygon_area_centroid(t).area;
      perimeter += polygon_perimeter(t);
    }
    slack = rounding * perimeter;
    if (!(cell.area > 0.0)) problem(name + ": area not positive");
    if (std::abs(area - cell.area) > tol + slack) problem(name + ": area differs from its triangles'");
    for (const Points& t : cell.triangles)
      for (const Vec2& p : t)
        if (!domain_.contains(p) && (nearest_point_in(domain_, p) - p).norm() > rounding)
          problem(name + ": a triangle's corner lies outside the region");
    return;
  }
  if (cell.polygon.empty()) problem(name + ": no vertices");
  if (!(cell.area >= 0.0)) {
    problem(name + ": area negative or NaN");
  } else if (cell.area == 0.0) {
    // Allowed only for a cell whose exact area is positive but thinner than the rounding of
    // its corners (e.g. sites a subnormal distance off a co-circular grid): its rounded
    // polygon has collapsed to a point or a segment, in any direction (along a slanted edge
    // of Q too: regressions/order_k_diagram/subnormal_sliver_on_slanted_edge). Its width is
    // the least, over its edges, of the farthest vertex from the edge's line.
    if (polygon_width(cell.polygon) > rounding) problem(name + ": zero area but wider than the rounding");
  }
  // Areas come from corners rounded within `rounding`, so each may be off by up to `rounding`
  // times the cell's perimeter: for a thin Q far from the origin that outgrows the relative
  // tolerance (regressions/order_k_diagram/offset_thin_triangle_area_sum).
  slack = rounding * polygon_perimeter(cell.polygon);
  const AreaCentroid ac = polygon_area_centroid(cell.polygon);
  if (std::abs(ac.area - cell.area) > tol + slack) problem(name + ": area differs from its polygon's");
  // Convex and counter-clockwise: no right turn beyond the rounding of the vertices.
  const std::size_t m = cell.polygon.size();
  for (std::size_t i = 0; m >= 3 && i < m; ++i) {
    const Vec2 a = cell.polygon[i], b = cell.polygon[(i + 1) % m], d = cell.polygon[(i + 2) % m];
    const Vec2 u = b - a, v = d - b;
    const double cross = u.x() * v.y() - u.y() * v.x();
    if (cross < -(1e-9 * u.norm() * v.norm() + rounding * (u.norm() + v.norm())))
      problem(name + ": not convex counter-clockwise at vertex " + std::to_string((i + 1) % m));
  }
  // In Q, up to the rounding of the corners (a corner of Q itself may be reported `rounding`
  // off it: regressions/order_k_diagram/offset_octagon_corner_rounding).
  for (const Vec2& p : cell.polygon) {
    bool inside = true;
    const auto& q = region_.vertices();
    for (std::size_t i = 0; i < q.size(); ++i) {
      const Vec2 e = q[(i + 1) % q.size()] - q[i], w = p - q[i];
      if (e.x() * w.y() - e.y() * w.x() < -e.norm() * (1e-9 * (1.0 + w.norm()) + rounding)) inside = false;
    }
    if (!inside) problem(name + ": vertex outside the region");
  }
}

ValidityReport OrderKDiagram::check() const {
  ValidityReport report;
  auto problem = [&](const std::string& s) { report.problems.push_back(s); };
  const double q_area = domain_.area();
  const double tol = config::validity_area_rel_tol * q_area;
  const double scale = largest_abs_coordinate(region_.vertices());
  const double rounding = 4.0 * config::vertex_rounding_rel_precision * scale;
  double total = 0.0, rounding_slack = 0.0;
  const int n = num_sites();
  for (std::size_t c = 0; c < cells_.size(); ++c) {
    double slack = 0.0;
    check_cell(c, tol, rounding, slack, report);
    rounding_slack += slack;
    total += cells_[c].area;
  }
  if (std::abs(total - q_area) > tol + rounding_slack) {
    std::ostringstream s;
    s.precision(17);
    s << "cell areas sum to " << total << ", not |Q| = " << q_area;
    problem(s.str());
  }
  double w_total = 0.0;
  for (int i = 0; i < n; ++i) {
    w_total += area_W(i);
    for (int c : cells_of_[i])
      if (!std::binary_search(cells_[c].sites.begin(), cells_[c].sites.end(), i))
        problem("cells_of(" + std::to_string(i) + ") lists a cell without it");
  }
  std::size_t memberships = 0;
  for (const auto& c : cells_of_) memberships += c.size();
  if (memberships != cells_.size() * static_cast<std::size_t>(order_)) problem("cells_of inconsistent with T");
  if (std::abs(w_total - order_ * q_area) > order_ * (tol + rounding_slack)) problem("sum of |W_i| != k |Q|");
  for (std::size_t c = 0; c < adjacency_.size(); ++c)
    for (int d : adjacency_[c]) {
      if (d == static_cast<int>(c)) problem("cell " + std::to_string(c) + " adjacent to itself");
      else if (!std::binary_search(adjacency_[d].begin(), adjacency_[d].end(), static_cast<int>(c)))
        problem("adjacency not symmetric between cells " + std::to_string(c) + " and " + std::to_string(d));
    }
  return report;
}

}  // namespace hovcov
