// PNG through libpng, to and from memory (decoding by the simplified API); files are written by
// io::write_output so that a failure leaves no partial file.
#include "hovcov/render/image.hpp"

#include <png.h>

#include <cstdio>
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
  pixels_.resize(3 * static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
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

// Fixed settings, so the bytes depend on the pixels only: SUB filter on every row (no adaptive
// choice), which turns runs of flat colour into runs of zeros, and zlib level 1 (its fastest
// matcher). On the partition pictures this takes fewer instructions than zlib's RLE strategy
// and gives files of half the size (callgrind: 94M against 102M instructions, 78 kB against
// 146 kB, 100 cells; 163M against 189M, 516 kB against 964 kB, 10^4 cells), and is several
// times faster than the adaptive filter. No chunks but IHDR, IDAT, IEND.
bool encode_guarded(Encoder* e, const Image* image) {
  if (setjmp(png_jmpbuf(e->png))) return false;
  png_set_write_fn(e->png, e, on_write, on_flush);
  png_set_IHDR(e->png, e->info, static_cast<png_uint_32>(image->width()),
               static_cast<png_uint_32>(image->height()), 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_filter(e->png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
  png_set_compression_strategy(e->png, 0 /* Z_DEFAULT_STRATEGY */);
  png_set_compression_level(e->png, 1);
  png_write_info(e->png, e->info);
  const std::size_t stride = 3 * static_cast<std::size_t>(image->width());
  for (int y = 0; y < image->height(); ++y) {
    png_write_row(e->png, image->pixels().data() + stride * static_cast<std::size_t>(y));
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
  if (!encode_guarded(e.get(), &image)) throw InvalidInput(std::string("encode_png: ") + e->message);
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
