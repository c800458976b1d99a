#pragma once
/// @file
/// OrderKDiagram: the exact order-k Voronoi partition of a convex region.
///
/// In: n >= 2 sites (agents) p_0..p_{n-1}, a convex region Q, an order 1 <= k <= n-1.
/// Out: the cells V(T) of positive area (docs/mathematics.md, "Order-k cells"), each with its sorted k-subset
/// T, its convex polygon (counter-clockwise), area and centroid; the adjacency of cells (closed
/// cells that share at least one point); P_i (`cells_of`) and the neighbour sets N_i.
///
/// Construction (docs/mathematics.md, "How the cells are found"): level 1 is the Delaunay triangulation of the
/// distinct site locations; level j inserts the candidate j-sets (a level-(j-1) cell plus one
/// Delaunay neighbour of a member, or one more copy of a coincident member) as weighted points
/// (s_T = sum p_t, w_T = |s_T|^2 - j sum |p_t|^2) into a CGAL Regular_triangulation_2 and clips
/// each power cell to Q. A level-(j-1) cell whose whole power cell lies strictly inside Q takes
/// fewer candidates: T + b for the new member b of each neighbour cell T - a + b (the region of
/// the j-th nearest site crosses the boundary of V(T), since that site is not in V(T)).
/// Between levels a superset of the cells is enough, so every triangulation vertex is kept but
/// those whose bounded power cell lies certainly outside one edge of Q.
///
/// Large inputs (config::split_build_min_sites sites or more) are built as two such builds, one
/// for each of two overlapping parts of Q (across its longer extent, at the sites' median),
/// merged: two threads then build one part each, where the triangulation inside a build is
/// serial. The parts' chords end exactly on Q's edges, which makes the merged combinatorics
/// exact (src/voronoi/region_split.hpp gives the argument); a cell crossing the overlap is
/// joined from its two pieces. When no chord with exact ends is found (Q without an edge that
/// a nearby axis-parallel line meets in a double point: axis-aligned rectangles always have
/// one), or Q is narrower than about 1/1000 of its largest coordinate (its offset from the
/// origin would make the rounding of two reports of one corner too coarse to match them), or a
/// joined cell would be too thin for its rounded pieces, Q is built whole.
///
/// Exactness. Everything that decides combinatorics is exact for the given doubles: sums,
/// weights, power centres and clipping are CGAL Epeck (lazy exact rationals behind interval
/// filters), so which k-sets have cells, which cells are adjacent, and zero-area rejection are
/// exact also for co-circular (grid), collinear and coincident sites. Only the outputs are
/// rounded: each polygon vertex is the exact vertex rounded to double within
/// `config::vertex_rounding_rel_precision` times (|coordinate| + Q's largest |coordinate|); area
/// and centroid are computed from the rounded vertices (exactly for cells within ~1e3 rounding
/// units of degenerate). Speed: each level is first built in double precision (CGAL Epick with a
/// statically filtered power test) and certified with interval arithmetic on the exact values;
/// only where a certificate is uncertain (co-circular, collinear, coincident or nearly so) is the
/// level rebuilt in Epeck. Limits: |coordinates| must be finite; squares of coordinates must not
/// overflow (|x| < 1e150) since exact values are formed from them.
///
/// Threads (OrderKOptions::threads): the parts of a split build, and within a build the
/// certification, clipping and output of a level and the final sorting, run as oneTBB tasks
/// that write only their own slots; the double-precision triangulation, the exact fallback and
/// all exact (Epeck) work of a build stay serial, in a fixed order. Whether and where a build is
/// split depends on the input only. So the diagram is bitwise the same for every thread count.
///
/// Ties (coincident sites) follow docs/mathematics.md: the lower index is closer, so a cell's T contains the
/// lowest-indexed copies of a coincident group. Sites on Q's boundary or outside Q are legal.
///
/// Warm start (OrderKOptions::warm_start): a diagram built before, e.g. at the previous step of a
/// simulation, whose triangulations were kept (OrderKOptions::keep_structure). A level whose
/// candidate k-sets are the same as there first tries the earlier triangulation instead of
/// building one, and takes it only if the same certificates as a fresh build's prove it is this
/// input's (unique) triangulation: every face counter-clockwise, the hull convex and turning once,
/// every edge strictly locally regular; otherwise the level is built afresh. Everything computed
/// from a triangulation depends only on the triangulation itself, so the diagram is bitwise the
/// same with or without a warm start.
///
/// Deterministic: the same input gives the same bits. Thread-safety: a constructed diagram is
/// immutable, and its const member functions may be called concurrently; concurrent
/// constructions are independent.
#include <memory>
#include <string>
#include <vector>

#include "hovcov/geometry/convex_polygon.hpp"
#include "hovcov/geometry/vec2.hpp"

namespace hovcov {

namespace detail {
struct BuildStructure;  // the kept triangulations (src/voronoi/k_set_construction.hpp)
}

class OrderKDiagram;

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
};

/// Options of the OrderKDiagram construction.
struct OrderKOptions {
  /// Worker threads: 0 = oneTBB's default (all cores, or a tbb::global_control limit);
  /// n >= 1 runs in a tbb::task_arena of n threads (1 = the calling thread only). The diagram is
  /// bitwise identical for every value.
  int threads = 0;
  /// A diagram to warm-start from (see the file comment), or nullptr. Any diagram will do (it
  /// helps when the sites moved little); it must outlive the construction only. The result does
  /// not depend on it.
  const OrderKDiagram* warm_start = nullptr;
  /// Keep this diagram's triangulations, for use as a later warm start (a few ints per
  /// candidate k-set of every level).
  bool keep_structure = false;
  /// A diagram that is no longer needed (e.g. the one before the warm start in a simulation),
  /// or nullptr: this construction takes its lists' storage instead of allocating its own, and
  /// leaves it empty (to be destroyed or assigned to only). Ignored when it is the warm start.
  /// The result does not depend on it.
  OrderKDiagram* recycle = nullptr;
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
  /// @param[in] options worker threads (OrderKOptions); the result does not depend on them.
  /// @throws InvalidInput for n < 2, k out of range, NaN/infinite or overflowing coordinates,
  ///         threads < 0.
  OrderKDiagram(Points sites, ConvexPolygon region, int order, const OrderKOptions& options = {});

  /// @return k.
  int order() const { return order_; }
  /// @return n, the number of sites.
  int num_sites() const { return static_cast<int>(sites_.size()); }
  /// @return the sites as given (n positions).
  const Points& sites() const { return sites_; }
  /// @return the region Q as given.
  const ConvexPolygon& region() const { return region_; }

  /// @return the cells of positive area, sorted lexicographically by T; their areas sum to |Q|.
  const std::vector<OrderKCell>& cells() const { return cells_; }
  /// @return one list per cell c (same indexing as cells()): the indices of the cells whose
  ///         closure shares a point with cell c, ascending, without c.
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
  /// @return true when the triangulations were kept (OrderKOptions::keep_structure).
  bool has_structure() const { return structure_ != nullptr; }

 private:
  void build(bool parallel, const OrderKOptions& options);

  Points sites_;
  ConvexPolygon region_;
  int order_;
  std::vector<OrderKCell> cells_;
  std::vector<std::vector<int>> adjacency_;
  std::vector<std::vector<int>> cells_of_;
  std::vector<std::vector<int>> neighbors_;
  std::shared_ptr<const detail::BuildStructure> structure_;  // OrderKOptions::keep_structure
};

}  // namespace hovcov
