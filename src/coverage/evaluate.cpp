// SPDX-License-Identifier: GPL-3.0-or-later
#include "hovcov/coverage/evaluate.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <utility>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>
#include <tbb/task_arena.h>

#include "cell_pieces.hpp"
#include "hovcov/error.hpp"
#include "hovcov/quadrature/distance_moments.hpp"
#include "hovcov/quadrature/fan_triangulation.hpp"
#include "hovcov/quadrature/polygon_moments.hpp"
#include "hovcov/quadrature/raster_clipping.hpp"
#include "hovcov/quadrature/raster_distance_moments.hpp"
#include "hovcov/quadrature/raster_row_sums.hpp"
#include "hovcov/quadrature/site_fan.hpp"
#include "hovcov/quadrature/triangle_rule.hpp"
#include "with_threads.hpp"

namespace hovcov::coverage {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kTiny = std::numeric_limits<double>::min();
constexpr std::size_t kMaxLineNodes = config::max_triangle_rule_degree / 2 + 2;

// A quadrature element: the part s in [s0, s1], v in [v0, v1] of the fan triangle (a, b, c) in
// its collapsed (Duffy) coordinates q = a + s ((1-v)(b-a) + v (c-a)), Jacobian 2|abc| s. A cone
// singularity at a (a site) is smooth in (s, v), and refinement splits the (s, v) rectangle, so
// every element keeps the singular apex as its collapsed corner. phi is the density's constant
// value on it (uniform, or a raster pixel), NaN when phi must be evaluated per node.
// Site-separated elements (Integrand::separated) carry the terms of one site, fanned from it:
// `site` is its index t in T (-1: none), `coef` = df/dd_t on the piece; their jacobian is signed
// (`site_fan`). The elements of one fan of the piece also carry mass and first moment
// (`moments`) and the terms of the sites too far from the piece for a fan of their own
// (`riders`, bit t for site t).
struct Element {
  Vec2 a, e1, e2;  // apex, b - a, c - a
  double jacobian; // 2 |abc| (signed for site-separated elements)
  double s0, s1, v0, v1;
  double phi;
  int level = 1;   // its rules: Context::ladder[level] (kept), ladder[level - 1] (estimate)
  int site = -1;
  double coef = 0;
  bool moments = true;
  // mu > 0: [v0, v1] is in sigma, v = foot + mu sinh(sigma) (see sinh_map)
  double foot = 0, mu = 0;
  std::uint64_t riders = 0;
};

double bbox_diameter(const Points& p) {
  if (p.empty()) return 0.0;
  Vec2 lo = p[0], hi = p[0];
  for (const Vec2& v : p) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  return (hi - lo).norm();
}

// A fan element whose apex p is close to its far edge's line (height h, edge length L): the
// unit vector (p - q)/|p - q| and |q - p| along v vary like sqrt(h^2 + L^2 (v - foot)^2), nearly
// singular at v = foot +- i h/L. With v = foot + (h/L) sinh(sigma) that is h cosh(sigma),
// analytic in a strip of half-width pi/2 whatever h/L (the sinh transformation of nearly
// singular integrals, Johnston and Elliott 2005); dv = (h/L) cosh(sigma) dsigma. For h/L
// large the map is nearly linear and costs nothing in nodes.
void sinh_map(Element& el) {
  const Vec2 d = el.e2 - el.e1;
  const double L2 = d.squaredNorm();
  const double mu = std::abs(el.e1.x() * d.y() - el.e1.y() * d.x()) / L2;
  if (!(mu > 0)) return;
  el.foot = -el.e1.dot(d) / L2;
  el.mu = mu;
  el.v0 = std::asinh((0.0 - el.foot) / mu);
  el.v1 = std::asinh((1.0 - el.foot) / mu);
}

// Gauss-Legendre on [0, 1] with n nodes (exact to degree 2n - 1), used as a tensor rule on the
// (s, v) rectangles.
struct LineRule {
  std::vector<double> x, w;
  int degree = 0;
  std::size_t size() const { return x.size() * x.size(); }  // nodes of the tensor rule
};
// The rule of at least `degree` (1..config::max_triangle_rule_degree). Computed once per node
// count (an eigenproblem each): an evaluation at n = 50 costs less than solving them.
const LineRule& line_rule(int degree) {
  static const auto rules = [] {
    std::vector<LineRule> all(static_cast<std::size_t>(config::max_triangle_rule_degree / 2 + 2));
    for (std::size_t nodes = 1; nodes < all.size(); ++nodes) {
      gauss_jacobi_01(static_cast<int>(nodes), 0, all[nodes].x, all[nodes].w);
      all[nodes].degree = 2 * static_cast<int>(nodes) - 1;
    }
    return all;
  }();
  return rules[static_cast<std::size_t>((degree + 2) / 2)];
}

// What the adaptive path integrates over a cell (components, in this order):
//   moments (sum_sq, smooth phi): H, mass, first moment about `origin` (x, y)
//   general:                      the same, then for each t of T the gradient part (x, y)
//   separated (sum, max: f = sum_t c_t d_t on each piece, c_t constant): the general layout,
//                each element holding c_t |q - p_t| and its gradient part for its own site t
//                only (fanned from p_t: smooth in its coordinates), and mass and first moment
//                on the elements of one site of the piece
enum class Integrand { moments, general, separated };

struct Context {
  const OrderKDiagram& diagram;
  const Density& density;
  const CostFunction& cost;
  const EvaluateOptions& options;
  Quadrature method;
  Integrand integrand;
  int k;
  int m;                          // components of the integrand
  // Tensor rules of increasing degree; an element at level L keeps ladder[L] and estimates its
  // error by |ladder[L] - ladder[L-1]|. The last two are the options' low and high rules.
  std::vector<const LineRule*> ladder;
  const RasterGrid* raster;       // pixel pieces when set
  const RasterRowSums* row_sums;  // its prefix sums, when the density keeps them
  double uniform_phi;             // NaN unless phi is uniform
};

// One cell as the integrand sees it.
struct CellFrame {
  Points sites;  // p_t, t in T (T's order)
  Vec2 origin;   // the first moment is taken about it (accuracy)
};

struct Scratch {
  std::vector<double> d, df, lo;
};

// The result of one cell, in its slot.
struct CellResult {
  double H = 0, mass = 0;
  Vec2 first = Vec2::Zero();
  double err_H = 0, err_mass = 0;
  long evaluations = 0, elements = 0, pieces = 0;
  bool converged = true;
};

// Adds wp c |q - p_t| and wp c (p_t - q)/|p_t - q| to out (site t's terms).
inline void add_site_terms(const Vec2& p, std::size_t t, const Vec2& q, double wp, double c,
                           double* out) {
  const double d = (p - q).norm();
  out[0] += wp * c * d;
  if (!(d > 0)) return;  // q = p_t: the unit vector is taken as 0 (measure zero)
  const Vec2 g = (wp * c / d) * (p - q);
  out[4 + 2 * t] += g.x();
  out[5 + 2 * t] += g.y();
}

// Adds w * phi(q) * (the element's terms at q) to out[0..m): site-separated elements.
inline void accumulate_site(const Context& ctx, const CellFrame& frame, const Element& el,
                            const Vec2& q, double phi, double w, double* out, Scratch& s) {
  if (phi == 0) return;
  const double wp = w * phi;
  if (el.site >= 0)
    add_site_terms(frame.sites[static_cast<std::size_t>(el.site)], static_cast<std::size_t>(el.site), q,
                   wp, el.coef, out);
  if (el.riders != 0) {
    // The partials are constant on the piece; taken here rather than stored per element.
    const auto K = static_cast<std::size_t>(ctx.k);
    for (std::size_t t = 0; t < K; ++t) s.d[t] = (frame.sites[t] - q).norm();
    ctx.cost.value_and_gradient(std::span<const double>(s.d.data(), K), std::span<double>(s.df.data(), K));
    for (std::size_t t = 0; t < K && t < 64; ++t)
      if (el.riders >> t & 1) add_site_terms(frame.sites[t], t, q, wp, s.df[t], out);
  }
  if (el.moments) {
    const Vec2 r = q - frame.origin;
    out[1] += wp;
    out[2] += wp * r.x();
    out[3] += wp * r.y();
  }
}

// Adds w * phi(q) * integrand(q) to out[0..m).
inline void accumulate(const Context& ctx, const CellFrame& frame, const Vec2& q, double phi,
                       double w, double* out, Scratch& s) {
  if (phi == 0) return;
  const double wp = w * phi;
  const Vec2 r = q - frame.origin;
  const int k = ctx.k;
  if (ctx.integrand == Integrand::moments) {
    double h = 0;
    for (int t = 0; t < k; ++t) h += (q - frame.sites[t]).squaredNorm();
    out[0] += wp * 0.5 * h;
  } else {
    for (int t = 0; t < k; ++t) s.d[t] = (frame.sites[t] - q).norm();
    const double f = ctx.cost.value_and_gradient(std::span<const double>(s.d.data(), k),
                                                 std::span<double>(s.df.data(), k));
    out[0] += wp * f;
    for (int t = 0; t < k; ++t) {
      const double d = s.d[t];
      if (!(d > 0)) continue;  // q = p_t: the unit vector is taken as 0 (measure zero)
      const Vec2 g = (wp * s.df[t] / d) * (frame.sites[t] - q);
      out[4 + 2 * t] += g.x();
      out[5 + 2 * t] += g.y();
    }
  }
  out[1] += wp;
  out[2] += wp * r.x();
  out[3] += wp * r.y();
}

// out[0..m) = the tensor rule applied on the element.
void integrate_element(const Context& ctx, const CellFrame& frame, const LineRule& rule,
                       const Element& el, double* out, Scratch& s) {
  std::fill(out, out + ctx.m, 0.0);
  const bool constant = !std::isnan(el.phi);
  const double hs = el.s1 - el.s0, hv = el.v1 - el.v0;
  const std::size_t n = rule.x.size();
  std::array<double, kMaxLineNodes> vs, wv;
  for (std::size_t j = 0; j < n; ++j) {
    const double sigma = el.v0 + hv * rule.x[j];
    vs[j] = el.mu > 0 ? el.foot + el.mu * std::sinh(sigma) : sigma;
    wv[j] = el.mu > 0 ? rule.w[j] * el.mu * std::cosh(sigma) : rule.w[j];
  }
  for (std::size_t i = 0; i < n; ++i) {
    const double sv = el.s0 + hs * rule.x[i];
    const double wi = rule.w[i] * sv;
    for (std::size_t j = 0; j < n; ++j) {
      const double v = vs[j];
      const Vec2 q = el.a + sv * ((1.0 - v) * el.e1 + v * el.e2);
      const double phi = constant ? el.phi : ctx.density.value(q);
      if (ctx.integrand == Integrand::separated)
        accumulate_site(ctx, frame, el, q, phi, wi * wv[j], out, s);
      else
        accumulate(ctx, frame, q, phi, wi * wv[j], out, s);
    }
  }
  const double scale = el.jacobian * hs * hv;
  for (int i = 0; i < ctx.m; ++i) out[i] *= scale;
}

// Fans a convex piece from a site of T inside it (cone singularity at the collapsed vertex), or
// from its first corner.
void fan_piece(const Context& ctx, const CellFrame& frame, const Points& piece, double phi,
               std::vector<Element>& out) {
  Vec2 apex = piece[0];
  if (ctx.integrand == Integrand::general)
    for (const Vec2& p : frame.sites)
      if (convex_polygon_contains(piece, p)) {
        apex = p;
        break;
      }
  for (const Triangle& t : fan_triangulation(piece, apex)) {
    const Vec2 e1 = t[1] - t[0], e2 = t[2] - t[0];
    out.push_back({t[0], e1, e2, std::abs(e1.x() * e2.y() - e1.y() * e2.x()), 0, 1, 0, 1, phi, 1});
  }
}

// The cell's polygon rotated to start at its lexicographically smallest corner, so that the
// quadrature does not depend on where the diagram happened to start the outline.
std::size_t canonical_first(const Points& polygon) {
  const auto first = std::min_element(polygon.begin(), polygon.end(), [](const Vec2& a, const Vec2& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  return static_cast<std::size_t>(first - polygon.begin());
}
Points canonical_outline(const Points& polygon) {
  Points out(polygon);
  std::rotate(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(canonical_first(polygon)), out.end());
  return out;
}

// The convex parts a cell is integrated over: its polygon, or (a cell cut by the boundary of a
// region that is not convex) its triangles.
std::vector<Points> convex_parts(const OrderKCell& cell) {
  if (!cell.triangles.empty()) return cell.triangles;
  return {canonical_outline(cell.polygon)};
}

// Narrower than the rounding: integrated as one point (see the header).
bool one_point(const OrderKCell& cell) { return cell.triangles.empty() && cell.polygon.size() < 3; }

// Distance from p to the convex piece (0 inside).
double distance_to_piece(const Points& piece, const Vec2& p) {
  if (convex_polygon_contains(piece, p)) return 0.0;
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < piece.size(); ++i) {
    const Vec2 a = piece[i], e = piece[(i + 1) % piece.size()] - a;
    const double len2 = e.squaredNorm();
    const double u = len2 > 0 ? std::clamp((p - a).dot(e) / len2, 0.0, 1.0) : 0.0;
    d = std::min(d, (a + u * e - p).norm());
  }
  return d;
}

// Site-separated start elements of one piece on which f = sum_t c_t d_t (c_t constant). Each
// site with c_t != 0 near the piece (config::coverage_own_fan_max_distance) gets the piece's
// signed fan from p_t (`site_fan`) holding t's terms. The moments, and the terms of the far
// sites (riders), go on the fan of the first near site inside the piece, else of the first near
// site, else on a plain fan from the piece's first corner (as the one-fan path).
void separated_piece(const Context& ctx, const CellFrame& frame, const Points& piece, double phi,
                     Scratch& s, std::vector<Element>& out) {
  const auto K = static_cast<std::size_t>(ctx.k);
  Vec2 inside = Vec2::Zero();
  for (const Vec2& v : piece) inside += v;
  inside /= static_cast<double>(piece.size());
  for (std::size_t t = 0; t < K; ++t) s.d[t] = (frame.sites[t] - inside).norm();
  ctx.cost.value_and_gradient(std::span<const double>(s.d.data(), K), std::span<double>(s.df.data(), K));
  const double reach = config::coverage_own_fan_max_distance * bbox_diameter(piece);
  std::uint64_t riders = 0;  // bit t: site t rides (sites 64 and up always get their own fan)
  int carrier = -1;          // the site whose fan carries moments and riders
  for (std::size_t t = 0; t < K; ++t) {
    if (s.df[t] == 0) continue;
    const double dist = distance_to_piece(piece, frame.sites[t]);
    if (t < 64 && dist > reach) riders |= std::uint64_t{1} << t;
    else if (dist == 0 && carrier < 0) carrier = static_cast<int>(t);
  }
  const auto own = [&](std::size_t t) { return s.df[t] != 0 && !(t < 64 && (riders >> t & 1)); };
  for (std::size_t t = 0; t < K && carrier < 0; ++t)
    if (own(t)) carrier = static_cast<int>(t);
  if (carrier < 0)
    for (const Triangle& t : fan_triangulation(piece, piece[0])) {
      const Vec2 e1 = t[1] - t[0], e2 = t[2] - t[0];
      out.push_back({t[0], e1, e2, std::abs(e1.x() * e2.y() - e1.y() * e2.x()), 0, 1, 0, 1, phi, 1,
                     -1, 0, true, 0, 0, riders});
    }
  for (std::size_t t = 0; t < K; ++t) {
    if (!own(t)) continue;
    const bool carries = static_cast<int>(t) == carrier;
    for (const SignedTriangle& st : site_fan(piece, frame.sites[t])) {
      out.push_back({st.t[0], st.t[1] - st.t[0], st.t[2] - st.t[0], 2.0 * st.signed_area, 0, 1, 0, 1,
                     phi, 1, static_cast<int>(t), s.df[t], carries, 0, 0, carries ? riders : 0});
      sinh_map(out.back());
    }
  }
}

// The start elements of a site-separated cell: its convex parts, cut along the bisectors of its
// sites where the partials change there (max).
long separated_start(const Context& ctx, const OrderKCell& cell, const CellFrame& frame, Scratch& s,
                     std::vector<Element>& out) {
  long count = 0;
  for (const Points& part : convex_parts(cell)) {
    if (ctx.cost.linear_form() == CostFunction::LinearForm::between_bisectors) {
      for (const Points& p : detail::cut_by_bisectors(part, frame.sites)) {
        ++count;
        separated_piece(ctx, frame, p, ctx.uniform_phi, s, out);
      }
    } else {
      ++count;
      separated_piece(ctx, frame, part, ctx.uniform_phi, s, out);
    }
  }
  return count;
}

// The start triangles of a cell: bisector cuts (general integrand), pixel pieces (raster), fans.
long start_triangles(const Context& ctx, const OrderKCell& cell, const CellFrame& frame,
                     std::vector<Element>& out) {
  std::vector<Points> pieces;
  for (const Points& part : convex_parts(cell)) {
    if (ctx.integrand == Integrand::general) {
      for (Points& p : detail::cut_by_bisectors(part, frame.sites)) pieces.push_back(std::move(p));
    } else {
      pieces.push_back(part);
    }
  }
  long count = 0;
  for (const Points& piece : pieces) {
    if (ctx.raster) {
      for_each_raster_piece(*ctx.raster, piece, [&](int row, int col, const Points& pixel_piece) {
        const double phi = ctx.raster->at(row, col);
        if (phi == 0) return;
        ++count;
        fan_piece(ctx, frame, pixel_piece, phi, out);
      });
    } else {
      ++count;
      fan_piece(ctx, frame, piece, ctx.uniform_phi, out);
    }
  }
  return count;
}

// Work of an adaptive cell between the two passes (its pilot sums are in a flat array beside,
// so that the serial pass over them reads contiguous memory). Pass 2 releases it: freeing
// 10^4-10^5 cells' vectors after the passes was a serial tail.
struct CellWork {
  std::vector<Element> tris;
  std::vector<double> high;   // #tris * m: the high rule on each start element
  long pieces = 0;
};

// Buffers of one cell's integration, kept per thread so that the hot loops do not allocate (with
// two threads, per-cell vectors made malloc a shared bottleneck). Only their capacity outlives a
// cell: what a cell computes never depends on which buffers it got.
struct CellBuffers {
  CellFrame frame;
  Scratch scratch;
  std::vector<Element> tris;
  std::vector<double> high, errs, keys, value, err, scale;
  std::vector<char> alive;
  std::vector<std::pair<double, std::size_t>> heap;
  bool in_use = false;
};

// This thread's buffers, or fresh ones if they are taken (a density or cost calling into oneTBB
// could make the thread run another cell in the middle of one).
class BorrowedBuffers {
 public:
  BorrowedBuffers() {
    thread_local CellBuffers mine;
    if (!mine.in_use) {
      b_ = &mine;
    } else {
      own_ = std::make_unique<CellBuffers>();
      b_ = own_.get();
    }
    b_->in_use = true;
  }
  ~BorrowedBuffers() { b_->in_use = false; }
  BorrowedBuffers(const BorrowedBuffers&) = delete;
  BorrowedBuffers& operator=(const BorrowedBuffers&) = delete;
  CellBuffers& operator*() const { return *b_; }

 private:
  std::unique_ptr<CellBuffers> own_;
  CellBuffers* b_ = nullptr;
};

void make_frame(const Context& ctx, const OrderKCell& cell, CellBuffers& b) {
  b.frame.sites.clear();
  for (int i : cell.sites) b.frame.sites.push_back(ctx.diagram.sites()[static_cast<std::size_t>(i)]);
  b.frame.origin = cell.centroid;
  b.scratch.d.resize(static_cast<std::size_t>(ctx.k));
  b.scratch.df.resize(static_cast<std::size_t>(ctx.k));
  b.scratch.lo.resize(static_cast<std::size_t>(ctx.m));
}

// Pass 1: triangles and the high rule on each; pilot[0..m) = their sum.
void prepare_cell(const Context& ctx, const OrderKCell& cell, CellWork& work, double* pilot) {
  const BorrowedBuffers borrowed;
  CellBuffers& b = *borrowed;
  make_frame(ctx, cell, b);
  std::fill(pilot, pilot + ctx.m, 0.0);
  if (one_point(cell)) return;  // see integrate_cell
  // Fanned into the thread's buffer, then copied once at its final size (no growth per cell).
  b.tris.clear();
  work.pieces = ctx.integrand == Integrand::separated
                    ? separated_start(ctx, cell, b.frame, b.scratch, b.tris)
                    : start_triangles(ctx, cell, b.frame, b.tris);
  work.tris.assign(b.tris.begin(), b.tris.end());
  work.high.resize(work.tris.size() * static_cast<std::size_t>(ctx.m));
  for (std::size_t i = 0; i < work.tris.size(); ++i) {
    double* v = &work.high[i * static_cast<std::size_t>(ctx.m)];
    integrate_element(ctx, b.frame, *ctx.ladder[1], work.tris[i], v, b.scratch);
    for (int j = 0; j < ctx.m; ++j) pilot[j] += v[j];
  }
}

// Sums over all cells of |pilot| per quantity: the global magnitudes behind the floors.
struct Magnitudes {
  double H = 0, mass = 0, gradient = 0;
};

double cell_diameter(const OrderKCell& cell) {
  if (cell.triangles.empty()) return bbox_diameter(cell.polygon);
  Points corners;
  for (const Points& t : cell.triangles) corners.insert(corners.end(), t.begin(), t.end());
  return bbox_diameter(corners);
}

// The scales s_q of a cell's quantities (see the header), from its pilot sums P[0..m).
void cell_scales(const Context& ctx, const OrderKCell& cell, const double* P, const Magnitudes& mag,
                 std::vector<double>& scale) {
  const auto M = static_cast<std::size_t>(ctx.m);
  const double share = cell.area / ctx.diagram.domain().area();
  const double L = std::max(cell_diameter(cell), kTiny);
  scale.assign(M, 0.0);
  scale[0] = std::max({std::abs(P[0]), mag.H * share, kTiny});
  scale[1] = std::max({std::abs(P[1]), mag.mass * share, kTiny});
  scale[2] = scale[3] = std::max({std::abs(P[2]), std::abs(P[3]), scale[1] * L});
  if (ctx.integrand != Integrand::moments) {
    double g = 0;
    for (std::size_t j = 4; j < M; ++j) g = std::max(g, std::abs(P[j]));
    g = std::max({g, scale[0] / L, mag.gradient * share, kTiny});
    for (std::size_t j = 4; j < M; ++j) scale[j] = g;
  }
}

// Global adaptive refinement of one cell in h and p: `b.tris` and `b.high` hold the start
// elements (level 1) and their kept sums. While the summed scaled estimate exceeds rel_tol, the
// element of largest estimate is raised to the next rule of the ladder (its kept sum becomes
// the new estimate's lower rule, so a raise costs only the new rule) or, at the top, split in
// four in (s, v), the children at the top level. Cheap smooth elements (far pixels, wedges away
// from any kink) stop at a low rule; only where the integrand is sharp are the costly rules and
// splits spent. value/err[0..m) = the sums over the final elements.
void refine_cell(const Context& ctx, const CellFrame& frame, CellBuffers& b, CellResult& res) {
  Scratch& s = b.scratch;
  const auto M = static_cast<std::size_t>(ctx.m);
  const int top = static_cast<int>(ctx.ladder.size()) - 1;
  std::vector<Element>& tris = b.tris;
  std::vector<double>& high = b.high;
  std::vector<double>& errs = b.errs;
  std::vector<double>& keys = b.keys;
  std::vector<char>& alive = b.alive;
  const std::vector<double>& scale = b.scale;
  errs.assign(high.size(), 0.0);
  keys.assign(tris.size(), 0.0);
  alive.assign(tris.size(), 1);
  // Estimate and key of element i from its kept sums (in place) and its lower rule's (s.lo).
  auto set_key = [&](std::size_t i) {
    double key = 0;
    for (std::size_t j = 0; j < M; ++j) {
      const double e = std::abs(high[i * M + j] - s.lo[j]);
      errs[i * M + j] = e;
      key = std::max(key, e / scale[j]);
    }
    keys[i] = key;
  };
  // Both rules of element i's level.
  auto assess = [&](std::size_t i) {
    const int L = tris[i].level;
    integrate_element(ctx, frame, *ctx.ladder[static_cast<std::size_t>(L) - 1], tris[i], s.lo.data(), s);
    set_key(i);
    res.evaluations += static_cast<long>(ctx.ladder[static_cast<std::size_t>(L) - 1]->size());
  };
  // Element i one rule up: the kept sums become the estimate's lower rule.
  auto raise = [&](std::size_t i) {
    const int L = ++tris[i].level;
    std::copy(&high[i * M], &high[i * M] + M, s.lo.begin());
    integrate_element(ctx, frame, *ctx.ladder[static_cast<std::size_t>(L)], tris[i], &high[i * M], s);
    set_key(i);
    res.evaluations += static_cast<long>(ctx.ladder[static_cast<std::size_t>(L)]->size());
  };
  using Entry = std::pair<double, std::size_t>;
  // A max-heap on the key; equal keys: the older element first (deterministic).
  auto less = [](const Entry& x, const Entry& y) {
    return x.first < y.first || (x.first == y.first && x.second > y.second);
  };
  std::vector<Entry>& heap = b.heap;
  heap.clear();
  auto push = [&](std::size_t i) {
    heap.emplace_back(keys[i], i);
    std::push_heap(heap.begin(), heap.end(), less);
  };
  double total = 0;
  for (std::size_t i = 0; i < tris.size(); ++i) {
    assess(i);
    res.evaluations += static_cast<long>(ctx.ladder[1]->size());  // pass 1's kept sums
    total += keys[i];
    push(i);
  }
  auto exact_total = [&] {
    double t = 0;
    for (std::size_t i = 0; i < tris.size(); ++i)
      if (alive[i]) t += keys[i];
    return t;
  };
  const double target = ctx.options.rel_tol;
  long live = static_cast<long>(tris.size());
  while (!heap.empty()) {
    if (!(total > target)) {
      total = exact_total();  // running sums drift; decide on the exact one
      if (!(total > target)) break;
    }
    const std::size_t i = heap.front().second;
    if (tris[i].level < top) {
      std::pop_heap(heap.begin(), heap.end(), less);
      heap.pop_back();
      total -= keys[i];
      raise(i);
      total += keys[i];
      push(i);
      continue;
    }
    if (live + 3 > ctx.options.max_elements_per_cell) break;
    std::pop_heap(heap.begin(), heap.end(), less);
    heap.pop_back();
    alive[i] = 0;
    total -= keys[i];
    const Element t = tris[i];
    const double sm = 0.5 * (t.s0 + t.s1), vm = 0.5 * (t.v0 + t.v1);
    const auto part = [&](double s0, double s1, double v0, double v1) {
      Element child = t;
      child.s0 = s0, child.s1 = s1, child.v0 = v0, child.v1 = v1, child.level = top;
      return child;
    };
    for (const Element& child : {part(t.s0, sm, t.v0, vm), part(t.s0, sm, vm, t.v1),
                                 part(sm, t.s1, t.v0, vm), part(sm, t.s1, vm, t.v1)}) {
      const std::size_t c = tris.size();
      tris.push_back(child);
      high.resize(high.size() + M);
      errs.resize(errs.size() + M);
      keys.push_back(0);
      alive.push_back(1);
      integrate_element(ctx, frame, *ctx.ladder[static_cast<std::size_t>(top)], child, &high[c * M], s);
      res.evaluations += static_cast<long>(ctx.ladder[static_cast<std::size_t>(top)]->size());
      assess(c);
      total += keys[c];
      push(c);
    }
    live += 3;
    total = std::max(total, 0.0);
  }
  res.converged = !(exact_total() > target);
  res.elements = live;

  std::fill(b.value.begin(), b.value.end(), 0.0);
  std::fill(b.err.begin(), b.err.end(), 0.0);
  for (std::size_t i = 0; i < tris.size(); ++i) {
    if (!alive[i]) continue;
    for (std::size_t j = 0; j < M; ++j) {
      b.value[j] += high[i * M + j];
      b.err[j] += errs[i * M + j];
    }
  }
}

// Pass 2: adaptive refinement of one cell (see the header for the scales), from `work`
// (pass 1's start elements and kept sums, released here) and its pilot sums P[0..m).
// gradient[t] and gradient_error[t] (per coordinate), t in T, are the cell's parts of dH/dp_t.
void integrate_cell(const Context& ctx, const OrderKCell& cell, CellWork& work, const double* P,
                    const Magnitudes& mag, CellResult& res, Vec2* gradient, Vec2* gradient_error) {
  const BorrowedBuffers borrowed;
  CellBuffers& b = *borrowed;
  make_frame(ctx, cell, b);
  const CellFrame& frame = b.frame;
  const int m = ctx.m, k = ctx.k;
  const auto M = static_cast<std::size_t>(m);
  std::vector<double>& value = b.value;
  std::vector<double>& err = b.err;
  value.assign(M, 0.0);
  err.assign(M, 0.0);

  if (one_point(cell)) {
    // Narrower than the rounding: one point, the exact area at the exact centroid.
    accumulate(ctx, frame, cell.centroid, ctx.density.value(cell.centroid), cell.area,
               value.data(), b.scratch);
    res.evaluations = 1;
  } else {
    cell_scales(ctx, cell, P, mag, b.scale);
    b.tris.assign(work.tris.begin(), work.tris.end());
    b.high.assign(work.high.begin(), work.high.end());
    res.pieces = work.pieces;
    work = CellWork{};  // the last reader: freed here, in parallel
    refine_cell(ctx, frame, b, res);
  }

  res.H = value[0];
  res.mass = value[1];
  const Vec2 first_about_origin(value[2], value[3]);
  res.first = first_about_origin + res.mass * frame.origin;
  res.err_H = err[0];
  res.err_mass = err[1];
  const double err_first = std::max(err[2], err[3]);
  for (int t = 0; t < k; ++t) {
    Vec2& g = gradient[t];
    Vec2& ge = gradient_error[t];
    if (ctx.integrand != Integrand::moments) {
      g = Vec2(value[4 + 2 * t], value[5 + 2 * t]);
      ge = Vec2(err[4 + 2 * t], err[5 + 2 * t]);
    } else {
      // sum_sq: integral of (p_t - q) phi = M (p_t - origin) - first about origin.
      const Vec2 rel = frame.sites[t] - frame.origin;
      g = res.mass * rel - first_about_origin;
      ge = (res.err_mass * rel.cwiseAbs()).array() + err_first;
    }
  }
}

// Moments about o of phi over one convex polygon (pixel pieces for a raster), started at its
// corner `first`; `pieces` counts what was integrated.
PolygonMoments closed_form_moments(const Context& ctx, const Points& polygon, std::size_t first, const Vec2& o,
                                   long& pieces) {
  PolygonMoments mom;
  if (ctx.raster && ctx.row_sums) {
    long count = 0;
    mom = raster_moments_about(*ctx.raster, *ctx.row_sums, canonical_outline(polygon), o, &count);
    pieces += count;
  } else if (ctx.raster) {
    for_each_raster_piece(*ctx.raster, canonical_outline(polygon), [&](int row, int col, const Points& piece) {
      const double phi = ctx.raster->at(row, col);
      if (phi == 0) return;
      mom += polygon_moments(piece, 0, o).scaled(phi);
      ++pieces;
    });
  } else {
    mom = polygon_moments(polygon, first, o).scaled(ctx.uniform_phi);
    ++pieces;
  }
  return mom;
}

// Closed forms: moments of the cell about its centroid (polygon or pixel pieces), then
// H = 1/2 sum_t integral |q - p_t|^2 phi, gradient_t = M (p_t - o) - first about o.
// gradient[t], t in T: the cell's part of dH/dp_t (exact: no error estimate).
void closed_form_cell(const Context& ctx, const OrderKCell& cell, CellResult& res,
                      Vec2* gradient) {
  const Vec2 o = cell.centroid;
  PolygonMoments mom;
  if (one_point(cell)) {
    const double phi = ctx.density.value(o);
    mom.area = phi * cell.area;  // a point mass at the centroid
  } else if (!cell.triangles.empty()) {
    for (const Points& t : cell.triangles) mom += closed_form_moments(ctx, t, 0, o, res.pieces);
  } else {
    mom = closed_form_moments(ctx, cell.polygon, canonical_first(cell.polygon), o, res.pieces);
  }
  double H = 0;
  for (int t = 0; t < ctx.k; ++t) {
    const Vec2 rel = ctx.diagram.sites()[static_cast<std::size_t>(cell.sites[t])] - o;
    H += mom.polar_about(rel);
    gradient[t] = mom.area * rel - mom.first;
  }
  res.H = 0.5 * H;
  res.mass = mom.area;
  res.first = mom.first + mom.area * o;
}

// Exact distance integrals (sum, max; uniform or raster phi): on each piece where the partials
// c_t = df/dd_t are constant (the cell for sum, its bisector pieces for max) and phi is constant
// (the piece, or its pixel pieces), H += phi sum_t c_t integral |q - p_t| and the cell's part of
// dH/dp_t += phi c_t integral (p_t - q)/|p_t - q|; moments as closed_form_cell.
void distance_form_cell(const Context& ctx, const OrderKCell& cell, CellResult& res,
                        Vec2* gradient) {
  const Vec2 o = cell.centroid;
  const auto K = static_cast<std::size_t>(ctx.k);
  Points sites;
  for (int i : cell.sites) sites.push_back(ctx.diagram.sites()[static_cast<std::size_t>(i)]);
  std::vector<double> d(K), c(K);
  // c = df/dd at q; returns f.
  const auto partials_at = [&](const Vec2& q) {
    for (std::size_t t = 0; t < K; ++t) d[t] = (sites[t] - q).norm();
    return ctx.cost.value_and_gradient(std::span<const double>(d), std::span<double>(c));
  };
  for (std::size_t t = 0; t < K; ++t) gradient[t] = Vec2::Zero();
  PolygonMoments mom;
  double H = 0;
  if (one_point(cell)) {
    // A point mass at the centroid (as closed_form_cell and the adaptive path).
    const double w = ctx.density.value(o) * cell.area;
    mom.area = w;
    H = w * partials_at(o);
    for (std::size_t t = 0; t < K; ++t)
      if (d[t] > 0) gradient[t] = (w * c[t] / d[t]) * (sites[t] - o);
  } else {
    const auto add = [&](const Points& piece, double phi) {
      if (phi == 0) return;
      ++res.pieces;
      mom += polygon_moments(piece, 0, o).scaled(phi);
      for (std::size_t t = 0; t < K; ++t) {
        if (c[t] == 0) continue;
        const DistanceMoments D = distance_moments(piece, sites[t]);
        H += phi * c[t] * D.distance;
        gradient[t] += (phi * c[t]) * D.towards;
      }
    };
    // The cell's convex parts (its polygon, or its triangles when Q's boundary cuts it), each
    // cut by the bisectors where the partials change (max).
    std::vector<Points> pieces;
    const bool row_sums = ctx.raster && ctx.row_sums;  // moments per part, distances per piece
    for (Points& part : convex_parts(cell)) {
      if (row_sums)
        mom += raster_moments_about(*ctx.raster, *ctx.row_sums, canonical_outline(part), o, &res.pieces);
      if (ctx.cost.linear_form() != CostFunction::LinearForm::between_bisectors) {
        pieces.push_back(std::move(part));
        continue;
      }
      std::vector<Points> cut = detail::cut_by_bisectors(part, sites);
      pieces.insert(pieces.end(), std::make_move_iterator(cut.begin()), std::make_move_iterator(cut.end()));
    }
    std::vector<DistanceMoments> D(K);
    Points active;  // the sites with c_t != 0 on the piece
    for (const Points& piece : pieces) {
      Vec2 inside = Vec2::Zero();
      for (const Vec2& v : piece) inside += v;
      partials_at(inside / static_cast<double>(piece.size()));  // constant on the piece
      if (row_sums) {
        // Whole pixels from the prefix sums (above), distances from the grid's segments (no
        // clipping per pixel): the same integrals as pixel by pixel, up to rounding.
        active.clear();
        for (std::size_t t = 0; t < K; ++t)
          if (c[t] != 0) active.push_back(sites[t]);
        raster_distance_moments(*ctx.raster, piece, active, std::span(D).first(active.size()));
        for (std::size_t t = 0, a = 0; t < K; ++t) {
          if (c[t] == 0) continue;
          H += c[t] * D[a].distance;
          gradient[t] += c[t] * D[a++].towards;
        }
      } else if (ctx.raster) {
        for_each_raster_piece(*ctx.raster, piece, [&](int row, int col, const Points& pixel_piece) {
          add(pixel_piece, ctx.raster->at(row, col));
        });
      } else {
        add(piece, ctx.uniform_phi);
      }
    }
  }
  res.H = H;
  res.mass = mom.area;
  res.first = mom.first + mom.area * o;
}

// Runs body(i) for i in [0, n) in the current task arena: in parallel, runs of at most
// config::coverage_adaptive_cells_per_task members, each a task of its own (simple_partitioner),
// taken by whichever thread is free, so that cells of very different cost leave no thread
// waiting behind another's long block; or in order on this thread. Each i writes only its own
// slots, so the result does not depend on the split.
template <class Body>
void for_each_run(std::size_t n, bool parallel, const Body& body) {
  if (!parallel || n < 2) {
    for (std::size_t i = 0; i < n; ++i) body(i);
    return;
  }
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, n, config::coverage_adaptive_cells_per_task),
      [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t i = r.begin(); i != r.end(); ++i) body(i);
      },
      tbb::simple_partitioner());
}

