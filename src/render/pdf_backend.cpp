// SPDX-License-Identifier: GPL-3.0-or-later
// The PDF back end: Cairo's PDF surface, written to memory; text through Cairo's FreeType font
// face of the same font file as the PNG back end's, so Cairo embeds a subset of it and the text
// stays text.
#include <cairo-ft.h>
#include <cairo-pdf.h>
#include <cairo.h>
#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "hovcov/error.hpp"
#include "hovcov/render/backends.hpp"
#include "text.hpp"

namespace hovcov::render {
namespace {

cairo_status_t append(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

void set(cairo_t* cr, Rgb c, double alpha = 1.0) { cairo_set_source_rgba(cr, c.r / 255.0, c.g / 255.0, c.b / 255.0, alpha); }

void rings(cairo_t* cr, const std::vector<Points>& rs) {
  for (const Points& r : rs) {
    if (r.size() < 3) continue;
    cairo_move_to(cr, r[0].x(), r[0].y());
    for (std::size_t i = 1; i < r.size(); ++i) cairo_line_to(cr, r[i].x(), r[i].y());
    cairo_close_path(cr);
  }
}

void shape(cairo_t* cr, const Shape& s) {
  cairo_new_path(cr);
  rings(cr, s.rings);
  cairo_set_fill_rule(cr, CAIRO_FILL_RULE_EVEN_ODD);
  if (s.fill.a > 0) {
    set(cr, {s.fill.r, s.fill.g, s.fill.b}, s.fill.a / 255.0);
    cairo_fill_preserve(cr);
  }
  if (s.stroke_width > 0.0) {
    set(cr, s.stroke);
    cairo_set_line_width(cr, s.stroke_width);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_MITER);
    cairo_stroke_preserve(cr);
  }
  cairo_new_path(cr);
}

void path(cairo_t* cr, const Path& p) {
  if (p.points.empty() || !(p.width > 0.0)) return;
  cairo_new_path(cr);
  cairo_move_to(cr, p.points[0].x(), p.points[0].y());
  if (p.points.size() == 1) cairo_line_to(cr, p.points[0].x(), p.points[0].y());
  for (std::size_t i = 1; i < p.points.size(); ++i) cairo_line_to(cr, p.points[i].x(), p.points[i].y());
  if (p.closed) cairo_close_path(cr);
  set(cr, p.colour);
  cairo_set_line_width(cr, p.width);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_SQUARE);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_MITER);
  cairo_stroke(cr);
}

void marker(cairo_t* cr, const Marker& m) {
  cairo_new_path(cr);
  cairo_arc(cr, m.centre.x(), m.centre.y(), m.radius, 0.0, 2 * M_PI);
  set(cr, m.colour);
  if (m.ring_width > 0.0) {
    cairo_set_line_width(cr, m.ring_width);
    cairo_stroke(cr);
  } else {
    cairo_fill(cr);
  }
}

void raster(cairo_t* cr, const Raster& r) {
  const int w = r.image.width(), h = r.image.height();
  if (w < 1 || !(r.x1 > r.x0) || !(r.y1 > r.y0)) return;
  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> img(
      cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h), cairo_surface_destroy);
  cairo_surface_flush(img.get());
  unsigned char* data = cairo_image_surface_get_data(img.get());
  const int stride = cairo_image_surface_get_stride(img.get());
  for (int y = 0; y < h; ++y) {
    auto* row = reinterpret_cast<std::uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride);
    for (int x = 0; x < w; ++x) {
      const Rgb c = r.image.at(x, y);
      row[x] = (std::uint32_t{c.r} << 16) | (std::uint32_t{c.g} << 8) | c.b;
    }
  }
  cairo_surface_mark_dirty(img.get());
  cairo_save(cr);
  if (!r.clip.empty()) {
    cairo_new_path(cr);
    rings(cr, r.clip);
    cairo_set_fill_rule(cr, CAIRO_FILL_RULE_EVEN_ODD);
    cairo_clip(cr);
  }
  cairo_translate(cr, r.x0, r.y0);
  cairo_scale(cr, (r.x1 - r.x0) / w, (r.y1 - r.y0) / h);
  cairo_set_source_surface(cr, img.get(), 0, 0);
  cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_NEAREST);
  cairo_rectangle(cr, 0, 0, w, h);
  cairo_fill(cr);
  cairo_restore(cr);
}

// Cairo may keep a font face in its caches after the last reference is dropped, and the FreeType
// face must live as long: it is freed by the face's own destroy callback (Cairo's documented way).
struct FreeTypeFace {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
};
const cairo_user_data_key_t freetype_key{};

