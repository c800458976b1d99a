// OSMesa rasterisation of a Scene.
//
// Driver and determinism. Debian's libOSMesa is Mesa's gallium front end with a choice of
// software drivers: llvmpipe (JIT-compiled, fast) and softpipe (interpreted, ~15x slower here).
// They rasterise edges slightly differently, so the driver is pinned: GALLIUM_DRIVER=llvmpipe.
// llvmpipe bins primitives into 64x64 tiles and gives each tile to one thread in primitive
// order, so its pixels should not depend on the thread count; to rule even that out the
// context is created with LP_NUM_THREADS=0 (rasterise on the calling thread). Both variables are
// set (overriding the environment) just before the first context is created, which is when
// Mesa reads them, once per process. The price is speed on many cores; the figures keep the
// triangle count low, since llvmpipe's cost here is mostly per triangle.
//
// Antialiasing: OSMesa has no multisampled default framebuffer, and GL_LINE_SMOOTH coverage
// differs between drivers; instead the scene is drawn at `supersample` times the size and
// averaged down here with integer arithmetic (round half up), which is exact and portable.
#include "gl_canvas.hpp"

#include <GL/osmesa.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <mutex>
#include <numbers>
#include <stdexcept>

namespace hovcov::render::detail {

void Scene::vertex(const Vec2& p, Rgba8 c) {
  xy_.push_back(static_cast<float>(p.x()));
  xy_.push_back(static_cast<float>(p.y()));
  rgba_.insert(rgba_.end(), {c.r, c.g, c.b, c.a});
}

void Scene::triangle(const Vec2& a, const Vec2& b, const Vec2& c, Rgba8 ca, Rgba8 cb, Rgba8 cc) {
  vertex(a, ca);
  vertex(b, cb);
  vertex(c, cc);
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

void Scene::polyline(const Points& points, double width, Rgba8 colour, bool closed) {
  if (points.size() == 1) {
    segment(points[0], points[0], width, colour);
    return;
  }
  for (std::size_t i = 0; i + 1 < points.size(); ++i) segment(points[i], points[i + 1], width, colour);
  if (closed && points.size() > 2) segment(points.back(), points.front(), width, colour);
}

int Scene::circle_segments(double radius) const {
  // A chord of about 3 image pixels: the polygon is within 0.25 px of the circle for dots of the
  // default size (r = 6, 13 sides), with few triangles (llvmpipe's cost is per triangle).
  const double circumference = 2 * std::numbers::pi * radius;
  return std::clamp(static_cast<int>(std::ceil(circumference / 3.0)), 10, 128);
}

void Scene::disc(const Vec2& centre, double radius, Rgba8 colour) {
  const int m = circle_segments(radius);
  Vec2 prev = centre + Vec2(radius, 0);
  for (int i = 1; i <= m; ++i) {
    const double a = 2 * std::numbers::pi * i / m;
    const Vec2 next = i == m ? Vec2(centre + Vec2(radius, 0))
                             : Vec2(centre + radius * Vec2(std::cos(a), std::sin(a)));
    triangle(centre, prev, next, colour);
    prev = next;
  }
}

void Scene::ring(const Vec2& centre, double radius, double width, Rgba8 colour) {
  const int m = circle_segments(radius + width / 2);
  const double r0 = std::max(0.0, radius - width / 2), r1 = radius + width / 2;
  for (int i = 0; i < m; ++i) {
    const double a = 2 * std::numbers::pi * i / m, b = 2 * std::numbers::pi * ((i + 1) % m) / m;
    const Vec2 ua(std::cos(a), std::sin(a)), ub(std::cos(b), std::sin(b));
    triangle(centre + r0 * ua, centre + r1 * ua, centre + r1 * ub, colour);
    triangle(centre + r0 * ua, centre + r1 * ub, centre + r0 * ub, colour);
  }
}

namespace {

// The process-wide context and canvas. Never destroyed: tearing Mesa down from a static
// destructor races with Mesa's own exit handlers, and the OS reclaims both.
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
  // Read by llvmpipe once, when the first context creates the screen (see the file comment).
  ::setenv("GALLIUM_DRIVER", "llvmpipe", 1);
  ::setenv("LP_NUM_THREADS", "0", 1);
  const int attributes[] = {OSMESA_FORMAT,       OSMESA_RGBA, OSMESA_DEPTH_BITS, 0,
                            OSMESA_STENCIL_BITS, 0,           OSMESA_ACCUM_BITS, 0,
                            OSMESA_PROFILE,      OSMESA_COMPAT_PROFILE,          0};
  OSMesaContext context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (!context) throw std::runtime_error("hovcov::render: OSMesa cannot create an OpenGL context");
  return context;
}

}  // namespace

Image rasterize(const Scene& scene, int width, int height, int supersample, Rgb background) {
  Image image(width, height);
  const int ss = supersample;
  const int cw = width * ss, ch = height * ss;

  GlState& gl = gl_state();
  const std::lock_guard<std::mutex> lock(gl.mutex);
  if (!gl.context) gl.context = create_context();
  gl.canvas.resize(4 * static_cast<std::size_t>(cw) * static_cast<std::size_t>(ch));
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
  glShadeModel(GL_SMOOTH);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glClearColor(background.r / 255.0f, background.g / 255.0f, background.b / 255.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);

  const std::size_t n = scene.vertex_count();
  if (n > 0) {
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, scene.xy().data());
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, scene.rgba().data());
    // In batches of whole triangles, in order.
    constexpr std::size_t batch = 3 * (1u << 18);
    for (std::size_t first = 0; first < n; first += batch) {
      glDrawArrays(GL_TRIANGLES, static_cast<GLint>(first), static_cast<GLsizei>(std::min(batch, n - first)));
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

  // Box filter: each image pixel is the rounded mean of its ss x ss canvas pixels.
  auto& out = image.pixels();
  const std::size_t canvas_row = 4 * static_cast<std::size_t>(cw);
  if (ss == 2) {  // the default, unrolled
    for (int y = 0; y < height; ++y) {
      const std::uint8_t* r0 = gl.canvas.data() + static_cast<std::size_t>(2 * y) * canvas_row;
      const std::uint8_t* r1 = r0 + canvas_row;
      std::uint8_t* dst = out.data() + 3 * static_cast<std::size_t>(y) * static_cast<std::size_t>(width);
      for (int x = 0; x < width; ++x, r0 += 8, r1 += 8, dst += 3) {
        for (int k = 0; k < 3; ++k) {
          dst[k] = static_cast<std::uint8_t>((r0[k] + r0[4 + k] + r1[k] + r1[4 + k] + 2u) >> 2);
        }
      }
    }
    return image;
  }
  const std::uint32_t count = static_cast<std::uint32_t>(ss * ss);
  std::vector<std::uint32_t> sums(3 * static_cast<std::size_t>(width));
  for (int y = 0; y < height; ++y) {
    std::fill(sums.begin(), sums.end(), 0u);
    for (int sy = 0; sy < ss; ++sy) {
      const std::uint8_t* row = gl.canvas.data() + (static_cast<std::size_t>(y) * ss + sy) * canvas_row;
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
    std::uint8_t* dst = out.data() + 3 * static_cast<std::size_t>(y) * static_cast<std::size_t>(width);
    for (std::size_t i = 0; i < sums.size(); ++i) {
      dst[i] = static_cast<std::uint8_t>((sums[i] + count / 2) / count);
    }
  }
  return image;
}

}  // namespace hovcov::render::detail