// The sums over cells and the maxima over agents are taken in fixed chunks of
// config::coverage_reduction_chunk consecutive members, [j C, (j+1) C): each chunk in member
// order, then the chunks in chunk order. The chunks depend on the count only, never on the
// threads, so the results are bitwise identical for any number of them, and no serial pass over
// all the cells is left after the parallel ones.
constexpr std::size_t kChunk = config::coverage_reduction_chunk;
std::size_t chunk_count(std::size_t n) { return (n + kChunk - 1) / kChunk; }

// Runs body(begin, end, j) for every chunk j of [0, n), in parallel (one chunk per task at least)
// or in order on this thread.
template <class Body>
void for_each_chunk(std::size_t n, bool parallel, const Body& body) {
  const std::size_t chunks = chunk_count(n);
  auto run = [&](std::size_t j) { body(j * kChunk, std::min(n, (j + 1) * kChunk), j); };
  if (!parallel || chunks < 2) {
    for (std::size_t j = 0; j < chunks; ++j) run(j);
    return;
  }
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, chunks, 1),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t j = r.begin(); j != r.end(); ++j) run(j);
                    });
}

// Sums over a run of cells (in cell order).
struct CellTotals {
  double H = 0, err_H = 0;
  long evaluations = 0, elements = 0, pieces = 0;
  int unconverged_cells = 0;
  void add(const CellResult& r) {
    H += r.H;
    err_H += r.err_H;
    evaluations += r.evaluations;
    elements += r.elements;
    pieces += r.pieces;
    unconverged_cells += r.converged ? 0 : 1;
  }
  void add(const CellTotals& o) {
    H += o.H;
    err_H += o.err_H;
    evaluations += o.evaluations;
    elements += o.elements;
    pieces += o.pieces;
    unconverged_cells += o.unconverged_cells;
  }
};