struct FontFace {
  cairo_font_face_t* cairo = nullptr;
  explicit FontFace(const std::string& path) {
    const std::string file = path.empty() ? std::string(detail::configured_font_path()) : path;
    auto ft = std::make_unique<FreeTypeFace>();
    if (file.empty() || FT_Init_FreeType(&ft->library) != 0) {
      throw std::runtime_error("hovcov::render: no font for the PDF (install fonts-dejavu-core)");
    }
    if (FT_New_Face(ft->library, file.c_str(), 0, &ft->face) != 0) {
      FT_Done_FreeType(ft->library);
      throw std::runtime_error("hovcov::render: cannot load the font " + file + " for the PDF");
    }
    cairo = cairo_ft_font_face_create_for_ft_face(ft->face, 0);
    auto release = [](void* p) {
      auto* f = static_cast<FreeTypeFace*>(p);
      FT_Done_Face(f->face);
      FT_Done_FreeType(f->library);
      delete f;
    };
    if (cairo_font_face_set_user_data(cairo, &freetype_key, ft.get(), release) != CAIRO_STATUS_SUCCESS) {
      cairo_font_face_destroy(cairo);
      FT_Done_Face(ft->face);
      FT_Done_FreeType(ft->library);
      throw std::runtime_error("hovcov::render: Cairo cannot take the font " + file);
    }
    ft.release();
  }
  ~FontFace() { cairo_font_face_destroy(cairo); }
  FontFace(const FontFace&) = delete;
  FontFace& operator=(const FontFace&) = delete;
};

void text(cairo_t* cr, const Text& t) {
  cairo_set_font_size(cr, t.size);
  cairo_text_extents_t main{}, sup{};
  cairo_text_extents(cr, t.text.c_str(), &main);
  double width = main.x_advance;
  if (!t.superscript.empty()) {
    cairo_set_font_size(cr, 0.7 * t.size);
    cairo_text_extents(cr, t.superscript.c_str(), &sup);
    width += sup.x_advance;
  }
  double x = t.anchor.x();
  if (t.align == Align::centre) x -= width / 2;
  if (t.align == Align::right) x -= width;
  set(cr, t.colour);
  cairo_set_font_size(cr, t.size);
  cairo_move_to(cr, x, t.anchor.y());
  cairo_show_text(cr, t.text.c_str());
  if (!t.superscript.empty()) {
    cairo_set_font_size(cr, 0.7 * t.size);
    cairo_move_to(cr, x + main.x_advance, t.anchor.y() - 0.45 * t.size);
    cairo_show_text(cr, t.superscript.c_str());
  }
}

}  // namespace

std::string draw_pdf(const Scene& scene, double dpi) {
  if (!(dpi > 0.0) || !std::isfinite(dpi)) throw InvalidInput("dpi = " + std::to_string(dpi) + " must be > 0");
  const bool has_text = std::any_of(scene.items().begin(), scene.items().end(),
                                    [](const Item& it) { return std::holds_alternative<Text>(it); });
  std::unique_ptr<FontFace> font = has_text ? std::make_unique<FontFace>(scene.font_path()) : nullptr;
  std::string bytes;
  const double pt = 72.0 / dpi;
  cairo_surface_t* surface =
      cairo_pdf_surface_create_for_stream(append, &bytes, scene.width() * pt, scene.height() * pt);
  // No creation date: the same scene gives the same bytes.
  cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_CREATE_DATE, "");
  cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_CREATOR, "hovcov");
  cairo_t* cr = cairo_create(surface);
  cairo_scale(cr, pt, pt);
  set(cr, scene.background());
  cairo_paint(cr);
  for (const Item& item : scene.items()) {
    if (const auto* s = std::get_if<Shape>(&item)) shape(cr, *s);
    if (const auto* p = std::get_if<Path>(&item)) path(cr, *p);
    if (const auto* m = std::get_if<Marker>(&item)) marker(cr, *m);
    if (const auto* r = std::get_if<Raster>(&item)) raster(cr, *r);
  }
  if (font) {
    cairo_set_font_face(cr, font->cairo);
    for (const Item& item : scene.items()) {
      if (const auto* t = std::get_if<Text>(&item)) text(cr, *t);
    }
  }
  const cairo_status_t status = cairo_status(cr);
  cairo_destroy(cr);
  cairo_surface_finish(surface);
  const cairo_status_t surface_status = cairo_surface_status(surface);
  cairo_surface_destroy(surface);
  if (status != CAIRO_STATUS_SUCCESS || surface_status != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error(std::string("hovcov::render: Cairo failed to write the PDF: ") +
                             cairo_status_to_string(status != CAIRO_STATUS_SUCCESS ? status : surface_status));
  }
  return bytes;
}

}  // namespace hovcov::render
