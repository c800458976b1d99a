// SPDX-License-Identifier: GPL-3.0-or-later
// PGM (netpbm) P2 and P5: "P2|P5", whitespace/comments, width, height, maxval, one whitespace
// (P5), then the samples (P5: 1 byte each if maxval < 256, else 2 bytes big-endian).
#include <cctype>
#include <string>

#include "hovcov/density/grey_image.hpp"

namespace hovcov {
namespace {

class Cursor {
 public:
  Cursor(const std::vector<unsigned char>& b, const std::filesystem::path& p) : bytes_(b), path_(p) {}

  void skip_space_and_comments() {
    while (pos_ < bytes_.size()) {
      if (bytes_[pos_] == '#') {
        while (pos_ < bytes_.size() && bytes_[pos_] != '\n' && bytes_[pos_] != '\r') ++pos_;
      } else if (std::isspace(bytes_[pos_])) {
        ++pos_;
      } else {
        break;
      }
    }
  }
  /// A decimal integer <= limit, after whitespace/comments.
  std::uint64_t integer(const char* what, std::uint64_t limit) {
    skip_space_and_comments();
    if (pos_ >= bytes_.size()) fail(std::string("truncated: missing ") + what);
    if (!std::isdigit(bytes_[pos_])) fail(std::string("corrupt: ") + what + " is not a number");
    std::uint64_t v = 0;
    while (pos_ < bytes_.size() && std::isdigit(bytes_[pos_])) {
      v = v * 10 + (bytes_[pos_++] - '0');
      if (v > limit) fail(std::string(what) + " exceeds " + std::to_string(limit));
    }
    if (pos_ < bytes_.size() && !std::isspace(bytes_[pos_]) && bytes_[pos_] != '#')
      fail(std::string("corrupt: ") + what + " is followed by '" + char(bytes_[pos_]) + "'");
    return v;
  }
  [[noreturn]] void fail(const std::string& m) const {
    throw InvalidInput(detail::image_error(path_, m));
  }
  std::size_t pos_ = 0;
  const std::vector<unsigned char>& bytes_;

 private:
  const std::filesystem::path& path_;
};

}  // namespace

GreyImage read_pgm(const std::filesystem::path& path) {
  const std::vector<unsigned char> bytes = detail::read_file_bytes(path);
  Cursor in(bytes, path);
  if (bytes.size() < 2 || bytes[0] != 'P' || (bytes[1] != '2' && bytes[1] != '5'))
    in.fail("not a PGM file (magic P2 or P5 expected)");
  const bool binary = bytes[1] == '5';
  in.pos_ = 2;
  if (in.pos_ < bytes.size() && !std::isspace(bytes[in.pos_]) && bytes[in.pos_] != '#')
    in.fail("corrupt: bad magic");
  const auto max_pixels = static_cast<std::uint64_t>(config::raster_max_pixels);
  GreyImage image;
  const auto width = in.integer("width", max_pixels);
  const auto height = in.integer("height", max_pixels);
  const auto maxval = in.integer("maxval", 65535);
  if (width == 0 || height == 0)
    in.fail("has no pixels (" + std::to_string(width) + " by " + std::to_string(height) + ")");
  if (width * height > max_pixels)
    in.fail("too large: " + std::to_string(width) + " by " + std::to_string(height));
  if (maxval == 0) in.fail("maxval 0 is out of range 1..65535");
  image.width = static_cast<int>(width);
  image.height = static_cast<int>(height);
  image.maxval = static_cast<std::uint32_t>(maxval);
  const std::size_t count = width * height;
  image.samples.resize(count);
  auto check = [&](std::uint64_t v, std::size_t i) {
    if (v > maxval)
      in.fail("sample " + std::to_string(v) + " at row " + std::to_string(i / width) + ", column " +
              std::to_string(i % width) + " exceeds maxval " + std::to_string(maxval));
    return static_cast<std::uint16_t>(v);
  };
  if (binary) {
    // Exactly one whitespace byte separates maxval from the samples.
    if (in.pos_ >= bytes.size()) in.fail("truncated: no pixel data");
    ++in.pos_;
    const std::size_t bps = maxval < 256 ? 1 : 2;
    if (bytes.size() - in.pos_ < count * bps)
      in.fail("truncated: " + std::to_string(bytes.size() - in.pos_) + " bytes of pixel data, " +
              std::to_string(count * bps) + " expected");
    const unsigned char* p = bytes.data() + in.pos_;
    for (std::size_t i = 0; i < count; ++i)
      image.samples[i] = check(bps == 1 ? p[i] : (std::uint64_t{p[2 * i]} << 8) | p[2 * i + 1], i);
  } else {
    for (std::size_t i = 0; i < count; ++i) image.samples[i] = check(in.integer("sample", 1u << 20), i);
  }
  return image;
}

}  // namespace hovcov
