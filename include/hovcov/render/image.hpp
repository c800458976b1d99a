#pragma once
/// @file
/// Image: an 8-bit RGB raster (row 0 at the top), and its PNG encoding.
///
/// PNG bytes are a function of the pixels only: no time, text or gamma chunks, fixed zlib
/// settings, so the same image always encodes to the same bytes.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace hovcov::render {

/// An opaque 8-bit sRGB colour.
struct Rgb {
  std::uint8_t r = 0;
  std::uint8_t g = 0;
  std::uint8_t b = 0;
  friend bool operator==(const Rgb&, const Rgb&) = default;
};

/// #height rows by #width columns of Rgb, row-major, row 0 at the top. Pixel (x, y) covers
/// [x, x+1] x [y, y+1] in pixel coordinates (x to the right, y down).
class Image {
 public:
  Image() = default;
  /// @throws InvalidInput  for width or height outside 1..16384.
  Image(int width, int height, Rgb fill = {255, 255, 255});

  int width() const { return width_; }
  int height() const { return height_; }
  /// Pixel in column x, row y (0-based, no bounds check).
  Rgb at(int x, int y) const {
    const std::size_t i = 3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) +
                               static_cast<std::size_t>(x));
    return {pixels_[i], pixels_[i + 1], pixels_[i + 2]};
  }
  void set(int x, int y, Rgb c) {
    const std::size_t i = 3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) +
                               static_cast<std::size_t>(x));
    pixels_[i] = c.r;
    pixels_[i + 1] = c.g;
    pixels_[i + 2] = c.b;
  }
  /// #height*#width*3 bytes, R G B per pixel.
  const std::vector<std::uint8_t>& pixels() const { return pixels_; }
  std::vector<std::uint8_t>& pixels() { return pixels_; }

 private:
  int width_ = 0;
  int height_ = 0;
  std::vector<std::uint8_t> pixels_;
};

/// The image as a PNG file's bytes (8-bit RGB, non-interlaced). Deterministic (see file comment).
std::string encode_png(const Image& image);

/// Decodes PNG bytes of any colour type to RGB (alpha dropped, composited on nothing).
/// @throws InvalidInput  if the bytes are not a valid PNG.
Image decode_png(std::string_view bytes);

/// Writes the image as PNG to `path`, whole or not at all (`io::write_output`: a temporary file
/// in the same directory, then rename).
/// @throws io::IoError  the file cannot be written; nothing is left behind.
void write_png(const std::string& path, const Image& image);

}  // namespace hovcov::render
