// SPDX-License-Identifier: GPL-3.0-or-later
#include "hovcov/density/grey_image.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>

namespace hovcov {
namespace detail {

std::string image_error(const std::filesystem::path& path, const std::string& message) {
  return "image '" + path.string() + "': " + message;
}

std::vector<unsigned char> read_file_bytes(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw FileReadError(path, image_error(path, "is a directory"));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileReadError(path, image_error(path, std::string("cannot open: ") + std::strerror(errno)));
  std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw FileReadError(path, image_error(path, "read error"));
  return bytes;
}

}  // namespace detail

GreyImage read_grey_image(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw FileReadError(path, detail::image_error(path, "is a directory"));
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    detail::read_file_bytes(path);  // throws with the reason
  }
  unsigned char magic[8] = {};
  in.read(reinterpret_cast<char*>(magic), 8);
  const auto got = in.gcount();
  static const unsigned char png_magic[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (got == 8 && std::memcmp(magic, png_magic, 8) == 0) return read_png(path);
  if (got >= 2 && magic[0] == 'P' && (magic[1] == '2' || magic[1] == '5')) return read_pgm(path);
  if (got == 0) throw InvalidInput(detail::image_error(path, "empty file"));
  throw InvalidInput(detail::image_error(path, "not a PGM (P2/P5) or PNG image"));
}

}  // namespace hovcov