// Largest error estimates over a run of agents.
struct AgentMaxima {
  double mass_W = 0, gradient = 0;
};

using hovcov::detail::with_threads;  // src/coverage/with_threads.hpp

void validate(const OrderKDiagram& diagram, const CostFunction& cost, const EvaluateOptions& o) {
  cost.check_order(diagram.order());
  if (!(o.rel_tol >= 0))
    throw InvalidInput("coverage::evaluate: rel_tol = " + std::to_string(o.rel_tol) +
                       " must be >= 0");
  if (o.threads < 0)
    throw InvalidInput("coverage::evaluate: threads = " + std::to_string(o.threads) +
                       " must be >= 0 (0: oneTBB's default)");
  if (o.max_elements_per_cell < 1)
    throw InvalidInput("coverage::evaluate: max_elements_per_cell = " +
                       std::to_string(o.max_elements_per_cell) + " must be >= 1");
  const int max_degree = config::max_triangle_rule_degree;
  if (o.start_degree < 1 || o.start_degree > max_degree)
    throw InvalidInput("coverage::evaluate: start_degree " + std::to_string(o.start_degree) +
                       " is out of range 1.." + std::to_string(max_degree));
  if (o.low_degree < 1 || o.low_degree > max_degree || o.high_degree < 1 ||
      o.high_degree > max_degree ||
      line_rule(o.high_degree).degree <= line_rule(o.low_degree).degree)
    throw InvalidInput("coverage::evaluate: high_degree " + std::to_string(o.high_degree) +
                       " must give a rule of higher degree than low_degree " +
                       std::to_string(o.low_degree) + " (degrees 1.." +
                       std::to_string(max_degree) + ")");
}

