// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Reading greyscale images for raster densities: PGM (P2 ASCII, P5 binary; 8 or 16 bit) and
/// greyscale PNG (bit depth 1, 2, 4, 8 expanded to 8 bit; 16 bit).
///
/// In: a path. Out: `GreyImage`, rows top to bottom, `maxval` the PGM's maxval, 255 or 65535
/// for PNG. The format is told by the file's first bytes, not by its extension.
/// Thread-safety: the readers share no state; concurrent calls are independent.
/// Errors always name the path:
///   - `FileReadError` (an `InvalidInput`) when the file cannot be opened or read;
///   - `InvalidInput` for content that is not a supported image: unknown magic, corrupt or
///     truncated header or pixel data, a sample above maxval, maxval outside 1..65535, zero or
///     more than `config::raster_max_pixels` pixels, a colour or grey+alpha PNG.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "hovcov/error.hpp"

namespace hovcov {

namespace config {
/// Largest image (width * height) a raster density accepts.
inline constexpr std::int64_t raster_max_pixels = std::int64_t{1} << 28;
}  // namespace config

/// The file could not be opened or read (as opposed to holding a bad image).
class FileReadError : public InvalidInput {
 public:
  /// @param[in] path     the file that could not be read
  /// @param[in] message  the whole `what()` text (it names the path)
  FileReadError(const std::filesystem::path& path, const std::string& message)
      : InvalidInput(message), path_(path) {}
  /// The file that could not be read.
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

/// A greyscale image: `height` rows of `width` samples, row 0 at the top.
struct GreyImage {
  int width = 0;                       ///< columns
  int height = 0;                      ///< rows
  std::uint32_t maxval = 255;          ///< the white level: phi = sample / maxval
  std::vector<std::uint16_t> samples;  ///< height*width, samples[row * width + col]
};

/// PGM or PNG, by content. @throws FileReadError, InvalidInput (see the file comment)
GreyImage read_grey_image(const std::filesystem::path& path);
/// PGM P2 or P5. @throws FileReadError, InvalidInput (see the file comment)
GreyImage read_pgm(const std::filesystem::path& path);
/// Greyscale PNG (libpng). @throws FileReadError, InvalidInput (see the file comment)
GreyImage read_png(const std::filesystem::path& path);

namespace detail {
/// The whole file as bytes; throws FileReadError.
std::vector<unsigned char> read_file_bytes(const std::filesystem::path& path);
/// "image 'PATH': " + message, the common error prefix.
std::string image_error(const std::filesystem::path& path, const std::string& message);
}  // namespace detail

}  // namespace hovcov
