#include "components/common/polygon_msgs.hpp"

namespace taut::components {
namespace {

std::vector<std::array<double, 2>> points_of(const msg::Ring& r) {
  std::vector<std::array<double, 2>> pts;
  for (const auto& v : r.points()) pts.push_back({v.x(), v.y()});
  return pts;
}

msg::Ring ring_of(const geometry::Ring& r) {
  msg::Ring out;
  for (std::size_t i = 0; i + 1 < r.size(); ++i) {  // open: no closing repeat
    msg::Vec2 v;
    v.x(r[i].x());
    v.y(r[i].y());
    out.points().push_back(v);
  }
  return out;
}

}  // namespace

geometry::Polygon from_msg(const msg::Polygon& p) {
  std::vector<std::vector<std::array<double, 2>>> holes;
  for (const auto& h : p.holes()) holes.push_back(points_of(h));
  return geometry::make_polygon(points_of(p.outer()), holes);
}

std::string invalid_shape(const msg::Polygon& p) {
  if (p.outer().points().size() < 3) return "the outline has fewer than 3 points";
  for (const auto& h : p.holes()) {
    if (h.points().size() < 3) return "a hole has fewer than 3 points";
  }
  return geometry::validity_problem(from_msg(p));
}

msg::Polygon to_msg(const geometry::Polygon& p) {
  msg::Polygon out;
  out.outer(ring_of(p.outer()));
  for (const auto& h : p.inners()) out.holes().push_back(ring_of(h));
  return out;
}

}  // namespace taut::components