// The tensor rules of the refinement, cheapest first: Gauss-Legendre with n nodes per
// coordinate from start_degree's up to low_degree's, each about 2/3 of the next one's nodes, and
// high_degree's on top (5, 8, 11 nodes by default). start_degree >= low_degree
// leaves the options' pair alone.
std::vector<const LineRule*> rule_ladder(const EvaluateOptions& o) {
  const auto nodes = [](int degree) { return static_cast<std::size_t>((degree + 2) / 2); };
  std::vector<const LineRule*> down{&line_rule(o.high_degree), &line_rule(o.low_degree)};
  const std::size_t bottom = nodes(o.start_degree);
  for (std::size_t n = nodes(o.low_degree); n > bottom;) {
    n = std::max(bottom, std::min(n - 1, 2 * n / 3));
    down.push_back(&line_rule(2 * static_cast<int>(n) - 1));
  }
  return {down.rbegin(), down.rend()};
}

}  // namespace

const char* to_string(Quadrature method) {
  switch (method) {
    case Quadrature::polygon_moments: return "polygon_moments";
    case Quadrature::raster_moments: return "raster_moments";
    case Quadrature::distance_moments: return "distance_moments";
    case Quadrature::adaptive: return "adaptive";
  }
  return "adaptive";
}

namespace {

// What the adaptive path integrates. Linear-form costs reach it under smooth densities only
// (mixtures, callbacks; the rest are closed forms): their terms are integrated site by site,
// each fanned from its site. closed_forms = false keeps the general integrand (the path the
// tests compare with).
Integrand adaptive_integrand(const CostFunction& cost, const EvaluateOptions& options, bool raster) {
  if (cost.is_sum_sq()) return Integrand::moments;
  if (options.closed_forms && !raster && cost.linear_form() != CostFunction::LinearForm::none)
    return Integrand::separated;
  return Integrand::general;
}

// W_i without mass: its area-weighted geometric centroid, or the agent itself.
Vec2 geometric_centroid_W(const OrderKDiagram& diagram, int agent) {
  Vec2 geometric_W = Vec2::Zero();
  double area_W = 0.0;
  for (int c : diagram.cells_of(agent)) {
    const OrderKCell& cell = diagram.cells()[static_cast<std::size_t>(c)];
    area_W += cell.area;
    geometric_W += cell.area * cell.centroid;
  }
  return area_W > 0 ? Vec2(geometric_W / area_W) : diagram.sites()[static_cast<std::size_t>(agent)];
}

// The pilots' magnitudes (M per cell), serially in cell order: ~10^-5 of the instructions.
Magnitudes magnitudes(const std::vector<double>& pilots, std::size_t nc, std::size_t M) {
  Magnitudes mag;
  for (std::size_t c = 0; c < nc; ++c) {
    const double* P = &pilots[c * M];
    mag.H += std::abs(P[0]);
    mag.mass += std::abs(P[1]);
    double g = 0;
    for (std::size_t j = 4; j < M; ++j) g = std::max(g, std::abs(P[j]));
    mag.gradient += g;
  }
  return mag;
}

}  // namespace

