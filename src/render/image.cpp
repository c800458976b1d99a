// SPDX-License-Identifier: GPL-3.0-or-later
// PNG through libpng, to and from memory (decoding by the simplified API); files are written by
// io::write_output so that a failure leaves no partial file.
#include "hovcov/render/image.hpp"

#include <png.h>
#include <tbb/parallel_for.h>
#include <zlib.h>

#include <algorithm>
#include <array>
#include <atomic>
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

// The n RGB pixels from p as indices (to `index`) into their own palette (`palette`, in order of
// first appearance). False (and the outputs unspecified) if they have more than 256 colours. Pixels come in runs of one colour, so only a run's first
// pixel is looked up, in a small open-addressing table of the colours met so far; the run is
// then extended four pixels (12 bytes) at a time against the colour repeated four times, and one
// at a time at its end.
bool index_colours(const std::uint8_t* p, std::size_t n, std::vector<Rgb>& palette, std::uint8_t* index) {
  constexpr std::uint32_t empty = 0xffffffffu, slots = 1024;  // four times 256: short probes
  std::uint32_t key[slots], value[slots];
  std::fill(key, key + slots, empty);
  palette.clear();
  for (std::size_t i = 0; i < n;) {
    const std::uint8_t* q = p + 3 * i;
    const std::uint32_t c = std::uint32_t{q[0]} << 16 | std::uint32_t{q[1]} << 8 | q[2];
    std::uint32_t h = (c * 2654435761u) >> 22;  // the top 10 bits
    while (key[h] != empty && key[h] != c) h = (h + 1) & (slots - 1);
    if (key[h] == empty) {
      if (palette.size() == 256) return false;
      key[h] = c;
      value[h] = static_cast<std::uint32_t>(palette.size());
      palette.push_back({q[0], q[1], q[2]});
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

// The image data in independent pieces, compressed in parallel. A piece is a fixed number of
// whole rows (about 64 Ki pixels; a function of the image's width and height only), deflated as
// a raw stream of its own ending on a byte boundary (Z_SYNC_FLUSH; the last one Z_FINISH), so
// that the pieces concatenated are one valid deflate stream (as pigz does); each piece's Adler-32
// is combined in order into the zlib stream's. The same bytes for any thread count; a piece
// starts with an empty dictionary, which costs these pictures ~1% in size.
//
// Fixed settings, so the bytes depend on the pixels only; no chunks but IHDR, PLTE (palette
// images), IDAT, IEND. Callgrind, BM_EncodePng's 1024x1024 partition pictures of 82 and 9799
// cells (59 and 79 colours), measured through libpng's own single-stream writer:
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
// The palette is found per piece too (each piece's colours in order of first appearance, merged
// in piece order: the same palette as one pass over the image).
struct Piece {
  std::vector<Rgb> palette;  // the piece's colours in order of first appearance
  bool few_colours = false;  // at most 256 of them (the piece's indices are then valid)
  std::string deflated;      // raw deflate, byte-aligned end
  uLong adler = 1;           // Adler-32 of the piece's filtered bytes
  std::size_t length = 0;    // their number
};

// A thread's deflate state and buffers, kept from piece to piece and call to call: zlib's
// ~300 KiB of state allocated afresh for every piece cost more in page faults (system time)
// than the compression itself.
struct Deflater {
  z_stream z{};
  int strategy = -1;  // of the initialised stream; -1: none
  std::vector<std::uint8_t> filtered, out;
  Deflater() = default;
  Deflater(const Deflater&) = delete;
  Deflater& operator=(const Deflater&) = delete;
  ~Deflater() {
    if (strategy >= 0) deflateEnd(&z);
  }
};

// Deflates `length` filtered bytes in the thread's d.filtered into piece; false if zlib fails.
bool deflate_piece(Deflater& d, std::size_t length, bool palette, bool last, Piece& piece) {
  const int strategy = palette ? Z_RLE : Z_DEFAULT_STRATEGY;
  if (d.strategy != strategy) {
    if (d.strategy >= 0) deflateEnd(&d.z);
    d.z = z_stream{};
    d.strategy = -1;
    if (deflateInit2(&d.z, 1, Z_DEFLATED, -15, 8, strategy) != Z_OK) return false;
    d.strategy = strategy;
  } else if (deflateReset(&d.z) != Z_OK) {
    return false;
  }
  d.out.resize(deflateBound(&d.z, length) + 16);
  d.z.next_in = d.filtered.data();
  d.z.avail_in = static_cast<uInt>(length);
  d.z.next_out = d.out.data();
  d.z.avail_out = static_cast<uInt>(d.out.size());
  const int status = deflate(&d.z, last ? Z_FINISH : Z_SYNC_FLUSH);
  const bool ok = last ? status == Z_STREAM_END : status == Z_OK && d.z.avail_in == 0;
  piece.deflated.assign(reinterpret_cast<const char*>(d.out.data()), d.out.size() - d.z.avail_out);
  piece.adler = adler32(1L, d.filtered.data(), static_cast<uInt>(length));
  piece.length = length;
  return ok;
}

// libpng writes the signature, IHDR and PLTE, then the zlib stream as IDAT chunks and IEND
// (png_write_chunk: libpng frames them and computes their CRCs).
bool write_guarded(Encoder* e, const Image* image, const std::vector<Rgb>* palette, const std::string* zlib) {
  if (setjmp(png_jmpbuf(e->png))) return false;
  png_set_write_fn(e->png, e, on_write, on_flush);
  png_set_IHDR(e->png, e->info, static_cast<png_uint_32>(image->width()),
               static_cast<png_uint_32>(image->height()), 8,
               palette ? PNG_COLOR_TYPE_PALETTE : PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  if (palette) {
    png_color plte[256];
    for (std::size_t i = 0; i < palette->size(); ++i) plte[i] = {(*palette)[i].r, (*palette)[i].g, (*palette)[i].b};
    png_set_PLTE(e->png, e->info, plte, static_cast<int>(palette->size()));
  }
  png_write_info(e->png, e->info);
  constexpr std::size_t idat = std::size_t{1} << 20;  // bytes per IDAT chunk
  const auto* data = reinterpret_cast<png_const_bytep>(zlib->data());
  for (std::size_t at = 0; at < zlib->size(); at += idat) {
    png_write_chunk(e->png, reinterpret_cast<png_const_bytep>("IDAT"), data + at, std::min(idat, zlib->size() - at));
  }
  png_write_chunk(e->png, reinterpret_cast<png_const_bytep>("IEND"), nullptr, 0);
  return true;
}

}  // namespace

std::string encode_png(const Image& image) {
  if (image.width() < 1 || image.height() < 1) throw InvalidInput("encode_png: empty image");
  const int width = image.width(), height = image.height();
  const std::size_t w = static_cast<std::size_t>(width);
  constexpr std::size_t piece_bytes = 1 << 16;
  const int rows_per_piece = static_cast<int>(std::clamp<std::size_t>(piece_bytes / w, 1, static_cast<std::size_t>(height)));
  const int pieces = (height + rows_per_piece - 1) / rows_per_piece;
  std::vector<Piece> piece(static_cast<std::size_t>(pieces));
  const std::uint8_t* rgb = image.pixels().data();
  auto rows_of = [&](int k) { return std::pair{k * rows_per_piece, std::min(height, (k + 1) * rows_per_piece)}; };

  // Each piece's colours (its indices into the image's buffer), then the image's palette: the
  // pieces' in order, each colour once.
  std::vector<std::uint8_t> indices(w * static_cast<std::size_t>(height));
  tbb::parallel_for(0, pieces, [&](int k) {
    const auto [y0, y1] = rows_of(k);
    Piece& p = piece[static_cast<std::size_t>(k)];
    const std::size_t first = w * static_cast<std::size_t>(y0);
    p.few_colours = index_colours(rgb + 3 * first, w * static_cast<std::size_t>(y1 - y0), p.palette, indices.data() + first);
  });
  std::vector<Rgb> palette;
  std::vector<std::array<std::uint8_t, 256>> to_global(static_cast<std::size_t>(pieces));
  bool indexed = true;
  for (std::size_t k = 0; k < piece.size() && indexed; ++k) {
    indexed = piece[k].few_colours;
    for (std::size_t i = 0; i < piece[k].palette.size() && indexed; ++i) {
      const Rgb c = piece[k].palette[i];
      auto same = [c](const Rgb& d) { return d.r == c.r && d.g == c.g && d.b == c.b; };
      const auto it = std::find_if(palette.begin(), palette.end(), same);
      if (it == palette.end() && palette.size() == 256) indexed = false;
      if (!indexed) break;
      to_global[k][i] = static_cast<std::uint8_t>(it - palette.begin());
      if (it == palette.end()) palette.push_back(c);
    }
  }

  // Filtered rows (a filter byte, then the row), deflated, piece by piece.
  static thread_local Deflater deflater;
  std::atomic<bool> failed{false};
  tbb::parallel_for(0, pieces, [&](int k) {
    const auto [y0, y1] = rows_of(k);
    Piece& p = piece[static_cast<std::size_t>(k)];
    const std::size_t stride = indexed ? w : 3 * w;
    Deflater& d = deflater;
    const std::size_t length = (stride + 1) * static_cast<std::size_t>(y1 - y0);
    if (d.filtered.size() < length) d.filtered.resize(length);
    std::uint8_t* out = d.filtered.data();
    for (int y = y0; y < y1; ++y) {
      if (indexed) {
        *out++ = 0;  // None
        const std::uint8_t* local = indices.data() + w * static_cast<std::size_t>(y);
        const std::uint8_t* map = to_global[static_cast<std::size_t>(k)].data();
        for (std::size_t x = 0; x < w; ++x) out[x] = map[local[x]];
      } else {
        *out++ = 1;  // Sub: each byte less the byte of the pixel to its left
        const std::uint8_t* row = rgb + stride * static_cast<std::size_t>(y);
        for (std::size_t i = 0; i < stride; ++i) out[i] = static_cast<std::uint8_t>(row[i] - (i >= 3 ? row[i - 3] : 0));
      }
      out += stride;
    }
    if (!deflate_piece(d, length, indexed, k + 1 == pieces, p)) failed = true;
  });
  if (failed) throw InvalidInput("encode_png: zlib cannot compress the image");

  std::string zlib;
  std::size_t total = 6;
  for (const Piece& p : piece) total += p.deflated.size();
  zlib.reserve(total);
  zlib.append("\x78\x01", 2);  // deflate, 32 KiB window, fastest level (FCHECK: 0x7801 % 31 == 0)
  uLong adler = 1;
  for (const Piece& p : piece) {
    zlib.append(p.deflated);
    adler = adler32_combine(adler, p.adler, static_cast<z_off_t>(p.length));
  }
  for (int shift = 24; shift >= 0; shift -= 8) zlib.push_back(static_cast<char>((adler >> shift) & 0xff));

  auto e = std::make_unique<Encoder>();
  e->png = png_create_write_struct(PNG_LIBPNG_VER_STRING, e.get(), on_error, on_warning);
  if (e->png) e->info = png_create_info_struct(e->png);
  if (!e->png || !e->info) throw std::bad_alloc();
  e->bytes.reserve(zlib.size() + 1024);
  if (!write_guarded(e.get(), &image, indexed ? &palette : nullptr, &zlib)) {
    throw InvalidInput(std::string("encode_png: ") + e->message);
  }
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
