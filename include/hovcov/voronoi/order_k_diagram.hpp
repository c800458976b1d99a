// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// OrderKDiagram: the exact order-k Voronoi partition of a convex region; OrderKBuilder: builds
/// one after another that reuse what the last one found.
///
/// In: n >= 2 sites p_0..p_{n-1} (finite, |coordinates| <= 1e150, coincident allowed, inside Q or
/// not), a convex region Q, an order 1 <= k <= n-1. Out: the cells V(T) ∩ Q of positive area
/// (docs/mathematics.md, "Order-k cells"), sorted by T, each with its polygon (counter-clockwise),
/// area and centroid; the adjacency of cells (closures that share a point; a boundary segment of
/// positive length inside Q when Q is not convex); P_i (`cells_of`),
/// N_i (`neighbors`) and |W_i| (`area_W`).
///
/// Guarantees. Which k-sets have cells, which cells touch, and zero-area rejection are exact for
/// the given doubles, co-circular (grid), collinear and coincident sites included. Only outputs
/// are rounded: each vertex within config::vertex_rounding_rel_precision times (|coordinate| +
/// Q's largest |coordinate|) of the exact one; area and centroid from the rounded vertices (from
/// the exact ones for cells within ~1e3 rounding units of degenerate). Coincident sites: the
/// lower index is closer. The result is bitwise the same for every thread count and whether or
/// not an OrderKBuilder reused an earlier build; `tuning` changes the bits of cells joined
/// across a split only (at the last place). How the cells are found, and why each step is
/// exact: docs/construction.md.
///
/// Thread-safety: a built diagram is immutable and its const members may be called
/// concurrently; concurrent constructions are independent. An OrderKBuilder is not to be used by
/// two threads at once (one builder per thread; a moved-from builder may be assigned to or
/// destroyed, or used again: it then starts afresh).
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hovcov/config.hpp"
#include "hovcov/geometry/convex_polygon.hpp"
#include "hovcov/geometry/region.hpp"
#include "hovcov/geometry/vec2.hpp"

