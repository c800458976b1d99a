// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Internal: text with FreeType (greyscale antialiased glyphs), composited onto an Image.
#include <string>
#include <string_view>

#include "hovcov/render/image.hpp"

typedef struct FT_LibraryRec_* FT_Library;
typedef struct FT_FaceRec_* FT_Face;

namespace hovcov::render::detail {

/// The TrueType font found at configure time (DejaVu Sans), or "" if none was found.
const char* configured_font_path();

class Font {
 public:
  /// @param path  a font file; "" means `configured_font_path()`.
  /// @throws std::runtime_error  naming the file if it cannot be loaded.
  explicit Font(const std::string& path);
  ~Font();
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;

  /// Advance width in pixels of UTF-8 `text` at `size` pixels per em.
  int width(std::string_view text, int size);
  /// Draws `text` with its left end at pixel column x and its baseline at row `baseline`.
  void draw(Image& image, std::string_view text, int x, int baseline, int size, Rgb colour);

 private:
  FT_Library library_ = nullptr;
  FT_Face face_ = nullptr;
};

/// This thread's Font of `path` ("" as for Font), loaded on first use and kept for the thread's
/// life: a figure measures and draws its labels several times, and loading a face costs more
/// than drawing a label. A Font is not shared between threads (FreeType faces are not).
/// @throws std::runtime_error  as Font's constructor.
Font& thread_font(const std::string& path);

}  // namespace hovcov::render::detail
