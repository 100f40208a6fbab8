#include "common/planning/clearance_guard.hpp"

#include <algorithm>
#include <cstdio>

namespace taut::planning {
namespace bg = boost::geometry;

double clearance_tolerance(double d_c) { return geometry::growth_tolerance(d_c); }

std::string ClearanceVerdict::why() const {
  if (ok) return "";
  char b[200];
  std::snprintf(b, sizeof b,
                "segment %zu comes within %.3f m of an obstacle (at least %.3f m required)",
                segment, distance_m, required_m);
  return b;
}

ClearanceVerdict check_clearance(const Plan& plan, const geometry::MultiPolygon& obstacles,
                                 double d_c) {
  ClearanceVerdict v;
  if (obstacles.empty() || !(d_c > 0.0)) return v;
  const double tol = clearance_tolerance(d_c);
  std::vector<geometry::Box> boxes;
  boxes.reserve(obstacles.size());
  for (const auto& o : obstacles) boxes.push_back(bg::return_envelope<geometry::Box>(o));
  const auto nearest = [&](const geometry::Segment& s) {
    const geometry::Box near = geometry::widened(bg::return_envelope<geometry::Box>(s), d_c);
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < obstacles.size(); ++i) {
      if (bg::disjoint(boxes[i], near)) continue;
      best = std::min(best, static_cast<double>(bg::distance(s, obstacles[i])));
    }
    return best;
  };
  for (std::size_t i = 0; i < plan.segments.size(); ++i) {
    const auto& seg = plan.segments[i];
    double required = d_c - tol;
    if (i == 0) {
      const double at_start = nearest(geometry::Segment(seg.start, seg.start));
      required = std::min(required, at_start - tol);
    }
    const double d = nearest(geometry::Segment(seg.start, seg.end));
    if (d < required) {
      v = {false, i, d, std::max(0.0, required)};
      return v;
    }
  }
  return v;
}

}  // namespace taut::planning
