#pragma once
// An IDL polygon written point by point, as a test gives it (no closing, no reorientation:
// a bow tie stays one).

#include <array>
#include <initializer_list>

#include "taut/msg/common.h"

namespace taut::test {

inline msg::Polygon polygon_of(std::initializer_list<std::array<double, 2>> points) {
  msg::Polygon p;
  for (const auto& [x, y] : points) {
    msg::Vec2 v;
    v.x(x);
    v.y(y);
    p.outer().points().push_back(v);
  }
  return p;
}

}  // namespace taut::test