namespace hovcov {

namespace detail {
struct KSetResult;   // src/voronoi/level.hpp
struct Parallelism;
}

/// One connected piece of a cell in a region that is not convex: its outer ring (counter-clockwise)
/// and its holes (clockwise), the exact corners rounded to double, no closing repeats.
struct CellPiece {
  Points outer;              ///< counter-clockwise
  std::vector<Points> holes; ///< each clockwise
};

/// One order-k cell V(T) ∩ Q of positive area (coordinates in Q's length unit).
struct OrderKCell {
  std::vector<int> sites;  ///< T: k agent indices, ascending
  /// The exact corners rounded to double: convex, counter-clockwise from the lowest (then
  /// leftmost) corner, no closing repeat, no collinear corners. Corners that round to the same
  /// double are merged, so a cell narrower than the rounding (about 1e-14 of Q's scale) can have
  /// fewer than 3 vertices.
  Points polygon;
  /// |V(T) ∩ Q| > 0 (area unit): from the rounded polygon, or from the exact one for a cell too
  /// small for the rounded polygon to give it to about 1e-3 relative. An exact area below the
  /// smallest double (sites a subnormal distance apart) rounds to 0: the cell is still listed.
  double area = 0.0;
  /// The centroid of V(T) ∩ Q, computed like `area`.
  Vec2 centroid = Vec2::Zero();
  /// Q not convex (a Region with holes or a non-convex outer ring): the connected pieces of
  /// V(T) ∩ Q, sorted by their outer ring's lowest-leftmost corner. Empty when Q is convex.
  std::vector<CellPiece> pieces;
  /// Q not convex and the cell cut by Q's boundary (non-convex, holed or in several pieces):
  /// `polygon` is then empty and these counter-clockwise triangles (the exact pieces'
  /// triangulation, rounded) cover the cell; area and centroid are the exact ones, rounded.
  /// Empty otherwise: `polygon` is then the whole cell.
  std::vector<Points> triangles;
};

/// How a build is organised: speed only (see the file comment for what it changes).
struct OrderKTuning {
  /// Builds of at least this many sites are made as two builds over two overlapping parts of Q,
  /// one per thread, and merged (docs/construction.md, "Split builds").
  int split_min_sites = config::split_build_min_sites;
  /// Where the parts meet, along Q's longer extent; nullopt: at the sites' median.
  std::optional<double> split_at;
  /// When > 0, every parallel loop of a build splits into chunks of this many items (so that
  /// tests exercise the parallel path on small inputs).
  int parallel_grain = 0;
};

/// Options of a build.
struct OrderKOptions {
  /// Worker threads: 0 = oneTBB's default (all cores, or a tbb::global_control limit);
  /// n >= 1 runs in a tbb::task_arena of n threads (1 = the calling thread only).
  int threads = 0;
  OrderKTuning tuning{};  ///< split and chunking (speed only)
};

/// How the levels of a build were decided (OrderKBuilder::last_stats; for tests and benchmarks).
struct OrderKBuildStats {
  int certified_levels = 0;      ///< levels decided by the certified fast path
  int exact_levels = 0;          ///< levels decided exactly (a certificate was uncertain)
  int warm_levels = 0;           ///< certified levels that took the last build's triangulation
  int kept_candidates = 0;       ///< levels whose candidates were the last build's
  int rederived_candidates = 0;  ///< levels whose candidates were derived again although all below were warm
  const char* fallback_reason = "";  ///< the first uncertain certificate of the last exact level
  std::vector<int> candidates, cells;  ///< per level: candidate j-sets, cells kept
  int split_parts = 0;  ///< 2 when the build was split (the counts above are the parts' sums)
  int part_sites = 0;   ///< a split build: the larger part's number of sites
};

/// Result of `OrderKDiagram::check()`: empty `problems` means valid.
struct ValidityReport {
  std::vector<std::string> problems;  ///< one human-readable line per violated invariant
  /// @return true when no invariant is violated.
  bool ok() const { return problems.empty(); }
};

/// The order-k Voronoi diagram of n sites in a convex region Q (see the file comment).
/// Immutable once built; const member functions may be called concurrently.
class OrderKDiagram {
 public:
  /// Builds the diagram.
  /// @param[in] sites   n by 2 agent positions (same length unit as Q), n >= 2, finite,
  ///                    |coordinates| <= 1e150; coincident sites are allowed.
  /// @param[in] region  the convex region Q.
  /// @param[in] order   k, 1 <= k <= n-1.
  /// @param[in] options worker threads and tuning (speed only).
  /// @throws InvalidInput for n < 2, k out of range, NaN/infinite or overflowing coordinates,
  ///         threads < 0, split_min_sites < 2, parallel_grain < 0, a non-finite split_at.
  OrderKDiagram(Points sites, ConvexPolygon region, int order, const OrderKOptions& options = {});
  /// Builds the diagram in a region Q that need not be convex (holes allowed): the diagram of
  /// Q's convex hull cut exactly to Q (docs/construction.md, "Regions with holes"). A convex
  /// Q without holes gives the same bits as the ConvexPolygon constructor.
  OrderKDiagram(Points sites, const Region& region, int order, const OrderKOptions& options = {});

  /// @return k.
  int order() const { return order_; }
  /// @return n, the number of sites.
  int num_sites() const { return static_cast<int>(sites_.size()); }
  /// @return the sites as given (n positions).
  const Points& sites() const { return sites_; }
  /// @return the convex region the diagram was built in: Q when Q is convex, else the convex
  ///         hull of Q's outer ring.
  const ConvexPolygon& region() const { return region_; }
  /// @return the region Q itself, holes included (= region() when Q is convex).
  const Region& domain() const { return domain_; }

  /// @return the cells of positive area, sorted lexicographically by T; their areas sum to |Q|.
  const std::vector<OrderKCell>& cells() const { return cells_; }
  /// @return one list per cell c (same indexing as cells()): the indices of the cells whose
  ///         closure shares a point with cell c, ascending, without c. In a region that is
  ///         not convex (holes, or a non-convex outer ring) the cells must share a boundary
  ///         segment of positive length inside Q (issue 20): cells that touch at one point, or
  ///         meet only inside an obstacle, across its corner or along its edge, are not adjacent.
  const std::vector<std::vector<int>>& adjacency() const { return adjacency_; }
  /// P_i as cell indices.
  /// @param[in] agent i, 0 <= i < n.
  /// @return the indices (into cells()) of the cells whose T contains agent i, ascending.
  /// @throws InvalidInput when agent is out of range.
  const std::vector<int>& cells_of(int agent) const;
  /// N_i (docs/mathematics.md, "Order-k cells").
  /// @param[in] agent i, 0 <= i < n.
  /// @return the agents, ascending and without i, that share a cell of P_i or belong to a cell
  ///         adjacent to one.
  /// @throws InvalidInput when agent is out of range.
  const std::vector<int>& neighbors(int agent) const;
  /// |W_i|, the area covered by agent i.
  /// @param[in] agent i, 0 <= i < n.
  /// @return the sum of the areas of the cells of P_i (Q's area unit).
  /// @throws InvalidInput when agent is out of range.
  double area_W(int agent) const;

