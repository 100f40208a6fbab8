#include "common/scenario/judge.hpp"

#include <algorithm>
#include <limits>

namespace taut::scenario {

TrueObstacles TrueObstacles::of(const Scenario& s) {
  return TrueObstacles(geometry::unite(s.still_shapes()), s.moving_obstacles());
}

void MissionJudge::set_goal(const geometry::Point& goal, double tolerance_m) {
  r_ = Record{};
  r_.has_goal = true;
  r_.goal = goal;
  r_.tolerance_m = tolerance_m;
}

void MissionJudge::check(double x_m, double y_m, double t_s) {
  if (!r_.has_goal) return;
  const geometry::Point p(x_m, y_m);
  if (!obstacles_.empty() || !moving_.empty()) {
    double c = obstacles_.empty() ? std::numeric_limits<double>::infinity()
                                  : geometry::distance(p, obstacles_);
    for (const auto& o : moving_) c = std::min(c, geometry::bg::distance(p, o.shape_at(t_s)));
    r_.min_clearance_m = std::min(r_.min_clearance_m.value_or(c), c);
    if (c <= collision_m_ && !r_.collided_s) r_.collided_s = t_s;
  }
  const double d = geometry::bg::distance(p, r_.goal);
  if (!r_.reached_s && d <= r_.tolerance_m) r_.reached_s = t_s;
  if (r_.reached_s) r_.hold_m = std::max(r_.hold_m.value_or(d), d);
}

}  // namespace taut::scenario
