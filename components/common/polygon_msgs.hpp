#pragma once
#include <string>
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
}  // namespace taut::components
