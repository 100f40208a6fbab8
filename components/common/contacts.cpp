#include "components/common/contacts.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>

#include "components/common/polygon_msgs.hpp"

namespace taut::components {
namespace bg = boost::geometry;

std::string invalid_contact(const msg::Contact& c) {
  if (c.id().empty() || c.id().size() > 64) return "id: expected 1 to 64 characters";
  const double numbers[] = {c.header().stamp_s(), c.position_m().x(),     c.position_m().y(),
                            c.velocity_mps().x(), c.velocity_mps().y(),   c.radius_m(),
                            c.position_sigma_m(), c.velocity_sigma_mps(), c.timeout_s()};
  for (double v : numbers) {
    if (!std::isfinite(v)) return "a number is not finite";
  }
  char b[160];
  const double speed = std::hypot(c.velocity_mps().x(), c.velocity_mps().y());
  if (speed > kMaxContactSpeed_mps) {
    std::snprintf(b, sizeof b, "velocity_mps: %g m/s, above the %g m/s a contact may move", speed,
                  kMaxContactSpeed_mps);
    return b;
  }
  if (c.position_sigma_m() < 0 || c.velocity_sigma_mps() < 0) return "a sigma is negative";
  if (!(c.timeout_s() > 0) || c.timeout_s() > 3600) return "timeout_s: expected (0, 3600] s";
  if (c.outline().points().empty()) {
    if (!(c.radius_m() > 0) || c.radius_m() > 1e4) return "radius_m: expected (0, 10000] m";
  } else {
    msg::Polygon p;
    p.outer(c.outline());
    if (std::string why = invalid_shape(p); !why.empty()) return "outline: " + why;
  }
  return "";
}

geometry::Polygon contact_shape(const msg::Contact& c) {
  if (!c.outline().points().empty()) {
    msg::Polygon p;
    p.outer(c.outline());
    return from_msg(p);
  }
  std::vector<std::array<double, 2>> pts;
  constexpr int kSides = 16;
  for (int i = 0; i < kSides; ++i) {
    const double a = 2.0 * std::numbers::pi * i / kSides;
    // Circumscribed: the 16-gon holds the whole disc.
    const double r = c.radius_m() / std::cos(std::numbers::pi / kSides);
    pts.push_back({c.position_m().x() + r * std::cos(a), c.position_m().y() + r * std::sin(a)});
  }
  return geometry::make_polygon(pts);
}

geometry::Polygon contact_shape_at(const msg::Contact& c, double t_s) {
  const double dt = t_s - c.header().stamp_s();
  geometry::Polygon shape = contact_shape(c);
  for (auto& q : shape.outer()) {
    q = geometry::Point(q.x() + c.velocity_mps().x() * dt, q.y() + c.velocity_mps().y() * dt);
  }
  return shape;
}

std::string ContactBook::take(const msg::Contact& c) {
  if (std::string why = invalid_contact(c); !why.empty()) return why;
  auto [it, fresh] = by_id_.try_emplace(c.id(), c);
  if (!fresh && c.header().stamp_s() >= it->second.header().stamp_s()) it->second = c;
  return "";
}

void ContactBook::expire(double now_s) {
  for (auto it = by_id_.begin(); it != by_id_.end();) {
    const auto& c = it->second;
    if (now_s - c.header().stamp_s() > c.timeout_s()) {
      it = by_id_.erase(it);
    } else {
      ++it;
    }
  }
}

}  // namespace taut::components
