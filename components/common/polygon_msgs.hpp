#pragma once
#include <string>
#include <vector>
// Polygons between the IDL (open rings, outer counter-clockwise in (north, east)) and
// common/geometry (closed, orientation corrected): shared by every component that sends or
// receives shapes, and by tests that check them.
#include "common/geometry/geometry.hpp"
#include "taut/msg/common.h"

namespace taut::components {
geometry::Polygon from_msg(const msg::Polygon& p);
msg::Polygon to_msg(const geometry::Polygon& p);
// Why `p` is not a polygon the geometry can work on (fewer than 3 points in a ring, a ring
// that crosses itself like a bow tie, a hole outside its outline), or empty when it is one.
std::string invalid_shape(const msg::Polygon& p);

// invalid_shape() over the shapes of map after map, by place: a shape equal to the one that
// passed at its place in the last map is not checked again (most maps only add to the last).
class ShapeMemo {
 public:
  // The first of `items` (each with a shape()) that is not a valid polygon, as
  // "what[i].shape: why"; "" when all are. Every changed shape is checked.
  template <class Items>
  std::string first_invalid(const Items& items, const char* what) {
    std::string first;
    passed_.resize(items.size());
    for (std::size_t i = 0; i < items.size(); ++i) {
      const msg::Polygon& shape = items[i].shape();
      if (shape == passed_[i] && !shape.outer().points().empty()) continue;
      const std::string why = invalid_shape(shape);
      passed_[i] = why.empty() ? shape : msg::Polygon{};
      if (!why.empty() && first.empty())
        first = std::string(what) + "[" + std::to_string(i) + "].shape: " + why;
    }
    return first;
  }

 private:
  std::vector<msg::Polygon> passed_;  // by place; empty: failed
};
}  // namespace taut::components
