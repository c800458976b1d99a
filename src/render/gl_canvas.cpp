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

#define GL_GLEXT_PROTOTYPES  // OpenGL 2.0 shader functions, which libOSMesa exports
#include <GL/osmesa.h>
#include <GL/glext.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <stdexcept>
#include <string>

namespace hovcov::render::detail {

void Scene::vertex(const Vec2& p, Rgba8 c, bool round, float u, float v, float inner2) {
  if (runs_.empty() || runs_.back().round != round) runs_.push_back({round, vertex_count(), 0});
  ++runs_.back().count;
  xy_.push_back(static_cast<float>(p.x()));
  xy_.push_back(static_cast<float>(p.y()));
  rgba_.insert(rgba_.end(), {c.r, c.g, c.b, c.a});
  round_.insert(round_.end(), {u, v, inner2});
  translucent_ = translucent_ || c.a != 255;
}

void Scene::triangle(const Vec2& a, const Vec2& b, const Vec2& c, Rgba8 ca, Rgba8 cb, Rgba8 cc) {
  auto same = [](Rgba8 x, Rgba8 y) { return x.r == y.r && x.g == y.g && x.b == y.b && x.a == y.a; };
  shaded_ = shaded_ || !same(ca, cb) || !same(ca, cc);
  vertex(a, ca, false);
  vertex(b, cb, false);
  vertex(c, cc, false);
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

void Scene::round_shape(const Vec2& centre, double outer, double inner, Rgba8 colour) {
  if (!(outer > 0.0)) return;
  const double ratio = std::max(0.0, inner) / outer;
  const auto inner2 = static_cast<float>(ratio * ratio);
  // The square circumscribing the outer circle, corners at u, v = +-1.
  auto corner = [&](double u, double v) {
    vertex(centre + outer * Vec2(u, v), colour, true, static_cast<float>(u), static_cast<float>(v), inner2);
  };
  corner(-1, -1), corner(1, -1), corner(1, 1);
  corner(-1, -1), corner(1, 1), corner(-1, 1);
}

void Scene::disc(const Vec2& centre, double radius, Rgba8 colour) { round_shape(centre, radius, 0.0, colour); }

void Scene::ring(const Vec2& centre, double radius, double width, Rgba8 colour) {
  round_shape(centre, radius + width / 2, radius - width / 2, colour);
}

namespace {

// The process-wide context, its round shader and the canvas. Never destroyed: tearing Mesa down
// from a static destructor races with Mesa's own exit handlers, and the OS reclaims them.
struct GlState {
  std::mutex mutex;
  OSMesaContext context = nullptr;
  GLuint round_program = 0;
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

// Rounds: the fixed-function transform and colour; the fragment is kept where the offset (u, v)
// from the centre, in outer radii, lies in the annulus [sqrt(inner2), 1] (GLSL 1.10, which the
// compatibility profile of every Mesa has).
constexpr const char* round_vertex_shader = R"(#version 110
void main() {
  gl_Position = ftransform();
  gl_FrontColor = gl_Color;
  gl_TexCoord[0] = gl_MultiTexCoord0;
})";
constexpr const char* round_fragment_shader = R"(#version 110
void main() {
  vec3 t = gl_TexCoord[0].xyz;
  float d2 = dot(t.xy, t.xy);
  if (d2 > 1.0 || d2 < t.z) discard;
  gl_FragColor = gl_Color;
})";

GLuint compile(GLenum type, const char* source) {
  const GLuint shader = glCreateShader(type);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[512] = {};
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    throw std::runtime_error(std::string("hovcov::render: the round shader does not compile: ") + log);
  }
  return shader;
}

// Needs the context current.
GLuint create_round_program() {
  const GLuint program = glCreateProgram();
  glAttachShader(program, compile(GL_VERTEX_SHADER, round_vertex_shader));
  glAttachShader(program, compile(GL_FRAGMENT_SHADER, round_fragment_shader));
  glLinkProgram(program);
  GLint ok = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) throw std::runtime_error("hovcov::render: the round shader does not link");
  return program;
}

// The 2x2 box filter, the default supersampling's: two canvas rows (RGBA) to one image row (RGB),
// each channel the mean of four bytes rounded half up. First the two rows are added into 16-bit
// sums, a loop the compiler vectorises; then neighbouring sums are added and packed to RGB.
// (Callgrind: 26M instructions for a 1024x1024 image, against 37M for one pass.)
void downsample_2x2(const std::uint8_t* r0, const std::uint8_t* r1, std::uint8_t* dst, int width,
                    std::vector<std::uint16_t>& sum) {
  const std::size_t n = 8 * static_cast<std::size_t>(width);
  sum.resize(n);
  std::uint16_t* s = sum.data();
  for (std::size_t i = 0; i < n; ++i) s[i] = static_cast<std::uint16_t>(r0[i] + r1[i]);
  for (int x = 0; x < width; ++x, s += 8, dst += 3) {
    dst[0] = static_cast<std::uint8_t>((s[0] + s[4] + 2) >> 2);
    dst[1] = static_cast<std::uint8_t>((s[1] + s[5] + 2) >> 2);
    dst[2] = static_cast<std::uint8_t>((s[2] + s[6] + 2) >> 2);
  }
}

}  // namespace

Image rasterize(const Scene& scene, int width, int height, int supersample, Rgb clear) {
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
  if (!gl.round_program) gl.round_program = create_round_program();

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
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, scene.xy().data());
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, scene.rgba().data());
    glTexCoordPointer(3, GL_FLOAT, 0, scene.round().data());
    for (const Scene::Run& run : scene.runs()) {
      glUseProgram(run.round ? gl.round_program : 0);
      // In batches of whole triangles, in order.
      constexpr std::size_t batch = 3 * (1u << 18);
      for (std::size_t done = 0; done < run.count; done += batch) {
        glDrawArrays(GL_TRIANGLES, static_cast<GLint>(run.first + done),
                     static_cast<GLsizei>(std::min(batch, run.count - done)));
      }
    }
    glUseProgram(0);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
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
  if (ss == 2) {
    std::vector<std::uint16_t> sum;
    for (int y = 0; y < height; ++y) {
      const std::uint8_t* r0 = gl.canvas.data() + static_cast<std::size_t>(2 * y) * canvas_row;
      downsample_2x2(r0, r0 + canvas_row,
                     out.data() + 3 * static_cast<std::size_t>(y) * static_cast<std::size_t>(width), width,
                     sum);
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