  /// Checks the invariants: areas sum to |Q|, sum_i |W_i| = k|Q|, every polygon convex and
  /// counter-clockwise with the stated area, |T| = k ascending and distinct, adjacency symmetric
  /// and irreflexive, cells_of consistent with T. Sums of areas are compared within
  /// config::validity_area_rel_tol |Q| plus, per cell, the rounding of its corners times its
  /// perimeter (the corners' precision bounds the areas' for a thin Q far from the origin).
  /// @return the violated invariants (empty when valid); never throws for a built diagram.
  ValidityReport check() const;
  /// @return check().ok().
  bool is_valid() const { return check().ok(); }

 private:
  friend class OrderKBuilder;
  struct Unbuilt {};
  OrderKDiagram(Points sites, ConvexPolygon region, int order, Unbuilt);
  OrderKDiagram(Points sites, const Region& region, int order, Unbuilt);
  void finish(detail::KSetResult&& raw, const detail::Parallelism& parallel);
  void check_cell(std::size_t c, double tol, double rounding, double& slack, ValidityReport& report) const;
  void index_cells();
  void find_neighbors(const detail::Parallelism& parallel);

  Points sites_;
  ConvexPolygon region_;
  Region domain_;
  int order_;
  std::vector<OrderKCell> cells_;
  std::vector<std::vector<int>> adjacency_;
  std::vector<std::vector<int>> cells_of_;
  std::vector<std::vector<int>> neighbors_;
};

/// Builds order-k diagrams one after another, each handing the next what it found: its
/// triangulations (a level whose candidates are the same first tries the last build's
/// triangulation, and takes it only where the certificates of a fresh build prove it is this
/// input's) and, through `recycle`, the storage of diagrams no longer needed. Any sequence of
/// inputs is fine (a different n, k or Q just builds afresh); it pays when the sites moved
/// little, as between the steps of a simulation. Every diagram is bitwise equal to a fresh
/// OrderKDiagram(sites, region, order, options). Not for two threads at once.
class OrderKBuilder {
 public:
  /// @param[in] options  threads and tuning of every build.
  /// @throws InvalidInput  as OrderKDiagram for bad options.
  explicit OrderKBuilder(const OrderKOptions& options = {});
  ~OrderKBuilder();
  OrderKBuilder(OrderKBuilder&&) noexcept;
  OrderKBuilder& operator=(OrderKBuilder&&) noexcept;
  OrderKBuilder(const OrderKBuilder&) = delete;
  OrderKBuilder& operator=(const OrderKBuilder&) = delete;

  /// The diagram of `sites` in `region` (arguments and errors as OrderKDiagram's constructor).
  OrderKDiagram build(Points sites, ConvexPolygon region, int order);
  /// The diagram of `sites` in a region that need not be convex (as the Region constructor).
  OrderKDiagram build(Points sites, const Region& region, int order);
  /// Hands back a diagram no longer needed: the next build takes its storage.
  void recycle(OrderKDiagram&& spent);
  /// How the last build's levels were decided (empty before the first build).
  const OrderKBuildStats& last_stats() const;
  /// Forgets the last build's triangulations and any recycled storage.
  void clear();
  /// @return the options every build uses.
  const OrderKOptions& options() const { return options_; }

 private:
  OrderKDiagram build_into(OrderKDiagram unbuilt);
  struct State;  // the last build's structure, storage, stats (order_k_builder.cpp)
  OrderKOptions options_;
  std::unique_ptr<State> state_;
};

}  // namespace hovcov
