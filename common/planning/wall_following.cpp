#include "common/planning/wall_following.hpp"

#include <algorithm>
#include <cmath>

namespace taut::planning {
namespace bg = boost::geometry;
using geometry::Point;

void WallFollower::track(const Point& q, const Point& goal, Side last_side) {
  const double d = bg::distance(q, goal);
  if (!have_last_ || bg::distance(goal, goal_) > 1e-6) {  // a new goal: start afresh
    have_last_ = true;
    goal_ = goal;
    last_pos_ = best_pos_ = q;
    best_dist_ = d;
    stalled_m_ = 0;
    active_ = false;
    return;
  }
  stalled_m_ += bg::distance(q, last_pos_);
  last_pos_ = q;
  if (d < best_dist_ - progress_m_) {
    best_dist_ = d;
    best_pos_ = q;
    stalled_m_ = 0;
  }
  if (active_ && d < origin_dist_ - progress_m_) {
    active_ = false;  // past the wall: plain planning again
    stalled_m_ = 0;
    best_dist_ = d;
    best_pos_ = q;
  }
  if (!active_ && trigger_m_ > 0 && stalled_m_ > trigger_m_) {
    active_ = true;
    origin_ = best_pos_;
    origin_dist_ = best_dist_;
    leash_m_ = 0;  // set from the displacement at the first side() below
    side_ = last_side == Side::kLeft ? Side::kLeft : Side::kRight;
  }
}

Side WallFollower::side(const Point& q) {
  const double ux = goal_.x() - origin_.x(), uy = goal_.y() - origin_.y();
  const double n = std::max(1e-9, std::hypot(ux, uy));
  // Across the line origin -> goal: positive to the right (starboard of the course).
  const double lateral = (ux * (q.y() - origin_.y()) - uy * (q.x() - origin_.x())) / n;
  if (leash_m_ == 0) leash_m_ = std::max(trigger_m_, std::abs(lateral));
  const double out = side_ == Side::kRight ? lateral : -lateral;
  if (out >= leash_m_) {
    side_ = side_ == Side::kRight ? Side::kLeft : Side::kRight;
    leash_m_ *= 2.0;
  }
  return side_;
}

}  // namespace taut::planning
