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

ClearanceVerdict check_moving_clearance(const Plan& plan, const std::vector<MovingObstacle>& moving,
                                        double d_c, double now_s, const MovingParams& p) {
  ClearanceVerdict v;
  if (moving.empty() || !(d_c > 0.0)) return v;
  const double tol = clearance_tolerance(d_c);
  const double until = now_s + p.horizon_s;  // predictions are used this far ahead only
  double t = now_s;
  for (std::size_t i = 0; i < plan.segments.size() && t < until; ++i) {
    const auto& seg = plan.segments[i];
    double t1 = t + seg.travel_time_s;
    geometry::Point end = seg.end;
    if (t1 > until) {
      const double f = (until - t) / (t1 - t);
      end = geometry::Point(seg.start.x() + f * (seg.end.x() - seg.start.x()),
                            seg.start.y() + f * (seg.end.y() - seg.start.y()));
      t1 = until;
    }
    for (const auto& o : moving) {
      double required =
          std::max(required_distance(o, d_c, t, p), required_distance(o, d_c, t1, p)) - tol;
      if (i == 0)
        required = std::min(required, closest_approach(o, seg.start, seg.start, t, t) - tol);
      const double d = closest_approach(o, seg.start, end, t, t1);
      if (d < required) return {false, i, d, std::max(0.0, required)};
    }
    t = t1;
  }
  return v;
}

ClearanceVerdict check_clearance(const Plan& plan, const Problem& pr) {
  const ClearanceVerdict v = check_clearance(plan, pr.obstacles, pr.clearance_m);
  if (!v.ok) return v;
  return check_moving_clearance(plan, pr.moving, pr.clearance_m, pr.now_s, pr.moving_params);
}

}  // namespace taut::planning
