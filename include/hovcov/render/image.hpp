// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Image: an 8-bit RGB raster (row 0 at the top), and its PNG encoding and decoding.
///
/// PNG bytes are a function of the pixels only: no time, text or gamma chunks, a palette in the
/// order the colours first appear, fixed filter and zlib settings, so the same image always
/// encodes to the same bytes.
///
/// Thread-safety: an Image is a plain value (const member functions may be called concurrently,
/// a non-const one needs exclusive access); the free functions share no state (encode_png keeps
/// a zlib stream and its buffers per thread, for reuse) and may be called from any number of
/// threads at once.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace hovcov::render {

/// An opaque 8-bit sRGB colour.
struct Rgb {
  std::uint8_t r = 0;  ///< red, 0..255
  std::uint8_t g = 0;  ///< green, 0..255
  std::uint8_t b = 0;  ///< blue, 0..255
  /// Equal when all three channels are.
  friend bool operator==(const Rgb&, const Rgb&) = default;
};

/// height() rows by width() columns of Rgb, row-major, row 0 at the top. Pixel (x, y) covers
/// [x, x+1] x [y, y+1] in pixel coordinates (x to the right, y down).
class Image {
 public:
  /// An empty image (0 x 0), only to be assigned to.
  Image() = default;
  /// @param width   columns, 1..16384 (`config::max_image_side`).
  /// @param height  rows, 1..16384.
  /// @param fill    the colour of every pixel.
  /// @throws InvalidInput  for width or height outside 1..16384.
  Image(int width, int height, Rgb fill = {255, 255, 255});

  /// @return the number of columns.
  int width() const { return width_; }
  /// @return the number of rows.
  int height() const { return height_; }
  /// @param x  column, 0 <= x < width() (not checked).
  /// @param y  row, 0 <= y < height() (not checked).
  /// @return the pixel in column x, row y.
  Rgb at(int x, int y) const {
    const std::size_t i = 3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) +
                               static_cast<std::size_t>(x));
    return {pixels_[i], pixels_[i + 1], pixels_[i + 2]};
  }
  /// Sets the pixel in column x, row y (0-based, not checked) to c.
  /// @param x  column, 0 <= x < width().
  /// @param y  row, 0 <= y < height().
  /// @param c  the new colour.
  void set(int x, int y, Rgb c) {
    const std::size_t i = 3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) +
                               static_cast<std::size_t>(x));
    pixels_[i] = c.r;
    pixels_[i + 1] = c.g;
    pixels_[i + 2] = c.b;
  }
  /// @return height() * width() * 3 bytes: R, G, B of each pixel, rows top to bottom.
  const std::vector<std::uint8_t>& pixels() const { return pixels_; }
  /// @return the same bytes, writable (their number must stay height() * width() * 3).
  std::vector<std::uint8_t>& pixels() { return pixels_; }

 private:
  int width_ = 0;
  int height_ = 0;
  std::vector<std::uint8_t> pixels_;
};

/// The image as the bytes of a PNG file, non-interlaced, lossless: for at most 256 distinct
/// colours 8-bit palette indices (palette in order of first appearance, rows unfiltered, zlib's
/// RLE strategy), otherwise 8-bit RGB (SUB filter on every row, zlib level 1); compressed in
/// pieces of whole rows in parallel (oneTBB) into one zlib stream; deterministic, the same
/// bytes for any thread count (see the file comment and src/render/image.cpp).
/// @param image  at least 1 x 1.
/// @return the PNG file's bytes.
/// @throws InvalidInput  for an empty image or if libpng fails.  @throws std::bad_alloc  out of memory.
std::string encode_png(const Image& image);

/// Decodes PNG bytes of any colour type and depth to 8-bit RGB (alpha dropped, composited on
/// nothing).
/// @param bytes  a whole PNG file.
/// @return the image.
/// @throws InvalidInput  if the bytes are not a valid PNG or its sides exceed 16384.
Image decode_png(std::string_view bytes);

/// Writes the image as PNG (encode_png) to `path`, whole or not at all (`io::write_output`: a
/// temporary file in the same directory, then rename).
/// @param path   the file; its directory must exist.
/// @param image  at least 1 x 1.
/// @throws io::IoError  the file cannot be written; nothing is left behind.
/// @throws InvalidInput  as encode_png.
void write_png(const std::string& path, const Image& image);

}  // namespace hovcov::render
