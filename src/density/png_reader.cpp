// SPDX-License-Identifier: GPL-3.0-or-later
// Greyscale PNG through libpng. libpng reports errors by longjmp; every object that outlives
// the jump lives in a heap `State` whose pointer is set before setjmp, and the guarded function
// holds no object with a destructor, so the jump skips nothing.
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <memory>

#include <png.h>

#include "hovcov/density/grey_image.hpp"

namespace hovcov {
namespace {

struct State {
  std::FILE* file = nullptr;
  png_structp png = nullptr;
  png_infop info = nullptr;
  char message[512] = {};
  png_uint_32 width = 0, height = 0;
  int bit_depth = 0, color_type = 0;
  std::size_t rowbytes = 0;
  std::vector<unsigned char> data;
  std::vector<png_bytep> rows;
  bool unsupported = false;
  ~State() {
    if (png) png_destroy_read_struct(&png, info ? &info : nullptr, nullptr);
    if (file) std::fclose(file);
  }
};

void on_error(png_structp png, png_const_charp msg) {
  auto* s = static_cast<State*>(png_get_error_ptr(png));
  std::snprintf(s->message, sizeof s->message, "%s", msg);
  png_longjmp(png, 1);
}
void on_warning(png_structp, png_const_charp) {}

// Reads header and pixels; false if a libpng error jumped back here.
bool read_guarded(State* s) {
  if (setjmp(png_jmpbuf(s->png))) return false;
  png_init_io(s->png, s->file);
  png_read_info(s->png, s->info);
  s->width = png_get_image_width(s->png, s->info);
  s->height = png_get_image_height(s->png, s->info);
  s->bit_depth = png_get_bit_depth(s->png, s->info);
  s->color_type = png_get_color_type(s->png, s->info);
  if (s->color_type != PNG_COLOR_TYPE_GRAY ||
      static_cast<std::int64_t>(s->width) * s->height > config::raster_max_pixels) {
    s->unsupported = true;
    return true;
  }
  if (s->bit_depth < 8) png_set_expand_gray_1_2_4_to_8(s->png);
  png_set_interlace_handling(s->png);
  png_read_update_info(s->png, s->info);
  s->rowbytes = png_get_rowbytes(s->png, s->info);
  s->data.resize(s->rowbytes * s->height);
  s->rows.resize(s->height);
  for (png_uint_32 r = 0; r < s->height; ++r) s->rows[r] = s->data.data() + r * s->rowbytes;
  png_read_image(s->png, s->rows.data());
  png_read_end(s->png, nullptr);
  return true;
}

}  // namespace

GreyImage read_png(const std::filesystem::path& path) {
  detail::read_file_bytes(path);  // FileReadError if it cannot be opened or read
  auto s = std::make_unique<State>();
  s->file = std::fopen(path.c_str(), "rb");
  if (!s->file) throw FileReadError(path, detail::image_error(path, "cannot open"));
  unsigned char sig[8] = {};
  if (std::fread(sig, 1, 8, s->file) != 8 || png_sig_cmp(sig, 0, 8) != 0)
    throw InvalidInput(detail::image_error(path, "not a PNG file"));
  s->png = png_create_read_struct(PNG_LIBPNG_VER_STRING, s.get(), on_error, on_warning);
  if (!s->png) throw InvalidInput(detail::image_error(path, "libpng could not start"));
  s->info = png_create_info_struct(s->png);
  if (!s->info) throw InvalidInput(detail::image_error(path, "libpng could not start"));
  png_set_sig_bytes(s->png, 8);
  if (!read_guarded(s.get()))
    throw InvalidInput(detail::image_error(path, std::string("corrupt or truncated PNG: ") + s->message));
  if (s->unsupported) {
    if (s->color_type != PNG_COLOR_TYPE_GRAY)
      throw InvalidInput(detail::image_error(
          path, "PNG colour type " + std::to_string(s->color_type) +
                    " is not supported: a greyscale image without alpha is expected"));
    throw InvalidInput(detail::image_error(path, "too large: " + std::to_string(s->width) + " by " +
                                                     std::to_string(s->height)));
  }
  GreyImage image;
  image.width = static_cast<int>(s->width);
  image.height = static_cast<int>(s->height);
  const bool sixteen = s->bit_depth == 16;
  image.maxval = sixteen ? 65535 : 255;
  image.samples.resize(static_cast<std::size_t>(s->width) * s->height);
  for (png_uint_32 r = 0; r < s->height; ++r)
    for (png_uint_32 c = 0; c < s->width; ++c) {
      const unsigned char* p = s->rows[r] + (sixteen ? 2 * c : c);
      image.samples[static_cast<std::size_t>(r) * s->width + c] =
          sixteen ? static_cast<std::uint16_t>((p[0] << 8) | p[1]) : p[0];
    }
  return image;
}

}  // namespace hovcov