Evaluation evaluate(const OrderKDiagram& diagram, const Density& density, const CostFunction& cost,
                    const EvaluateOptions& options) {
  validate(diagram, cost, options);
  const int n = diagram.num_sites(), k = diagram.order();
  const auto& cells = diagram.cells();
  const std::size_t nc = cells.size();

  const bool uniform = density.is_uniform();
  const RasterGrid* raster = uniform ? nullptr : density.raster_grid();
  Quadrature method = Quadrature::adaptive;
  if (options.closed_forms && cost.is_sum_sq() && uniform) method = Quadrature::polygon_moments;
  if (options.closed_forms && cost.is_sum_sq() && raster) method = Quadrature::raster_moments;
  if (options.closed_forms && cost.linear_form() != CostFunction::LinearForm::none &&
      (uniform || raster))
    method = Quadrature::distance_moments;
  const bool adaptive = method == Quadrature::adaptive;
  const Integrand integrand = adaptive_integrand(cost, options, raster != nullptr);
  const Context ctx{diagram,
                    density,
                    cost,
                    options,
                    method,
                    integrand,
                    k,
                    integrand == Integrand::moments ? 4 : 4 + 2 * k,
                    rule_ladder(options),
                    raster,
                    raster ? density.raster_row_sums() : nullptr,
                    uniform ? density.value(diagram.region().centroid()) : kNaN};

  const bool parallel = options.threads != 1;
  // Closed-form cells are cheap: small diagrams stay on the calling thread (same results).
  const auto parallel_over = [&](std::size_t count) {
    return parallel && count >= config::coverage_parallel_min_closed_form_cells;
  };
  const auto nn = static_cast<std::size_t>(n), K = static_cast<std::size_t>(k);
  Evaluation ev;
  // Every entry of these is written by the parallel passes below. resize leaves Points' Vec2
  // entries uninitialised (only the double vectors are zeroed, ~0.5 MB at n = 10^4), so no
  // serial pass over megabytes comes before them.
  ev.cell_H.resize(nc);
  ev.cell_mass.resize(nc);
  ev.cell_mass_centroid.resize(nc);
  ev.gradient.resize(nn);
  ev.mass_W.resize(nn);
  ev.centroid_W.resize(nn);
  Points first(nc);                                   // per cell: first moment (absolute)
  Points grad(nc * K);                                // per cell and t of T: dH/dp_t part
  Points grad_err(adaptive ? nc * K : 0);             // its error estimate (adaptive only)
  std::vector<double> mass_err(adaptive ? nc : 0);    // per cell: mass error (adaptive only)
  std::vector<CellTotals> cell_totals(chunk_count(nc));
  std::vector<AgentMaxima> agent_maxima(chunk_count(nn));

  // A cell's own outputs, and its terms of its chunk's sums (added in cell order).
  const auto finish_cell = [&](std::size_t c, const CellResult& r, CellTotals& totals) {
    ev.cell_H[c] = r.H;
    ev.cell_mass[c] = r.mass;
    ev.cell_mass_centroid[c] = r.mass > 0 ? Vec2(r.first / r.mass) : cells[c].centroid;
    first[c] = r.first;
    if (adaptive) mass_err[c] = r.err_mass;
    totals.add(r);
  };

  with_threads(options.threads, [&] {
    if (!adaptive) {
      // One pass: each chunk integrates its cells and sums them.
      for_each_chunk(nc, parallel_over(nc), [&](std::size_t begin, std::size_t end, std::size_t j) {
        CellTotals totals;
        for (std::size_t c = begin; c < end; ++c) {
          CellResult r;
          if (ctx.method == Quadrature::distance_moments)
            distance_form_cell(ctx, cells[c], r, &grad[c * K]);
          else
            closed_form_cell(ctx, cells[c], r, &grad[c * K]);
          finish_cell(c, r, totals);
        }
        cell_totals[j] = totals;
      });
    } else {
      // Adaptive cells vary ~100x in cost: small runs of cells handed out on demand, then the
      // chunked sums.
      const auto M = static_cast<std::size_t>(ctx.m);
      std::vector<CellWork> work(nc);
      std::vector<double> pilots(nc * M);
      std::vector<CellResult> slots(nc);
      for_each_run(nc, parallel, [&](std::size_t c) {
        prepare_cell(ctx, cells[c], work[c], &pilots[c * M]);
      });
      const Magnitudes mag = magnitudes(pilots, nc, M);
      for_each_run(nc, parallel, [&](std::size_t c) {
        integrate_cell(ctx, cells[c], work[c], &pilots[c * M], mag, slots[c], &grad[c * K],
                       &grad_err[c * K]);
      });
      for_each_chunk(nc, parallel_over(nc), [&](std::size_t begin, std::size_t end, std::size_t j) {
        CellTotals totals;
        for (std::size_t c = begin; c < end; ++c) finish_cell(c, slots[c], totals);
        cell_totals[j] = totals;
      });
    }

    // Per agent i: the cells of P_i in ascending cell order (cells_of is ascending), the same
    // sums as a serial pass over the cells.
    for_each_chunk(nn, parallel_over(nn), [&](std::size_t begin, std::size_t end, std::size_t j) {
      AgentMaxima maxima;
      for (std::size_t i = begin; i < end; ++i) {
        const auto& mine = diagram.cells_of(static_cast<int>(i));
        Vec2 gradient = Vec2::Zero(), gradient_err = Vec2::Zero(), first_W = Vec2::Zero();
        double mass_W = 0.0, mass_W_err = 0.0;
        for (int c : mine) {
          const auto cu = static_cast<std::size_t>(c);
          const std::vector<int>& T = cells[cu].sites;
          const auto t = static_cast<std::size_t>(
              std::find(T.begin(), T.end(), static_cast<int>(i)) - T.begin());
          gradient += grad[cu * K + t];
          mass_W += ev.cell_mass[cu];
          first_W += first[cu];
          if (adaptive) {
            gradient_err += grad_err[cu * K + t];
            mass_W_err += mass_err[cu];
          }
        }
        ev.gradient[i] = gradient;
        ev.mass_W[i] = mass_W;
        ev.centroid_W[i] = mass_W > 0 ? Vec2(first_W / mass_W) : geometric_centroid_W(diagram, static_cast<int>(i));
        maxima.mass_W = std::max(maxima.mass_W, mass_W_err);
        maxima.gradient = std::max(maxima.gradient, gradient_err.maxCoeff());
      }
      agent_maxima[j] = maxima;
    });
  });

  // The chunks' sums in chunk order (a few hundred adds).
  CellTotals all;
  for (const CellTotals& t : cell_totals) all.add(t);
  ev.H = all.H;
  ev.error.H = all.err_H;
  ev.stats.method = method;
  ev.stats.evaluations = all.evaluations;
  ev.stats.elements = all.elements;
  ev.stats.pieces = all.pieces;
  ev.stats.unconverged_cells = all.unconverged_cells;
  for (const AgentMaxima& m : agent_maxima) {
    ev.error.mass_W = std::max(ev.error.mass_W, m.mass_W);
    ev.error.gradient = std::max(ev.error.gradient, m.gradient);
  }
  return ev;
}

}  // namespace hovcov::coverage
