// PNG through libpng, to and from memory (decoding by the simplified API); files are written by
// io::write_output so that a failure leaves no partial file.
#include "hovcov/render/image.hpp"

#include <png.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <vector>
#include <memory>
#include <new>
#include <string>

#include "hovcov/error.hpp"
#include "hovcov/io/output_file.hpp"
#include "hovcov/render/render_config.hpp"

namespace hovcov::render {

Image::Image(int width, int height, Rgb fill) : width_(width), height_(height) {
  if (width < 1 || height < 1 || width > config::max_image_side || height > config::max_image_side) {
    throw InvalidInput("image size " + std::to_string(width) + "x" + std::to_string(height) +
                       " is out of range 1.." + std::to_string(config::max_image_side));
  }
  const std::size_t n = 3 * static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  if (fill.r == fill.g && fill.g == fill.b) {  // grey, e.g. the default black: one byte repeated
    pixels_.assign(n, fill.r);
    return;
  }
  pixels_.resize(n);
  for (std::size_t i = 0; i < pixels_.size(); i += 3) {
    pixels_[i] = fill.r;
    pixels_[i + 1] = fill.g;
    pixels_[i + 2] = fill.b;
  }
}

namespace {

// The encoder's state lives on the heap behind one pointer, set before setjmp, and the guarded
// function holds no object with a destructor, so libpng's longjmp on error skips nothing.
struct Encoder {
  png_structp png = nullptr;
  png_infop info = nullptr;
  std::string bytes;
  char message[256] = {};
  ~Encoder() {
    if (png) png_destroy_write_struct(&png, info ? &info : nullptr);
  }
};

void on_error(png_structp png, png_const_charp msg) {
  auto* e = static_cast<Encoder*>(png_get_error_ptr(png));
  std::snprintf(e->message, sizeof e->message, "%s", msg);
  png_longjmp(png, 1);
}
void on_warning(png_structp, png_const_charp) {}
void on_write(png_structp png, png_bytep data, png_size_t length) {
  static_cast<Encoder*>(png_get_io_ptr(png))->bytes.append(reinterpret_cast<const char*>(data), length);
}
void on_flush(png_structp) {}

// An image of at most 256 colours as palette indices, one byte a pixel; the palette in order of
// first appearance (row by row), so that it depends on the pixels only.
struct Indexed {
  std::vector<Rgb> palette;
  std::vector<std::uint8_t> indices;
};

// False (and `out` unspecified) if the image has more than 256 colours. Pixels come in runs of
// one colour, so only a run's first pixel is looked up, in a small open-addressing table of the
// colours met so far; the run is then extended four pixels (12 bytes) at a time against the
// colour repeated four times, and one at a time at its end.
bool index_colours(const Image& image, Indexed& out) {
  constexpr std::uint32_t empty = 0xffffffffu, slots = 1024;  // four times 256: short probes
  std::uint32_t key[slots], value[slots];
  std::fill(key, key + slots, empty);
  const std::uint8_t* p = image.pixels().data();
  const std::size_t n = static_cast<std::size_t>(image.width()) * static_cast<std::size_t>(image.height());
  out.palette.clear();
  out.indices.resize(n);
  std::uint8_t* index = out.indices.data();
  for (std::size_t i = 0; i < n;) {
    const std::uint8_t* q = p + 3 * i;
    const std::uint32_t c = std::uint32_t{q[0]} << 16 | std::uint32_t{q[1]} << 8 | q[2];
    std::uint32_t h = (c * 2654435761u) >> 22;  // the top 10 bits
    while (key[h] != empty && key[h] != c) h = (h + 1) & (slots - 1);
    if (key[h] == empty) {
      if (out.palette.size() == 256) return false;
      key[h] = c;
      value[h] = static_cast<std::uint32_t>(out.palette.size());
      out.palette.push_back({q[0], q[1], q[2]});
    }
    const auto v = static_cast<std::uint8_t>(value[h]);
    index[i++] = v;
    // Short runs pixel by pixel; a run longer than eight goes on four pixels at a time.
    int short_run = 0;
    while (short_run < 8 && i < n && std::memcmp(p + 3 * i, q, 3) == 0) index[i++] = v, ++short_run;
    if (short_run < 8) continue;
    std::uint8_t four[12];
    for (int k = 0; k < 12; ++k) four[k] = q[k % 3];
    std::uint64_t four8;
    std::uint32_t four4, v4 = v * 0x01010101u;
    std::memcpy(&four8, four, 8);
    std::memcpy(&four4, four + 8, 4);
    for (; i + 4 <= n; i += 4) {
      std::uint64_t a;
      std::uint32_t b;
      std::memcpy(&a, p + 3 * i, 8);
      std::memcpy(&b, p + 3 * i + 8, 4);
      if (a != four8 || b != four4) break;
      std::memcpy(index + i, &v4, 4);
    }
    while (i < n && std::memcmp(p + 3 * i, q, 3) == 0) index[i++] = v;
  }
  return true;
}

// Fixed settings, so the bytes depend on the pixels only; no chunks but IHDR, PLTE (palette
// images), IDAT, IEND. Callgrind, BM_EncodePng's 1024x1024 partition pictures of 82 and 9799
// cells (59 and 79 colours):
// - an image of at most 256 colours (every opaque figure here: flat fills and their antialiased
//   blends) is written as 8-bit palette indices, a third of the bytes to compress: 41M and 84M
//   instructions against 94M and 163M as RGB, files of 44 kB and 277 kB against 78 kB and
//   516 kB (the indexing pass is 4M and 14M of that);
// - palette rows unfiltered (filtering indices gains nothing: SUB or UP gave larger files for
//   more instructions) and zlib's RLE strategy, which finds the runs of one index that these
//   pictures are made of: at 9799 cells 84M instructions and 277 kB against 93M and 296 kB for
//   the level-1 matcher (at 82 cells the same);
// - RGB rows (more than 256 colours, e.g. density shading) SUB filtered, which turns runs of flat
//   colour into runs of zeros, and zlib level 1 (on the RGB partition pictures fewer
//   instructions than RLE, and half the size); several times faster than the adaptive filter.
bool encode_guarded(Encoder* e, const Image* image, const Indexed* indexed) {
  if (setjmp(png_jmpbuf(e->png))) return false;
  png_set_write_fn(e->png, e, on_write, on_flush);
  png_set_IHDR(e->png, e->info, static_cast<png_uint_32>(image->width()),
               static_cast<png_uint_32>(image->height()), 8,
               indexed ? PNG_COLOR_TYPE_PALETTE : PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  if (indexed) {
    png_color plte[256];
    for (std::size_t i = 0; i < indexed->palette.size(); ++i) {
      plte[i] = {indexed->palette[i].r, indexed->palette[i].g, indexed->palette[i].b};
    }
    png_set_PLTE(e->png, e->info, plte, static_cast<int>(indexed->palette.size()));
  }
  png_set_filter(e->png, PNG_FILTER_TYPE_BASE, indexed ? PNG_FILTER_NONE : PNG_FILTER_SUB);
  png_set_compression_strategy(e->png, indexed ? 3 /* Z_RLE */ : 0 /* Z_DEFAULT_STRATEGY */);
  png_set_compression_level(e->png, 1);
  png_write_info(e->png, e->info);
  const std::size_t stride = (indexed ? 1 : 3) * static_cast<std::size_t>(image->width());
  const std::uint8_t* rows = indexed ? indexed->indices.data() : image->pixels().data();
  for (int y = 0; y < image->height(); ++y) {
    png_write_row(e->png, rows + stride * static_cast<std::size_t>(y));
  }
  png_write_end(e->png, nullptr);
  return true;
}

}  // namespace

std::string encode_png(const Image& image) {
  if (image.width() < 1 || image.height() < 1) throw InvalidInput("encode_png: empty image");
  auto e = std::make_unique<Encoder>();
  e->png = png_create_write_struct(PNG_LIBPNG_VER_STRING, e.get(), on_error, on_warning);
  if (e->png) e->info = png_create_info_struct(e->png);
  if (!e->png || !e->info) throw std::bad_alloc();
  e->bytes.reserve(image.pixels().size() / 8);
  Indexed indexed;
  const bool palette = index_colours(image, indexed);
  if (!encode_guarded(e.get(), &image, palette ? &indexed : nullptr)) throw InvalidInput(std::string("encode_png: ") + e->message);
  return std::move(e->bytes);
}

Image decode_png(std::string_view bytes) {
  png_image info{};
  info.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&info, bytes.data(), bytes.size())) {
    const std::string message = info.message;
    png_image_free(&info);
    throw InvalidInput("decode_png: " + message);
  }
  info.format = PNG_FORMAT_RGB;
  if (info.width < 1 || info.height < 1 || info.width > static_cast<png_uint_32>(config::max_image_side) ||
      info.height > static_cast<png_uint_32>(config::max_image_side)) {
    png_image_free(&info);
    throw InvalidInput("decode_png: image size out of range");
  }
  Image image(static_cast<int>(info.width), static_cast<int>(info.height));
  if (!png_image_finish_read(&info, nullptr, image.pixels().data(), 3 * image.width(), nullptr)) {
    const std::string message = info.message;
    png_image_free(&info);
    throw InvalidInput("decode_png: " + message);
  }
  return image;
}

void write_png(const std::string& path, const Image& image) {
  io::write_output(path, encode_png(image));
}

}  // namespace hovcov::render
