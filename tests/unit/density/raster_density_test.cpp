// SPDX-License-Identifier: GPL-3.0-or-later
// Raster densities from PGM and PNG files written here with known pixels.
#include "hovcov/density/raster_density.hpp"

#include <csetjmp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <png.h>

#include "hovcov/error.hpp"
#include "hovcov/quadrature/raster_clipping.hpp"

namespace hovcov {
namespace {

namespace fs = std::filesystem;

class RasterFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("hovcov_raster_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write(const std::string& name, const std::string& bytes) {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << bytes;
    return p;
  }
  // Greyscale (or RGB when colour) PNG through libpng; samples row-major, row 0 first.
  fs::path write_png(const std::string& name, int w, int h, int depth, const std::vector<int>& samples,
                     bool colour = false) {
    const fs::path p = dir_ / name;
    std::FILE* f = std::fopen(p.c_str(), "wb");
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png_create_info_struct(png);
    if (setjmp(png_jmpbuf(png))) std::abort();
    png_init_io(png, f);
    png_set_IHDR(png, info, w, h, depth, colour ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_GRAY,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    const int channels = colour ? 3 : 1, bytes = depth == 16 ? 2 : 1;
    std::vector<unsigned char> row(static_cast<std::size_t>(w * channels * bytes));
    for (int r = 0; r < h; ++r) {
      for (int c = 0; c < w; ++c)
        for (int ch = 0; ch < channels; ++ch) {
          const int v = samples[static_cast<std::size_t>(r * w + c)];
          const std::size_t at = static_cast<std::size_t>((c * channels + ch) * bytes);
          if (bytes == 2) {
            row[at] = static_cast<unsigned char>(v >> 8);
            row[at + 1] = static_cast<unsigned char>(v & 0xff);
          } else {
            row[at] = static_cast<unsigned char>(v);
          }
        }
      png_write_row(png, row.data());
    }
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    std::fclose(f);
    return p;
  }
  template <class F>
  void expect_error(F&& f, const std::string& needle, const fs::path& path) {
    try {
      f();
      ADD_FAILURE() << "no exception for " << needle;
    } catch (const InvalidInput& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(needle), std::string::npos) << what;
      EXPECT_NE(what.find(path.string()), std::string::npos) << what;
    }
  }
  fs::path dir_;
};

// 3 columns by 2 rows: row 0 (top) = 0 51 102, row 1 = 153 204 255, maxval 255.
const std::vector<int> pixels{0, 51, 102, 153, 204, 255};

void expect_layout(const RasterDensity& d, double maxval_scale) {
  // Bounds [0,3] x [0,2]: pixel (row r, col c) is x in [c, c+1], y in [1-r, 2-r].
  EXPECT_NEAR(d.value({0.5, 1.5}), 0.0, 1e-15);
  EXPECT_NEAR(d.value({1.5, 1.5}), 0.2 * maxval_scale, 1e-15);
  EXPECT_NEAR(d.value({2.5, 1.5}), 0.4 * maxval_scale, 1e-15);
  EXPECT_NEAR(d.value({0.5, 0.5}), 0.6 * maxval_scale, 1e-15);
  EXPECT_NEAR(d.value({1.5, 0.5}), 0.8 * maxval_scale, 1e-15);
  EXPECT_NEAR(d.value({2.5, 0.5}), 1.0 * maxval_scale, 1e-15);
  EXPECT_EQ(d.value({3.5, 0.5}), 0.0);
  EXPECT_EQ(d.value({1.5, -0.1}), 0.0);
  EXPECT_NEAR(d.value({3.0, 0.0}), 1.0 * maxval_scale, 1e-15);  // corner belongs to the last pixel
  ASSERT_NE(d.raster_grid(), nullptr);
  EXPECT_EQ(d.raster_grid()->width, 3);
  EXPECT_EQ(d.raster_grid()->height, 2);
}

TEST_F(RasterFiles, AsciiPgmWithComments) {
  const auto p = write("a.pgm", "P2\n# a comment\n3 2\n# another\n255\n0 51 102\n153 204 255\n");
  expect_layout(RasterDensity::from_file(p, {0, 0}, {3, 2}), 1.0);
}

TEST_F(RasterFiles, BinaryPgm8And16Bit) {
  std::string p5 = "P5\n3 2\n255\n";
  for (int v : pixels) p5 += static_cast<char>(v);
  expect_layout(RasterDensity::from_file(write("b.pgm", p5), {0, 0}, {3, 2}), 1.0);
  // 16 bit, maxval 1000: samples 0 100 200 300 400 500 -> 0 .. 0.5.
  std::string p16 = "P5 3 2 1000\n";
  for (int v : {0, 100, 200, 300, 400, 500}) {
    p16 += static_cast<char>(v >> 8);
    p16 += static_cast<char>(v & 0xff);
  }
  expect_layout(RasterDensity::from_file(write("c.pgm", p16), {0, 0}, {3, 2}), 0.5);
}

TEST_F(RasterFiles, Png8And16Bit) {
  expect_layout(RasterDensity::from_file(write_png("a.png", 3, 2, 8, pixels), {0, 0}, {3, 2}), 1.0);
  std::vector<int> wide;
  for (int v : pixels) wide.push_back(v * 257);  // 255 -> 65535
  expect_layout(RasterDensity::from_file(write_png("b.png", 3, 2, 16, wide), {0, 0}, {3, 2}), 1.0);
}

TEST_F(RasterFiles, HandComputedIntegrals) {
  // 2 x 2 PGM over [0,2]^2: row 0 = 153 255 (0.6, 1.0), row 1 = 51 102 (0.2, 0.4).
  // Triangle (0,0),(2,0),(0,2): full bottom-left pixel, half of the bottom-right and top-left.
  const auto p = write("d.pgm", "P2 2 2 255 153 255 51 102");
  const auto d = RasterDensity::from_file(p, {0, 0}, {2, 2});
  const auto m = raster_moments(*d.raster_grid(), {{0, 0}, {2, 0}, {0, 2}});
  EXPECT_NEAR(m.area, 0.2 + 0.4 * 0.5 + 0.6 * 0.5, 1e-15);            // mass 0.7
  EXPECT_NEAR(m.first.x(), 0.2 * 0.5 + 0.4 * 2.0 / 3 + 0.6 / 6, 1e-15);  // 0.4667
  // Over the whole bounds: mass = sum of pixels (area 1 each) = 2.2.
  EXPECT_NEAR(raster_moments(d.grid(), {{0, 0}, {2, 0}, {2, 2}, {0, 2}}).area, 2.2, 1e-15);
}

TEST_F(RasterFiles, ConstantRasterEqualsUniformDensity) {
  const auto p = write("e.pgm", "P2 4 3 10 5 5 5 5 5 5 5 5 5 5 5 5");
  const auto d = RasterDensity::from_file(p, {-1, -1}, {1, 1});
  const Points poly{{-0.8, -0.3}, {0.2, -0.9}, {0.9, 0.4}, {-0.1, 0.85}};
  const auto exact = polygon_moments(poly);
  const auto got = raster_moments(d.grid(), poly);
  EXPECT_NEAR(got.area, 0.5 * exact.area, 1e-15);
  EXPECT_NEAR(got.first.y(), 0.5 * exact.first.y(), 1e-15);
  EXPECT_NEAR(got.yy, 0.5 * exact.yy, 1e-15);
}

TEST_F(RasterFiles, FileErrorsNameThePath) {
  const fs::path missing = dir_ / "missing.pgm";
  expect_error([&] { RasterDensity::from_file(missing, {0, 0}, {1, 1}); }, "cannot open", missing);
  EXPECT_THROW(RasterDensity::from_file(missing, {0, 0}, {1, 1}), FileReadError);
  auto load = [&](const fs::path& p) { return [p] { RasterDensity::from_file(p, {0, 0}, {1, 1}); }; };
  fs::path p = write("magic.pgm", "P7 1 1 255 0");
  expect_error(load(p), "not a PGM", p);
  p = write("empty.pgm", "");
  expect_error(load(p), "empty", p);
  p = write("trunc5.pgm", std::string("P5 3 2 255\n") + "abc");
  expect_error(load(p), "truncated", p);
  p = write("trunc2.pgm", "P2 3 2 255 1 2 3 4");
  expect_error(load(p), "truncated", p);
  p = write("header.pgm", "P2 3");
  expect_error(load(p), "truncated", p);
  p = write("big.pgm", "P2 1 2 10 3 11");
  expect_error(load(p), "exceeds maxval", p);
  p = write("maxval.pgm", "P2 1 1 0 0");
  expect_error(load(p), "maxval 0", p);
  p = write("maxval2.pgm", "P2 1 1 70000 0");
  expect_error(load(p), "maxval", p);
  p = write("word.pgm", "P2 1 x 255 0");
  expect_error(load(p), "not a number", p);
  p = write("zero.pgm", "P2 2 1 255 0 0");
  expect_error(load(p), "every pixel is zero", p);
  p = write("nopix.pgm", "P2 0 3 255");
  expect_error(load(p), "no pixels", p);
  // PNG: colour, truncated, corrupt.
  p = write_png("colour.png", 2, 2, 8, {1, 2, 3, 4}, true);
  expect_error(load(p), "colour type", p);
  const fs::path good = write_png("good.png", 40, 40, 8, std::vector<int>(1600, 7));
  std::ifstream in(good, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  p = write("trunc.png", bytes.substr(0, bytes.size() / 2));
  expect_error(load(p), "PNG", p);
  std::string flipped = bytes;
  for (std::size_t i = 40; i < flipped.size() - 20; i += 7) flipped[i] = static_cast<char>(~flipped[i]);
  p = write("corrupt.png", flipped);
  expect_error(load(p), "PNG", p);
  expect_error([&] { RasterDensity::from_file(dir_, {0, 0}, {1, 1}); }, "directory", dir_);
}

TEST_F(RasterFiles, BadBoundsNameThePath) {
  const auto p = write("f.pgm", "P2 1 1 255 9");
  expect_error([&] { RasterDensity::from_file(p, {0, 0}, {0, 1}); }, "bounds", p);
  expect_error([&] { RasterDensity::from_file(p, {1, 0}, {0, 1}); }, "bounds", p);
  expect_error([&] { RasterDensity::from_file(p, {0, std::nan("")}, {1, 1}); }, "bounds", p);
}

TEST(RasterDensity, GridValidation) {
  RasterGrid g;
  g.width = 2;
  g.height = 1;
  g.lower = {0, 0};
  g.upper = {1, 1};
  g.values = {0.5, -0.1};
  EXPECT_THROW(RasterDensity{g}, InvalidInput);
  g.values = {0.5};
  EXPECT_THROW(RasterDensity{g}, InvalidInput);
  g.values = {0.5, std::nan("")};
  EXPECT_THROW(RasterDensity{g}, InvalidInput);
  g.values = {0.5, 2.0};
  const RasterDensity d(g);
  EXPECT_EQ(d.value({0.75, 0.5}), 2.0);
  EXPECT_FALSE(d.is_uniform());
}

}  // namespace
}  // namespace hovcov
