// SPDX-License-Identifier: GPL-3.0-or-later
#include "hovcov/io/text_buffer.hpp"

#include <cmath>
#include <cstring>

#include "hovcov/error.hpp"

namespace hovcov::io {
namespace {

constexpr int kMinExp = -4, kMaxExp = 15;  // nlohmann::json's layout (printf %g-like)

// Writes v (finite, > 0) into buf in the layout of the file comment; returns the end.
char* layout(char* buf, double v) {
  // Shortest digits: to_chars in scientific form gives d[.ddd]e±XX.
  char sci[40];
  const auto r = std::to_chars(sci, sci + sizeof sci, v, std::chars_format::scientific);
  const char* e = static_cast<const char*>(std::memchr(sci, 'e', static_cast<std::size_t>(r.ptr - sci)));
  char digits[24];
  int k = 0;
  for (const char* p = sci; p < e; ++p)
    if (*p != '.') digits[k++] = *p;
  int exp10 = 0;
  std::from_chars(e + (e[1] == '+' ? 2 : 1), r.ptr, exp10);
  const int n = exp10 + 1;  // the decimal point sits after digit n
  if (k <= n && n <= kMaxExp) {  // digits000.0
    std::memcpy(buf, digits, static_cast<std::size_t>(k));
    std::memset(buf + k, '0', static_cast<std::size_t>(n - k));
    buf[n] = '.';
    buf[n + 1] = '0';
    return buf + n + 2;
  }
  if (0 < n && n <= kMaxExp) {  // dig.its
    std::memcpy(buf, digits, static_cast<std::size_t>(n));
    buf[n] = '.';
    std::memcpy(buf + n + 1, digits + n, static_cast<std::size_t>(k - n));
    return buf + k + 1;
  }
  if (kMinExp < n && n <= 0) {  // 0.000digits
    buf[0] = '0';
    buf[1] = '.';
    std::memset(buf + 2, '0', static_cast<std::size_t>(-n));
    std::memcpy(buf + 2 - n, digits, static_cast<std::size_t>(k));
    return buf + 2 - n + k;
  }
  char* p = buf;  // d.igitse+XX
  *p++ = digits[0];
  if (k > 1) {
    *p++ = '.';
    std::memcpy(p, digits + 1, static_cast<std::size_t>(k - 1));
    p += k - 1;
  }
  *p++ = 'e';
  int x = n - 1;
  *p++ = x < 0 ? '-' : '+';
  x = x < 0 ? -x : x;
  if (x >= 100) *p++ = static_cast<char>('0' + x / 100);
  *p++ = static_cast<char>('0' + (x / 10) % 10);
  *p++ = static_cast<char>('0' + x % 10);
  return p;
}

}  // namespace

TextBuffer& TextBuffer::integer(long long v) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  text_.append(buf, r.ptr);
  return *this;
}

TextBuffer& TextBuffer::plain_number(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  text_.append(buf, r.ptr);
  return *this;
}

TextBuffer& TextBuffer::number(double v, std::string_view what) {
  if (!std::isfinite(v)) throw InvalidInput(std::string(what) + " is not finite");
  char buf[48];
  char* p = buf;
  if (v == 0) {
    text_.append("0.0");
    return *this;
  }
  if (v < 0) {
    *p++ = '-';
    v = -v;
  }
  p = layout(p, v);
  text_.append(buf, p);
  return *this;
}

TextBuffer& TextBuffer::point(const Vec2& p, std::string_view what) {
  text_.push_back('[');
  number(p.x(), what);
  text_.push_back(',');
  number(p.y(), what);
  text_.push_back(']');
  return *this;
}

std::string shortest(double v) {
  TextBuffer b;
  b.number(v);
  return b.take();
}

}  // namespace hovcov::io
