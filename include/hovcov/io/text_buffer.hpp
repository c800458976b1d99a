// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// TextBuffer: the one buffered writer behind hovcov's JSON and CSV outputs.
///
/// In: text, integers and doubles appended in order. Out: the document (`view()`), handed whole
/// to `write_output` (which writes it whole or not at all). Doubles are written in the shortest
/// form that reads back to the same double: the digits and exponent of std::to_chars (shortest
/// round trip, Ryu in libstdc++), laid out as nlohmann::json lays out its own shortest digits
/// (fixed notation for decimal exponents -4 < e <= 15 with a ".0" on integral values, else
/// d.ddde+XX with at least two exponent digits; 0 as "0.0"; -0 as "0.0"). Documents written
/// before this writer (through nlohmann::json's Grisu2) are thus the same bytes, except for the
/// rare doubles whose Grisu2 digits were not the shortest: those now get the shorter digits of
/// the same value. Non-finite doubles have no JSON form: `number` refuses them.
/// Thread-safety: one buffer per thread.
#include <charconv>
#include <cstdint>
#include <string>
#include <string_view>

#include "hovcov/geometry/vec2.hpp"

namespace hovcov::io {

/// An append-only text buffer with shortest round-trip doubles (see the file comment).
class TextBuffer {
 public:
  /// Reserves `bytes` up front (the caller's estimate of the document's size).
  explicit TextBuffer(std::size_t bytes = 0) { text_.reserve(bytes); }
  /// Appends text.
  TextBuffer& operator<<(std::string_view s) {
    text_.append(s);
    return *this;
  }
  /// Appends one character.
  TextBuffer& operator<<(char c) {
    text_.push_back(c);
    return *this;
  }
  /// Appends an integer in decimal.
  TextBuffer& integer(long long v);
  /// Appends a finite double in shortest round-trip form.
  /// @throws InvalidInput for NaN or infinity (named by `what`).
  TextBuffer& number(double v, std::string_view what = "a number");
  /// Appends a double exactly as std::to_chars writes its shortest round-trip form ("0", "0.1",
  /// "1e-05", "nan"): the form of the CSV outputs (trajectory.csv, cost.csv), unlike `number`'s
  /// JSON layout; non-finite values are written, not refused.
  TextBuffer& plain_number(double v);
  /// Appends "[x,y]".
  TextBuffer& point(const Vec2& p, std::string_view what = "a point");
  /// The document so far.
  std::string_view view() const { return text_; }
  /// Empties the document, keeping its storage (one buffer reused for many documents).
  void clear() { text_.clear(); }
  /// Moves the document out.
  std::string take() { return std::move(text_); }

 private:
  std::string text_;
};

/// The shortest round-trip text of a finite double, as TextBuffer::number writes it.
std::string shortest(double v);

}  // namespace hovcov::io
