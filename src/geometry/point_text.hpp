// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Internal: a point as text for the geometry's error messages, "(x, y)" with 17 significant
// digits, so that the message shows the doubles as given.
#include <sstream>
#include <string>

#include "hovcov/geometry/vec2.hpp"

namespace hovcov::detail {

inline std::string point_text(const Vec2& v) {
  std::ostringstream s;
  s.precision(17);
  s << "(" << v.x() << ", " << v.y() << ")";
  return s.str();
}

}  // namespace hovcov::detail
