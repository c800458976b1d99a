// SPDX-License-Identifier: GPL-3.0-or-later
// OSMesa rasterisation of a Scene.
//
// Driver and determinism. Debian's libOSMesa is Mesa's gallium front end with a choice of
// software drivers: llvmpipe (JIT-compiled, fast) and softpipe (interpreted, ~15x slower here).
// They rasterise edges slightly differently, so the driver is pinned: GALLIUM_DRIVER=llvmpipe
// (set, overriding the environment, just before the first context is created, which is when
// Mesa reads it, once per process). llvmpipe bins primitives into 64x64 tiles and gives each
// tile to one thread, which draws the tile's primitives in order, so its pixels do not depend on
// the number of rasterising threads: tests/unit/render/threads_test.cpp renders a 10^4-cell
// partition, a shaded one, trajectories and a cost plot in processes with LP_NUM_THREADS = 0, 1
// and 2 and finds the same bytes. LP_NUM_THREADS is therefore left to the environment (a user's
// value wins); unset, llvmpipe starts one rasteriser per core. On two cores that halves the
// rasterisation, about two thirds of a 10^4-cell picture's instructions (callgrind: the calling
// thread's share of render + encode falls from 387M to 178M instructions, the two rasterisers
// take 103M each).
//
// After OpenGL the painted fills and the rounds (discs, rings) are painted into the canvas and the
// canvas box-filtered down, in parallel over blocks of rows (oneTBB), which gives the same bytes
// for any thread count.
//
// Antialiasing: OSMesa has no multisampled default framebuffer, and GL_LINE_SMOOTH coverage
// differs between drivers; instead the scene is drawn at `supersample` times the size and
// averaged down here with integer arithmetic (round half up), which is exact and portable.
#include "gl_canvas.hpp"

#include <GL/osmesa.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#ifdef __SSE2__
#include <emmintrin.h>
#endif

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <string>

