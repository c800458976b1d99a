// SPDX-License-Identifier: GPL-3.0-or-later
// Tests of hovcov/render/image.hpp: PNG round trip, deterministic bytes, whole-or-nothing files.
#include "hovcov/render/image.hpp"

#include <gtest/gtest.h>
#include <tbb/global_control.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "hovcov/error.hpp"
#include "hovcov/io/error.hpp"

namespace hovcov::render {
namespace {

namespace fs = std::filesystem;

Image test_pattern(int w, int h) {
  Image im(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      im.set(x, y, {static_cast<std::uint8_t>(x * 7), static_cast<std::uint8_t>(y * 3),
                    static_cast<std::uint8_t>((x ^ y) & 0xff)});
    }
  }
  return im;
}

// The chunk types of a PNG byte string, in order.
std::vector<std::string> chunk_types(const std::string& png) {
  std::vector<std::string> types;
  std::size_t pos = 8;
  while (pos + 8 <= png.size()) {
    const auto byte = [&](std::size_t i) { return static_cast<std::uint32_t>(static_cast<unsigned char>(png[i])); };
    const std::uint32_t length = byte(pos) << 24 | byte(pos + 1) << 16 | byte(pos + 2) << 8 | byte(pos + 3);
    types.push_back(png.substr(pos + 4, 4));
    pos += 12 + length;
  }
  return types;
}

TEST(Image, FillAndAccess) {
  Image im(3, 2, {1, 2, 3});
  EXPECT_EQ(im.width(), 3);
  EXPECT_EQ(im.height(), 2);
  EXPECT_EQ(im.at(2, 1), (Rgb{1, 2, 3}));
  im.set(1, 0, {9, 8, 7});
  EXPECT_EQ(im.at(1, 0), (Rgb{9, 8, 7}));
  EXPECT_EQ(im.pixels().size(), 18u);
  EXPECT_THROW(Image(0, 5), InvalidInput);
  EXPECT_THROW(Image(5, 16385), InvalidInput);
}

TEST(Image, PngRoundTripIsExact) {
  const Image im = test_pattern(37, 23);
  const std::string png = encode_png(im);
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  const Image back = decode_png(png);
  ASSERT_EQ(back.width(), 37);
  ASSERT_EQ(back.height(), 23);
  EXPECT_EQ(back.pixels(), im.pixels());
}

TEST(Image, PngBytesAreDeterministicAndCarryNoTimeStamp) {
  const Image im = test_pattern(64, 64);
  const std::string a = encode_png(im);
  const std::string b = encode_png(test_pattern(64, 64));
  EXPECT_EQ(a, b);
  const auto types = chunk_types(a);
  ASSERT_FALSE(types.empty());
  EXPECT_EQ(types.front(), "IHDR");
  EXPECT_EQ(types.back(), "IEND");
  for (const auto& t : types) {
    EXPECT_NE(t, "tIME");
    EXPECT_NE(t, "tEXt");
  }
}

// The chunk of that type (its data), or "" if there is none.
std::string chunk(const std::string& png, const std::string& type) {
  std::size_t pos = 8;
  while (pos + 8 <= png.size()) {
    const auto byte = [&](std::size_t i) { return static_cast<std::uint32_t>(static_cast<unsigned char>(png[i])); };
    const std::uint32_t length = byte(pos) << 24 | byte(pos + 1) << 16 | byte(pos + 2) << 8 | byte(pos + 3);
    if (png.substr(pos + 4, 4) == type) return png.substr(pos + 8, length);
    pos += 12 + length;
  }
  return "";
}

// IHDR's colour type: 2 RGB, 3 palette.
int colour_type(const std::string& png) { return static_cast<unsigned char>(chunk(png, "IHDR").at(9)); }

// The palette a PNG of `im` should carry: each colour once (RGB bytes), in the order a
// row-by-row scan meets them.
std::string palette_in_scan_order(const Image& im) {
  std::string palette;
  for (int y = 0; y < im.height(); ++y)
    for (int x = 0; x < im.width(); ++x) {
      const Rgb c = im.at(x, y);
      const std::string rgb{static_cast<char>(c.r), static_cast<char>(c.g), static_cast<char>(c.b)};
      bool seen = false;
      for (std::size_t k = 0; k < palette.size() && !seen; k += 3) seen = palette.compare(k, 3, rgb) == 0;
      if (!seen) palette += rgb;
    }
  return palette;
}

// Runs of random length (1..40, so that both the short-run and the four-pixel paths and every
// alignment of a run's end are met, across row ends too) of `colours` distinct colours; every
// colour appears at least once.
Image runs_of(int w, int h, int colours, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> length(1, 40), pick(0, colours - 1);
  auto colour = [](int k) {
    return Rgb{static_cast<std::uint8_t>(k * 37), static_cast<std::uint8_t>(k / 7), static_cast<std::uint8_t>(255 - k)};
  };
  Image im(w, h);
  const int n = w * h;
  int i = 0;
  for (int k = 0; k < colours && i < n; ++k, ++i) im.set(i % w, i / w, colour(k));
  while (i < n) {
    const Rgb c = colour(pick(rng));
    for (int r = length(rng); r > 0 && i < n; --r, ++i) im.set(i % w, i / w, c);
  }
  return im;
}

TEST(Image, UpTo256ColoursAreAPaletteInOrderOfFirstAppearance) {
  for (const int colours : {1, 2, 79, 256}) {
    for (const auto& [w, h] : {std::pair{1, 1}, {1, 300}, {300, 1}, {97, 61}, {1024, 64}}) {
      if (w * h < colours) continue;
      SCOPED_TRACE(std::to_string(colours) + " colours, " + std::to_string(w) + "x" + std::to_string(h));
      const Image im = runs_of(w, h, colours, static_cast<unsigned>(w * 31 + h + colours));
      const std::string png = encode_png(im);
      EXPECT_EQ(colour_type(png), 3);
      EXPECT_EQ(decode_png(png).pixels(), im.pixels());
      // PLTE: each colour once, in the order a row-by-row scan meets them.
      const std::string expected = palette_in_scan_order(im);
      EXPECT_EQ(expected.size(), 3u * static_cast<unsigned>(colours));
      EXPECT_EQ(chunk(png, "PLTE"), expected);
      EXPECT_EQ(encode_png(im), png);
    }
  }
}

// encode_png compresses pieces of about 64 Ki pixels (whole rows) in parallel and merges their
// palettes: colours that first appear in later pieces, a union of pieces' palettes over 256
// colours (each piece has at most 256) and RGB images of many pieces; the same bytes with one
// thread as with all.
TEST(Image, PiecesGiveOnePaletteInScanOrderAndTheSameBytesForAnyThreadCount) {
  const int w = 512, h = 700;  // pieces of 128 rows: 6 of them
  auto striped = [&](int colours_per_band) {
    Image im(w, h);
    for (int y = 0; y < h; ++y) {
      const int band = y / 128;
      for (int x = 0; x < w; ++x) {
        // Each band brings colours_per_band new colours (band * 40 + k) and repeats colour 0.
        const int k = ((x / 5) + y) % (colours_per_band + 1);
        const int id = k == colours_per_band ? 0 : band * colours_per_band + k;
        im.set(x, y, {static_cast<std::uint8_t>(id), static_cast<std::uint8_t>(255 - id / 2), static_cast<std::uint8_t>(id * 3)});
      }
    }
    return im;
  };
  for (const int per_band : {40, 50}) {  // 6 * 40 = 240 colours: a palette; 6 * 50 = 300: RGB
    SCOPED_TRACE(std::to_string(per_band) + " new colours per band");
    const Image im = striped(per_band);
    const std::string png = encode_png(im);
    EXPECT_EQ(colour_type(png), per_band == 40 ? 3 : 2);
    EXPECT_EQ(decode_png(png).pixels(), im.pixels());
    if (per_band == 40) {
      const std::string expected = palette_in_scan_order(im);
      EXPECT_EQ(chunk(png, "PLTE"), expected);
    }
    std::string one_thread;
    {
      const tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
      one_thread = encode_png(im);
    }
    EXPECT_EQ(one_thread, png);
  }
  const Image rgb = test_pattern(1000, 300);  // RGB, 5 pieces
  const std::string png = encode_png(rgb);
  EXPECT_EQ(decode_png(png).pixels(), rgb.pixels());
  const tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
  EXPECT_EQ(encode_png(rgb), png);
}

TEST(Image, MoreThan256ColoursAreRgb) {
  const Image im = runs_of(97, 61, 257, 3);
  const std::string png = encode_png(im);
  EXPECT_EQ(colour_type(png), 2);
  EXPECT_EQ(chunk(png, "PLTE"), "");
  EXPECT_EQ(decode_png(png).pixels(), im.pixels());
  EXPECT_EQ(colour_type(encode_png(test_pattern(64, 64))), 2);
}

TEST(Image, DecodeRejectsGarbage) {
  EXPECT_THROW(decode_png("not a png"), InvalidInput);
  std::string truncated = encode_png(test_pattern(16, 16));
  truncated.resize(truncated.size() / 2);
  EXPECT_THROW(decode_png(truncated), InvalidInput);
}

class PngFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("hovcov_png_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(PngFile, WritesTheEncodedBytes) {
  const Image im = test_pattern(20, 10);
  const fs::path p = dir_ / "a.png";
  write_png(p.string(), im);
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_EQ(ss.str(), encode_png(im));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), {}), 1);
}

TEST_F(PngFile, UnwritableLeavesNothing) {
  const fs::path missing = dir_ / "missing" / "a.png";
  EXPECT_THROW(write_png(missing.string(), test_pattern(4, 4)), io::IoError);
  EXPECT_FALSE(fs::exists(missing.parent_path()));
  EXPECT_THROW(write_png(dir_.string(), test_pattern(4, 4)), io::IoError);  // a directory
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), {}), 0);
}

}  // namespace
}  // namespace hovcov::render
