// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Test helper: a small RGBA canvas (w x h, rows top down) filled with one colour, for the
// painting tests (fills, rounds) to paint into and read back pixel by pixel.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "../../../src/render/gl_canvas.hpp"

namespace hovcov::render {

struct Canvas {
  int w, h;
  std::vector<std::uint8_t> px;
  Canvas(int w_, int h_, detail::Rgba8 fill) : w(w_), h(h_), px(4 * static_cast<std::size_t>(w_) * h_) {
    for (std::size_t i = 0; i < px.size(); i += 4) px[i] = fill.r, px[i + 1] = fill.g, px[i + 2] = fill.b, px[i + 3] = fill.a;
  }
  const std::uint8_t* at(int x, int y) const { return px.data() + 4 * (static_cast<std::size_t>(y) * w + x); }
};

}  // namespace hovcov::render