namespace hovcov::render::detail {

void Scene::vertex(const Vec2& p, Rgba8 c) {
  xy_.push_back(static_cast<float>(p.x()));
  xy_.push_back(static_cast<float>(p.y()));
  rgba_.insert(rgba_.end(), {c.r, c.g, c.b, c.a});
  translucent_ = translucent_ || c.a != 255;
}

void Scene::triangle(const Vec2& a, const Vec2& b, const Vec2& c, Rgba8 ca, Rgba8 cb, Rgba8 cc) {
  auto same = [](Rgba8 x, Rgba8 y) { return x.r == y.r && x.g == y.g && x.b == y.b && x.a == y.a; };
  shaded_ = shaded_ || !same(ca, cb) || !same(ca, cc);
  vertex(a, ca);
  vertex(b, cb);
  vertex(c, cc);
}

void Scene::append(const Scene& other) {
  xy_.insert(xy_.end(), other.xy_.begin(), other.xy_.end());
  rgba_.insert(rgba_.end(), other.rgba_.begin(), other.rgba_.end());
  const auto point_offset = static_cast<std::uint32_t>(fill_points_.size());
  const auto ring_offset = static_cast<std::uint32_t>(ring_sizes_.size());
  const std::uint32_t offsets[3] = {static_cast<std::uint32_t>(fills_.size()),
                                    static_cast<std::uint32_t>(rounds_.size()),
                                    static_cast<std::uint32_t>(pictures_.size())};
  rounds_.insert(rounds_.end(), other.rounds_.begin(), other.rounds_.end());
  for (Fill f : other.fills_) {
    f.first += point_offset;
    f.ring += ring_offset;
    fills_.push_back(f);
  }
  for (Picture p : other.pictures_) {
    if (p.clip >= 0) p.clip += offsets[0];
    pictures_.push_back(p);
  }
  for (Op op : other.ops_) ops_.push_back({op.kind, op.index + offsets[op.kind]});
  fill_points_.insert(fill_points_.end(), other.fill_points_.begin(), other.fill_points_.end());
  ring_sizes_.insert(ring_sizes_.end(), other.ring_sizes_.begin(), other.ring_sizes_.end());
  translucent_ = translucent_ || other.translucent_;
  shaded_ = shaded_ || other.shaded_;
}

void Scene::convex_fill(const Points& polygon, Rgba8 colour) {
  for (std::size_t i = 1; i + 1 < polygon.size(); ++i) {
    triangle(polygon[0], polygon[i], polygon[i + 1], colour);
  }
}

void Scene::segment(const Vec2& a, const Vec2& b, double width, Rgba8 colour) {
  const Vec2 d = b - a;
  const double len = d.norm();
  if (!(len > 0.0)) {
    const double h = width / 2;
    convex_fill({a + Vec2(-h, -h), a + Vec2(h, -h), a + Vec2(h, h), a + Vec2(-h, h)}, colour);
    return;
  }
  const Vec2 u = d / len * (width / 2);
  const Vec2 n(-u.y(), u.x());
  const Vec2 a0 = a - u, b0 = b + u;
  triangle(a0 + n, a0 - n, b0 - n, colour);
  triangle(a0 + n, b0 - n, b0 + n, colour);
}

namespace {

// seg(a, b) for each segment of the polyline (a lone point is a segment of length 0).
template <class Segment>
void for_each_segment(const Points& points, bool closed, const Segment& seg) {
  if (points.size() == 1) {
    seg(points[0], points[0]);
    return;
  }
  for (std::size_t i = 0; i + 1 < points.size(); ++i) seg(points[i], points[i + 1]);
  if (closed && points.size() > 2) seg(points.back(), points.front());
}

}  // namespace

void Scene::polyline(const Points& points, double width, Rgba8 colour, bool closed) {
  for_each_segment(points, closed, [&](const Vec2& a, const Vec2& b) { segment(a, b, width, colour); });
}

void Scene::paint_convex(const Points& polygon, Rgba8 colour) {
  if (polygon.size() < 3) return;
  ops_.push_back({0, static_cast<std::uint32_t>(fills_.size())});
  fills_.push_back({static_cast<std::uint32_t>(fill_points_.size()), static_cast<std::uint32_t>(polygon.size()), colour});
  fill_points_.insert(fill_points_.end(), polygon.begin(), polygon.end());
}

namespace {

// Appends the rings with at least 3 points as one ring fill; false if none has.
bool add_rings(const std::vector<Points>& rings, Rgba8 colour, std::vector<Scene::Fill>& fills,
               std::vector<Vec2>& points, std::vector<std::uint32_t>& sizes) {
  Scene::Fill f{static_cast<std::uint32_t>(points.size()), 0, colour, static_cast<std::uint32_t>(sizes.size()), 0};
  for (const Points& r : rings) {
    if (r.size() < 3) continue;
    points.insert(points.end(), r.begin(), r.end());
    sizes.push_back(static_cast<std::uint32_t>(r.size()));
    f.count += static_cast<std::uint32_t>(r.size());
    ++f.rings;
  }
  if (f.rings == 0) return false;
  fills.push_back(f);
  return true;
}

}  // namespace

void Scene::paint_rings(const std::vector<Points>& rings, Rgba8 colour) {
  const auto index = static_cast<std::uint32_t>(fills_.size());
  if (add_rings(rings, colour, fills_, fill_points_, ring_sizes_)) ops_.push_back({0, index});
}

void Scene::paint_image(const Image& image, double x0, double y0, double x1, double y1,
                        const std::vector<Points>& clip) {
  if (image.width() < 1 || !(x1 > x0) || !(y1 > y0)) return;
  Picture p{&image, x0, y0, x1, y1, -1};
  if (!clip.empty()) {
    // The clip is a fill outside ops_: only the picture paints through it.
    const auto index = static_cast<std::int64_t>(fills_.size());
    if (!add_rings(clip, {}, fills_, fill_points_, ring_sizes_)) return;
    p.clip = index;
  }
  ops_.push_back({2, static_cast<std::uint32_t>(pictures_.size())});
  pictures_.push_back(p);
}

void Scene::paint_segment(const Vec2& a, const Vec2& b, double width, Rgba8 colour) {
  const Vec2 d = b - a;
  const double len = d.norm();
  const double h = width / 2;
  if (!(len > 0.0)) {
    paint_convex({a + Vec2(-h, -h), a + Vec2(h, -h), a + Vec2(h, h), a + Vec2(-h, h)}, colour);
    return;
  }
  const Vec2 u = d / len * h;
  const Vec2 n(-u.y(), u.x());
  const Vec2 a0 = a - u, b0 = b + u;
  paint_convex({a0 + n, a0 - n, b0 - n, b0 + n}, colour);
}

void Scene::paint_polyline(const Points& points, double width, Rgba8 colour, bool closed) {
  for_each_segment(points, closed, [&](const Vec2& a, const Vec2& b) { paint_segment(a, b, width, colour); });
}

void Scene::disc(const Vec2& centre, double radius, Rgba8 colour) {
  if (!(radius > 0.0)) return;
  ops_.push_back({1, static_cast<std::uint32_t>(rounds_.size())});
  rounds_.push_back({centre, radius, 0.0, colour});
}

void Scene::ring(const Vec2& centre, double radius, double width, Rgba8 colour) {
  const double outer = radius + width / 2;
  if (!(outer > 0.0)) return;
  ops_.push_back({1, static_cast<std::uint32_t>(rounds_.size())});
  rounds_.push_back({centre, outer, std::max(0.0, radius - width / 2), colour});
}

namespace {

// Pixels [from, to) of a canvas row take colour c, alpha-blended if translucent:
// (src a + dst (255 - a)) / 255, rounded.
void blend_span(std::uint8_t* row, int from, int to, Rgba8 c) {
  static_assert(sizeof(Rgba8) == 4, "a canvas pixel is copied as one Rgba8");
  if (from >= to) return;
  if (c.a == 255) {  // 16 pixels a copy from a pattern (the compiler's vector stores), then the rest
    std::uint8_t pattern[64];
    for (int k = 0; k < 16; ++k) std::memcpy(pattern + 4 * k, &c, 4);
    std::uint8_t* p = row + 4 * static_cast<std::size_t>(from);
    int n = to - from;
    for (; n >= 16; n -= 16, p += 64) std::memcpy(p, pattern, 64);
    std::memcpy(p, pattern, 4 * static_cast<std::size_t>(n));
    return;
  }
  const std::uint32_t a = c.a, na = 255u - a;
  for (int i = from; i < to; ++i) {
    std::uint8_t* q = row + 4 * static_cast<std::size_t>(i);
    q[0] = static_cast<std::uint8_t>((c.r * a + q[0] * na + 127) / 255);
    q[1] = static_cast<std::uint8_t>((c.g * a + q[1] * na + 127) / 255);
    q[2] = static_cast<std::uint8_t>((c.b * a + q[2] * na + 127) / 255);
  }
}

}  // namespace

void paint_fill(const Vec2* points, std::size_t count, Rgba8 colour, int scale, std::uint8_t* canvas, int cw,
                int ch, int row0, int row1) {
  if (count < 3) return;
  const double s = scale;
  // The non-horizontal edges from their lower-y ends, whatever the polygon's orientation (a
  // shared edge gives both polygons the same crossings, bit for bit), in canvas coordinates.
  struct Edge {
    double y0, y1, x0, slope;  // x = x0 + (y - y0) * slope for y0 <= y < y1
  };
  constexpr std::size_t on_stack = 32;
  Edge stack_edges[on_stack];
  std::vector<Edge> heap_edges;
  Edge* edges = stack_edges;
  if (count > on_stack) {
    heap_edges.resize(count);
    edges = heap_edges.data();
  }
  std::size_t m = 0;
  double top = std::numeric_limits<double>::infinity(), bottom = -top;
  for (std::size_t i = 0; i < count; ++i) {
    const Vec2& p = points[i];
    const Vec2& q = points[i + 1 == count ? 0 : i + 1];
    const double px = p.x() * s, py = p.y() * s, qx = q.x() * s, qy = q.y() * s;
    if (!std::isfinite(px) || !std::isfinite(py)) return;
    top = std::min(top, py);
    bottom = std::max(bottom, py);
    if (py == qy) continue;
    edges[m++] = py < qy ? Edge{py, qy, px, (qx - px) / (qy - py)} : Edge{qy, py, qx, (px - qx) / (py - qy)};
  }
  // Rows j with top <= j + 0.5 < bottom, within [row0, row1) and the canvas; bounds in double
  // first, so that no cast overflows.
  const int j0 = static_cast<int>(std::clamp(std::ceil(top - 0.5), std::max(0.0, 1.0 * row0), 1.0 * std::min(ch, row1)));
  const int j1 = static_cast<int>(std::clamp(std::ceil(bottom - 0.5), 1.0 * j0, 1.0 * std::min(ch, row1)));
  for (int j = j0; j < j1; ++j) {
    const double y = j + 0.5;
    double left = std::numeric_limits<double>::infinity(), right = -left;
    for (std::size_t e = 0; e < m; ++e) {
      if (!(edges[e].y0 <= y && y < edges[e].y1)) continue;
      const double x = edges[e].x0 + (y - edges[e].y0) * edges[e].slope;
      left = std::min(left, x);
      right = std::max(right, x);
    }
    if (!(left < right)) continue;
    // Columns i with left <= i + 0.5 < right.
    const int i0 = static_cast<int>(std::clamp(std::ceil(left - 0.5), 0.0, 1.0 * cw));
    const int i1 = static_cast<int>(std::clamp(std::ceil(right - 0.5), 0.0, 1.0 * cw));
    blend_span(canvas + 4 * static_cast<std::size_t>(cw) * static_cast<std::size_t>(j), i0, i1, colour);
  }
}

namespace {

// The row spans of a ring fill by the even-odd rule, in canvas pixels: for each canvas row j in
// [row0, row1) whose centre y = j + 0.5 crosses some edge (each edge counts its lower-y end,
// not its upper, as in paint_fill), the crossings sorted and paired, span(j, i0, i1) for the
// columns i0 <= i < i1 whose centres lie between a pair. A convex ring gives paint_fill's spans.
template <class Span>
void ring_spans(const Scene& scene, const Scene::Fill& fill, int scale, int cw, int ch, int row0, int row1,
                const Span& span) {
  struct Edge {
    double y0, y1, x0, slope;
  };
  std::vector<Edge> edges;
  edges.reserve(fill.count);
  const Vec2* pts = scene.fill_points().data() + fill.first;
  double top = std::numeric_limits<double>::infinity(), bottom = -top;
  for (std::uint32_t r = 0, start = 0; r < fill.rings; ++r) {
    const std::uint32_t n = scene.ring_sizes()[fill.ring + r];
    for (std::uint32_t i = 0; i < n; ++i) {
      const Vec2& p = pts[start + i];
      const Vec2& q = pts[start + (i + 1 == n ? 0 : i + 1)];
      const double px = p.x() * scale, py = p.y() * scale, qx = q.x() * scale, qy = q.y() * scale;
      if (!std::isfinite(px) || !std::isfinite(py)) return;
      top = std::min(top, py);
      bottom = std::max(bottom, py);
      if (py == qy) continue;
      edges.push_back(py < qy ? Edge{py, qy, px, (qx - px) / (qy - py)} : Edge{qy, py, qx, (px - qx) / (py - qy)});
    }
    start += n;
  }
  const int j0 = static_cast<int>(std::clamp(std::ceil(top - 0.5), std::max(0.0, 1.0 * row0), 1.0 * std::min(ch, row1)));
  const int j1 = static_cast<int>(std::clamp(std::ceil(bottom - 0.5), 1.0 * j0, 1.0 * std::min(ch, row1)));
  std::vector<double> xs;
  for (int j = j0; j < j1; ++j) {
    const double y = j + 0.5;
    xs.clear();
    for (const Edge& e : edges) {
      if (e.y0 <= y && y < e.y1) xs.push_back(e.x0 + (y - e.y0) * e.slope);
    }
    std::sort(xs.begin(), xs.end());
    for (std::size_t k = 0; k + 1 < xs.size(); k += 2) {
      const int i0 = static_cast<int>(std::clamp(std::ceil(xs[k] - 0.5), 0.0, 1.0 * cw));
      const int i1 = static_cast<int>(std::clamp(std::ceil(xs[k + 1] - 0.5), 0.0, 1.0 * cw));
      if (i0 < i1) span(j, i0, i1);
    }
  }
}

// A picture's pixels in canvas rows [row0, row1): the rectangle's (or its clip's) spans, each
// canvas pixel the image pixel under its centre.
void paint_picture(const Scene& scene, const Scene::Picture& p, int scale, std::uint8_t* canvas, int cw, int ch,
                   int row0, int row1) {
  const Image& im = *p.image;
  const double s = scale;
  const double sx = im.width() / ((p.x1 - p.x0) * s), sy = im.height() / ((p.y1 - p.y0) * s);
  const double rx0 = p.x0 * s, rx1 = p.x1 * s, ry0 = p.y0 * s, ry1 = p.y1 * s;
  if (!std::isfinite(sx) || !std::isfinite(sy)) return;
  const int c0 = static_cast<int>(std::clamp(std::ceil(rx0 - 0.5), 0.0, 1.0 * cw));
  const int c1 = static_cast<int>(std::clamp(std::ceil(rx1 - 0.5), 0.0, 1.0 * cw));
  auto span = [&](int j, int i0, int i1) {
    const double y = j + 0.5;
    if (!(ry0 <= y && y < ry1)) return;
    const int row = std::min(im.height() - 1, static_cast<int>((y - ry0) * sy));
    std::uint8_t* out = canvas + 4 * (static_cast<std::size_t>(cw) * static_cast<std::size_t>(j));
    for (int i = std::max(i0, c0); i < std::min(i1, c1); ++i) {
      const int col = std::min(im.width() - 1, static_cast<int>((i + 0.5 - rx0) * sx));
      const Rgb c = im.at(col, row);
      std::uint8_t* q = out + 4 * static_cast<std::size_t>(i);
      q[0] = c.r, q[1] = c.g, q[2] = c.b, q[3] = 255;
    }
  };
  if (p.clip >= 0) {
    ring_spans(scene, scene.fills()[static_cast<std::size_t>(p.clip)], scale, cw, ch, row0, row1, span);
    return;
  }
  const int j0 = static_cast<int>(std::clamp(std::ceil(ry0 - 0.5), std::max(0.0, 1.0 * row0), 1.0 * std::min(ch, row1)));
  const int j1 = static_cast<int>(std::clamp(std::ceil(ry1 - 0.5), 1.0 * j0, 1.0 * std::min(ch, row1)));
  for (int j = j0; j < j1; ++j) span(j, c0, c1);
}

}  // namespace

void paint_ring_fill(const Scene& scene, const Scene::Fill& fill, int scale, std::uint8_t* canvas, int cw, int ch,
                     int row0, int row1) {
  ring_spans(scene, fill, scale, cw, ch, row0, row1, [&](int j, int i0, int i1) {
    blend_span(canvas + 4 * static_cast<std::size_t>(cw) * static_cast<std::size_t>(j), i0, i1, fill.colour);
  });
}

void paint_round(const Scene::Round& round, int scale, std::uint8_t* canvas, int cw, int ch, int row0, int row1) {
  // Canvas coordinates: pixel (i, j) has its centre at (i + 0.5, j + 0.5).
  const double cx = round.centre.x() * scale, cy = round.centre.y() * scale;
  const double R2 = round.outer * scale * round.outer * scale;
  const double r2 = round.inner * scale * round.inner * scale;
  if (!std::isfinite(cx) || !std::isfinite(cy) || !std::isfinite(R2) || !(round.outer > 0.0)) return;
  const double R = std::sqrt(R2);
  auto blend = [c = round.colour](std::uint8_t* p, int from, int to) { blend_span(p, from, to, c); };
  // The columns of row offset dy whose centres satisfy dx^2 + dy^2 <= rr (strictly < if
  // `strict`), as [lo, hi) within [-1, cw + 1). The square root gives the ends to within
  // rounding; they are then moved by the exact test itself, so that the span is exactly the
  // pixels on the canvas that pass it.
  auto span = [cx, cw](double dy, double rr, bool strict, int& lo, int& hi) {
    auto in = [&](int i) {
      const double dx = i + 0.5 - cx, d2 = dx * dx + dy * dy;
      return strict ? d2 < rr : d2 <= rr;
    };
    const double h = std::sqrt(std::max(0.0, rr - dy * dy)), edge = cw;
    lo = static_cast<int>(std::clamp(std::ceil(cx - h - 0.5), -1.0, edge));
    hi = static_cast<int>(std::clamp(std::floor(cx + h - 0.5), -1.0, edge));
    while (lo > -1 && in(lo - 1)) --lo;
    while (lo <= hi && !in(lo)) ++lo;
    while (hi < cw && in(hi + 1)) ++hi;
    while (hi >= lo && !in(hi)) --hi;
    ++hi;
  };
  // Only rows and columns on the canvas (a huge round costs its visible part only, and no cast
  // to int overflows).
  if (cx + R < -1.0 || cx - R > cw + 1.0 || cy + R < -1.0 || cy - R > ch + 1.0) return;
  row0 = std::max(row0, 0), row1 = std::min(row1, ch);
  const int j0 = static_cast<int>(std::max<double>(row0, std::floor(cy - R - 0.5)));
  const int j1 = static_cast<int>(std::min<double>(row1 - 1, std::ceil(cy + R - 0.5)));
  for (int j = j0; j <= j1; ++j) {
    const double dy = j + 0.5 - cy;
    if (dy * dy > R2) continue;
    int lo = 0, hi = 0;
    span(dy, R2, false, lo, hi);
    std::uint8_t* row = canvas + 4 * static_cast<std::size_t>(cw) * static_cast<std::size_t>(j);
    lo = std::max(lo, 0), hi = std::min(hi, cw);
    if (r2 > 0.0 && dy * dy < r2) {
      int ilo = 0, ihi = 0;  // the hole: centres strictly inside the inner circle
      span(dy, r2, true, ilo, ihi);
      blend(row, lo, std::min(hi, std::max(lo, ilo)));
      blend(row, std::max(lo, std::min(hi, ihi)), hi);
    } else {
      blend(row, lo, hi);
    }
  }
}

// The 2x2 box filter, the default supersampling's: two canvas rows (RGBA) to one image row (RGB),
// each channel the mean of four bytes rounded half up, (sum + 2) >> 2. With SSE2 (every x86-64),
// four image pixels at a time: the two rows' bytes widened to 16 bits and added, neighbouring
// pixels' sums added, rounded, narrowed back and written as RGB by overlapping 4-byte stores
// (the fourth byte is the next pixel's, written after; the row's last pixel is done alone).
// Callgrind, 1024x1024 image: 7M instructions against 27M for the compiler's vectorisation of
// the plain loops (which is what other machines get).
void downsample_2x2(const std::uint8_t* r0, const std::uint8_t* r1, std::uint8_t* dst, int width,
                    std::vector<std::uint16_t>& sum) {
  int x = 0;
#ifdef __SSE2__
  const __m128i zero = _mm_setzero_si128(), two = _mm_set1_epi16(2);
  // Two canvas pixels' sums per 16-bit half register (RGBA RGBA) to one image pixel's, low half.
  auto pair = [](__m128i v) { return _mm_add_epi16(v, _mm_srli_si128(v, 8)); };
  auto four = [&](const std::uint8_t* a, const std::uint8_t* b) {  // 4 canvas pixels wide, 2 high
    const __m128i va = _mm_loadu_si128(reinterpret_cast<const __m128i*>(a));
    const __m128i vb = _mm_loadu_si128(reinterpret_cast<const __m128i*>(b));
    const __m128i lo = pair(_mm_add_epi16(_mm_unpacklo_epi8(va, zero), _mm_unpacklo_epi8(vb, zero)));
    const __m128i hi = pair(_mm_add_epi16(_mm_unpackhi_epi8(va, zero), _mm_unpackhi_epi8(vb, zero)));
    return _mm_srli_epi16(_mm_add_epi16(_mm_unpacklo_epi64(lo, hi), two), 2);  // 2 image pixels
  };
  for (; x + 4 < width; x += 4, r0 += 32, r1 += 32, dst += 12) {
    const __m128i rgba = _mm_packus_epi16(four(r0, r1), four(r0 + 16, r1 + 16));
    std::uint32_t p[4];
    _mm_storeu_si128(reinterpret_cast<__m128i*>(p), rgba);
    for (int i = 0; i < 4; ++i) std::memcpy(dst + 3 * i, &p[i], 4);
  }
#endif
  const std::size_t n = 8 * static_cast<std::size_t>(width - x);
  sum.resize(n);
  std::uint16_t* s = sum.data();
  for (std::size_t i = 0; i < n; ++i) s[i] = static_cast<std::uint16_t>(r0[i] + r1[i]);
  for (; x < width; ++x, s += 8, dst += 3) {
    dst[0] = static_cast<std::uint8_t>((s[0] + s[4] + 2) >> 2);
    dst[1] = static_cast<std::uint8_t>((s[1] + s[5] + 2) >> 2);
    dst[2] = static_cast<std::uint8_t>((s[2] + s[6] + 2) >> 2);
  }
}

namespace {

// The process-wide context and the canvas. Never destroyed: tearing Mesa down
// from a static destructor races with Mesa's own exit handlers, and the OS reclaims them.
struct GlState {
  std::mutex mutex;
  OSMesaContext context = nullptr;
  std::vector<std::uint8_t> canvas;
};

GlState& gl_state() {
  static GlState* state = new GlState;
  return *state;
}

OSMesaContext create_context() {
  // Read by Mesa once, when the first context creates the screen (see the file comment).
  ::setenv("GALLIUM_DRIVER", "llvmpipe", 1);
  const int attributes[] = {OSMESA_FORMAT,       OSMESA_RGBA, OSMESA_DEPTH_BITS, 0,
                            OSMESA_STENCIL_BITS, 0,           OSMESA_ACCUM_BITS, 0,
                            OSMESA_PROFILE,      OSMESA_COMPAT_PROFILE,          0};
  OSMesaContext context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (!context) throw std::runtime_error("hovcov::render: OSMesa cannot create an OpenGL context");
  return context;
}

// The work after OpenGL: the canvas (RGBA, ss times the image's size) cleared to `*clear` if
// given (when OpenGL had nothing to draw), the fills and the rounds painted into it, then each
// image pixel the rounded mean of its ss x ss canvas pixels. All is row by row, so blocks of
// image rows are done in parallel, each painting every shape's rows within the block in scene
// order: the same bytes for any thread count. Isolated, so that a thread waiting here (under the
// GL lock) never picks up an outer task that could want the lock too.
void finish(const Scene& scene, std::uint8_t* canvas, int ss, Image& image, const Rgba8* clear) {
  const std::vector<Scene::Round>& rounds = scene.rounds();
  const std::vector<Scene::Fill>& fills = scene.fills();
  const Vec2* fill_points = scene.fill_points().data();
  const int width = image.width(), height = image.height();
  std::uint8_t* out = image.pixels().data();
  const std::size_t canvas_row = 4 * static_cast<std::size_t>(width) * static_cast<std::size_t>(ss);
  const std::size_t image_row = 3 * static_cast<std::size_t>(width);
  constexpr int block = 64;  // image rows per task: 64 x 1024 pixels is ~1.6M instructions
  const int blocks = (height + block - 1) / block;
  // Each block's fills and rounds, in scene order: those whose rows [lo, hi] (image pixels)
  // meet it.
  const double block_side = static_cast<double>(block);
  auto bin = [&](double lo, double hi, std::uint32_t i, std::vector<std::vector<std::uint32_t>>& in_block) {
    if (!std::isfinite(lo) || !std::isfinite(hi)) return;  // the painters would skip it too
    const double b0 = std::clamp(std::floor(lo / block_side - 1e-9), 0.0, static_cast<double>(blocks));
    const double b1 = std::clamp(std::floor(hi / block_side + 1e-9), -1.0, blocks - 1.0);
    for (int b = static_cast<int>(b0); b <= static_cast<int>(b1); ++b) in_block[static_cast<std::size_t>(b)].push_back(i);
  };
  // Each op's rows [lo, hi] (image pixels).
  std::vector<std::vector<std::uint32_t>> ops_in(static_cast<std::size_t>(blocks));
  auto fill_rows = [&](const Scene::Fill& f, double& lo, double& hi) {
    lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (std::uint32_t k = f.first; k < f.first + f.count; ++k) {
      lo = std::min(lo, fill_points[k].y());
      hi = std::max(hi, fill_points[k].y());
    }
  };
  const std::vector<Scene::Op>& ops = scene.ops();
  const std::vector<Scene::Picture>& pictures = scene.pictures();
  for (std::size_t i = 0; i < ops.size(); ++i) {
    double lo = 0, hi = 0;
    if (ops[i].kind == 0) {
      fill_rows(fills[ops[i].index], lo, hi);
    } else if (ops[i].kind == 1) {
      const double y = rounds[ops[i].index].centre.y(), r = rounds[ops[i].index].outer;
      lo = y - r, hi = y + r;
    } else {
      const Scene::Picture& p = pictures[ops[i].index];
      lo = p.y0, hi = p.y1;
    }
    bin(lo, hi, static_cast<std::uint32_t>(i), ops_in);
  }
  auto rows = [&](int y0, int y1, const std::vector<std::uint32_t>& mine) {
    if (clear) {
      for (int y = y0 * ss; y < y1 * ss; ++y) blend_span(canvas + static_cast<std::size_t>(y) * canvas_row, 0, width * ss, *clear);
    }
    const int cw = width * ss, ch = height * ss;
    for (std::uint32_t i : mine) {
      const Scene::Op op = ops[i];
      if (op.kind == 1) {
        paint_round(rounds[op.index], ss, canvas, cw, ch, y0 * ss, y1 * ss);
      } else if (op.kind == 2) {
        paint_picture(scene, pictures[op.index], ss, canvas, cw, ch, y0 * ss, y1 * ss);
      } else if (fills[op.index].rings > 0) {
        paint_ring_fill(scene, fills[op.index], ss, canvas, cw, ch, y0 * ss, y1 * ss);
      } else {
        const Scene::Fill& f = fills[op.index];
        paint_fill(fill_points + f.first, f.count, f.colour, ss, canvas, cw, ch, y0 * ss, y1 * ss);
      }
    }
    if (ss == 2) {
      std::vector<std::uint16_t> sum;
      for (int y = y0; y < y1; ++y) {
        const std::uint8_t* r0 = canvas + static_cast<std::size_t>(2 * y) * canvas_row;
        downsample_2x2(r0, r0 + canvas_row, out + image_row * static_cast<std::size_t>(y), width, sum);
      }
      return;
    }
    const std::uint32_t count = static_cast<std::uint32_t>(ss * ss);
    std::vector<std::uint32_t> sums(image_row);
    for (int y = y0; y < y1; ++y) {
      std::fill(sums.begin(), sums.end(), 0u);
      for (int sy = 0; sy < ss; ++sy) {
        const std::uint8_t* row = canvas + (static_cast<std::size_t>(y) * ss + sy) * canvas_row;
        for (int x = 0; x < width; ++x) {
          const std::uint8_t* p = row + 4 * static_cast<std::size_t>(x) * ss;
          std::uint32_t r = 0, g = 0, b = 0;
          for (int sx = 0; sx < ss; ++sx, p += 4) {
            r += p[0];
            g += p[1];
            b += p[2];
          }
          sums[3 * x] += r;
          sums[3 * x + 1] += g;
          sums[3 * x + 2] += b;
        }
      }
      std::uint8_t* dst = out + image_row * static_cast<std::size_t>(y);
      for (std::size_t i = 0; i < sums.size(); ++i) dst[i] = static_cast<std::uint8_t>((sums[i] + count / 2) / count);
    }
  };
  tbb::this_task_arena::isolate([&] {
    tbb::parallel_for(0, blocks, [&](int b) {
      rows(b * block, std::min(height, (b + 1) * block), ops_in[static_cast<std::size_t>(b)]);
    });
  });
}

}  // namespace

Image rasterize(const Scene& scene, int width, int height, int supersample, Rgb clear) {
  Image image(width, height);
  const int ss = supersample;
  const int cw = width * ss, ch = height * ss;

  GlState& gl = gl_state();
  const std::lock_guard<std::mutex> lock(gl.mutex);
  gl.canvas.resize(4 * static_cast<std::size_t>(cw) * static_cast<std::size_t>(ch));
  if (scene.vertex_count() == 0) {
    // Nothing for OpenGL (e.g. an opaque partition: fills and rounds only): its clear, its
    // 16 MB copy of the canvas out of llvmpipe and its tile work, some 34M instructions for a
    // 1024x1024 picture at supersampling 2, are spared; the canvas is cleared here instead,
    // block by block in parallel. The same pixels as OpenGL's clear.
    const Rgba8 c{clear.r, clear.g, clear.b, 255};
    finish(scene, gl.canvas.data(), ss, image, &c);
    return image;
  }
  if (!gl.context) gl.context = create_context();
  if (!OSMesaMakeCurrent(gl.context, gl.canvas.data(), GL_UNSIGNED_BYTE, cw, ch)) {
    throw std::runtime_error("hovcov::render: OSMesa cannot bind a " + std::to_string(cw) + "x" +
                             std::to_string(ch) + " canvas");
  }
  OSMesaPixelStore(OSMESA_Y_UP, 0);  // canvas row 0 is the top row

  glViewport(0, 0, cw, ch);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, width, height, 0.0, -1.0, 1.0);  // image pixel coordinates, y down
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glDisable(GL_DITHER);
  glDisable(GL_LIGHTING);
  glDisable(GL_TEXTURE_2D);
  // Flat shading where every triangle has one colour: the same pixels, and llvmpipe's shader
  // then interpolates no colour (callgrind: a sixth fewer instructions for 100 cells).
  glShadeModel(scene.shaded() ? GL_SMOOTH : GL_FLAT);
  // An opaque scene is drawn without blending, which spares llvmpipe reading the canvas back
  // for every fragment (the same bytes: blending with alpha 1 keeps the source exactly).
  if (scene.translucent()) {
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  } else {
    glDisable(GL_BLEND);
  }
  glClearColor(clear.r / 255.0f, clear.g / 255.0f, clear.b / 255.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);

  if (scene.vertex_count() > 0) {
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, scene.xy().data());
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, scene.rgba().data());
    // In batches of whole triangles, in order.
    constexpr std::size_t batch = 3 * (1u << 18);
    const std::size_t count = scene.vertex_count();
    for (std::size_t done = 0; done < count; done += batch) {
      glDrawArrays(GL_TRIANGLES, static_cast<GLint>(done), static_cast<GLsizei>(std::min(batch, count - done)));
    }
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
  }
  glFinish();
  const GLenum error = glGetError();
  OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
  if (error != GL_NO_ERROR) {
    throw std::runtime_error("hovcov::render: OpenGL error " + std::to_string(error));
  }
  finish(scene, gl.canvas.data(), ss, image, nullptr);
  return image;
}

}  // namespace hovcov::render::detail
