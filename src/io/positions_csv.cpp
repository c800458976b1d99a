// SPDX-License-Identifier: GPL-3.0-or-later
#include "hovcov/io/positions_csv.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <string_view>

#include "hovcov/io/error.hpp"

namespace hovcov::io {
namespace {

bool blank(char c) { return c == ' ' || c == '\t'; }

std::string_view trim(std::string_view s, std::size_t& offset) {
  std::size_t b = 0, e = s.size();
  while (b < e && blank(s[b])) ++b;
  while (e > b && blank(s[e - 1])) --e;
  offset = b;
  return s.substr(b, e - b);
}

std::string read_all(const std::filesystem::path& path) {
  // Only regular files: a device or fifo (/dev/zero) would never end.
  std::error_code ec;
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec))
    throw IoError(path.string(), "not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(path.string(), std::strerror(errno));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw IoError(path.string(), "read failed");
  return text;
}

}  // namespace

PositionsCsv read_positions_csv(const std::filesystem::path& path) {
  const std::string text = read_all(path);
  const std::string file = path.string();
  auto fail = [&](int line, std::size_t column, const std::string& message) -> void {
    throw ScenarioError(file, line, static_cast<int>(column) + 1, "agents.file: " + message);
  };
  PositionsCsv out;
  out.positions.reserve(text.size() / 24);
  out.lines.reserve(text.size() / 24);
  std::string_view rest(text);
  if (rest.starts_with("\xEF\xBB\xBF")) rest.remove_prefix(3);
  bool header = false;
  for (int line = 1; !rest.empty(); ++line) {
    const std::size_t end = rest.find('\n');
    std::string_view row = rest.substr(0, end);
    rest.remove_prefix(end == std::string_view::npos ? rest.size() : end + 1);
    if (row.ends_with('\r')) row.remove_suffix(1);
    std::size_t lead = 0;
    if (trim(row, lead).empty()) continue;
    const std::size_t comma = row.find(',');
    if (!header) {
      std::size_t a = 0, b = 0;
      if (comma == std::string_view::npos || trim(row.substr(0, comma), a) != "x" ||
          trim(row.substr(comma + 1), b) != "y")
        fail(line, 0, "the first line must be the header x,y (got '" + std::string(row.substr(0, 40)) + "')");
      header = true;
      continue;
    }
    if (comma == std::string_view::npos) fail(line, row.size(), "expected two fields x,y, found one");
    if (row.find(',', comma + 1) != std::string_view::npos)
      fail(line, row.find(',', comma + 1), "expected two fields x,y, found more");
    double xy[2];
    const std::string_view fields[2] = {row.substr(0, comma), row.substr(comma + 1)};
    const std::size_t starts[2] = {0, comma + 1};
    for (int f = 0; f < 2; ++f) {
      std::size_t off = 0;
      const std::string_view s = trim(fields[f], off);
      const std::size_t column = starts[f] + off;
      const char* name = f == 0 ? "x" : "y";
      if (s.empty()) fail(line, column, std::string(name) + " is empty");
      const auto r = std::from_chars(s.data(), s.data() + s.size(), xy[f]);
      if (r.ec == std::errc::result_out_of_range)
        fail(line, column, std::string(name) + " = '" + std::string(s) + "' is out of the range of a double");
      if (r.ec != std::errc() || r.ptr != s.data() + s.size())
        fail(line, column, std::string(name) + " = '" + std::string(s.substr(0, 40)) + "' is not a number");
      if (!std::isfinite(xy[f])) fail(line, column, std::string(name) + " = '" + std::string(s) + "' is not finite");
    }
    out.positions.emplace_back(xy[0], xy[1]);
    out.lines.push_back(line);
  }
  if (!header) fail(1, 0, "the file is empty (expected the header x,y and one agent per line)");
  if (out.positions.size() < 2)
    fail(out.lines.empty() ? 1 : out.lines.back(), 0,
         "need at least 2 agents (got " + std::to_string(out.positions.size()) + ")");
  return out;
}

}  // namespace hovcov::io
