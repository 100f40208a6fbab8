#include "common/scenario/judge.hpp"

#include <algorithm>

namespace taut::scenario {

void MissionJudge::set_goal(const geometry::Point& goal, double tolerance_m) {
  has_goal_ = true;
  goal_ = goal;
  tolerance_m_ = tolerance_m;
  reached_s_.reset();
  collided_s_.reset();
  min_clearance_m_.reset();
}

void MissionJudge::check(double x_m, double y_m, double t_s) {
  if (!has_goal_) return;
  const geometry::Point p(x_m, y_m);
  if (!obstacles_.empty()) {
    const double c = geometry::distance(p, obstacles_);
    min_clearance_m_ = std::min(min_clearance_m_.value_or(c), c);
    if (c <= collision_m_ && !collided_s_) collided_s_ = t_s;
  }
  if (!reached_s_ && geometry::bg::distance(p, goal_) <= tolerance_m_) reached_s_ = t_s;
}

}  // namespace taut::scenario
