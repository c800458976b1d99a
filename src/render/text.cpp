// SPDX-License-Identifier: GPL-3.0-or-later
#include "text.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <map>
#include <memory>
#include <stdexcept>
#include <vector>

#ifndef HOVCOV_RENDER_FONT
#define HOVCOV_RENDER_FONT ""
#endif

namespace hovcov::render::detail {
namespace {

// Minimal UTF-8 decoding (labels are short literals and numbers); a bad byte becomes U+FFFD.
std::vector<char32_t> decode_utf8(std::string_view s) {
  std::vector<char32_t> out;
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    int extra = c < 0x80 ? 0 : (c >> 5) == 6 ? 1 : (c >> 4) == 14 ? 2 : (c >> 3) == 30 ? 3 : -1;
    if (extra < 0 || i + static_cast<std::size_t>(extra) >= s.size()) {
      out.push_back(0xFFFD);
      ++i;
      continue;
    }
    char32_t cp = extra == 0 ? c : c & (0x3F >> extra);
    for (int k = 1; k <= extra; ++k) cp = (cp << 6) | (static_cast<unsigned char>(s[i + k]) & 0x3F);
    out.push_back(cp);
    i += static_cast<std::size_t>(extra) + 1;
  }
  return out;
}

}  // namespace

const char* configured_font_path() { return HOVCOV_RENDER_FONT; }

Font& thread_font(const std::string& path) {
  thread_local std::map<std::string, std::unique_ptr<Font>> fonts;
  std::unique_ptr<Font>& f = fonts[path];
  if (!f) f = std::make_unique<Font>(path);
  return *f;
}

Font::Font(const std::string& path) {
  const std::string file = path.empty() ? std::string(configured_font_path()) : path;
  if (file.empty()) {
    throw std::runtime_error(
        "hovcov::render: no font: none was found at configure time (install fonts-dejavu-core "
        "and reconfigure, or set FigureStyle::font_path)");
  }
  if (FT_Init_FreeType(&library_) != 0) throw std::runtime_error("hovcov::render: FreeType failed to start");
  if (FT_New_Face(library_, file.c_str(), 0, &face_) != 0) {
    FT_Done_FreeType(library_);
    throw std::runtime_error("hovcov::render: cannot load the font " + file +
                             " (install fonts-dejavu-core or set FigureStyle::font_path)");
  }
}

Font::~Font() {
  if (face_) FT_Done_Face(face_);
  if (library_) FT_Done_FreeType(library_);
}

int Font::width(std::string_view text, int size) {
  FT_Set_Pixel_Sizes(face_, 0, static_cast<FT_UInt>(std::max(1, size)));
  long pen = 0;
  FT_UInt previous = 0;
  for (char32_t cp : decode_utf8(text)) {
    const FT_UInt glyph = FT_Get_Char_Index(face_, cp);
    if (previous && glyph && FT_HAS_KERNING(face_)) {
      FT_Vector k;
      FT_Get_Kerning(face_, previous, glyph, FT_KERNING_DEFAULT, &k);
      pen += k.x;
    }
    if (FT_Load_Glyph(face_, glyph, FT_LOAD_DEFAULT) == 0) pen += face_->glyph->advance.x;
    previous = glyph;
  }
  return static_cast<int>((pen + 32) >> 6);
}

void Font::draw(Image& image, std::string_view text, int x, int baseline, int size, Rgb colour) {
  FT_Set_Pixel_Sizes(face_, 0, static_cast<FT_UInt>(std::max(1, size)));
  long pen = static_cast<long>(x) << 6;
  FT_UInt previous = 0;
  for (char32_t cp : decode_utf8(text)) {
    const FT_UInt glyph = FT_Get_Char_Index(face_, cp);
    if (previous && glyph && FT_HAS_KERNING(face_)) {
      FT_Vector k;
      FT_Get_Kerning(face_, previous, glyph, FT_KERNING_DEFAULT, &k);
      pen += k.x;
    }
    previous = glyph;
    if (FT_Load_Glyph(face_, glyph, FT_LOAD_RENDER) != 0) continue;
    const FT_GlyphSlot slot = face_->glyph;
    const FT_Bitmap& bm = slot->bitmap;
    const int left = static_cast<int>((pen + 32) >> 6) + slot->bitmap_left;
    const int top = baseline - slot->bitmap_top;
    if (bm.pixel_mode == FT_PIXEL_MODE_GRAY) {
      for (unsigned r = 0; r < bm.rows; ++r) {
        const int y = top + static_cast<int>(r);
        if (y < 0 || y >= image.height()) continue;
        const unsigned char* row = bm.buffer + static_cast<long>(r) * bm.pitch;
        for (unsigned c = 0; c < bm.width; ++c) {
          const int px = left + static_cast<int>(c);
          const unsigned a = row[c];
          if (px < 0 || px >= image.width() || a == 0) continue;
          const Rgb d = image.at(px, y);
          auto mix = [a](unsigned char dst, unsigned char src) {
            return static_cast<std::uint8_t>((src * a + dst * (255 - a) + 127) / 255);
          };
          image.set(px, y, {mix(d.r, colour.r), mix(d.g, colour.g), mix(d.b, colour.b)});
        }
      }
    }
    pen += slot->advance.x;
  }
}

}  // namespace hovcov::render::detail
