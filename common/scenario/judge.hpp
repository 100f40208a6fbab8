#pragma once
// A mission judged from the truth: goal reached (within the tolerance of the goal), collision
// (within collision_distance_m of a true obstacle) and the closest approach to the true
// obstacles. The vehicle simulator runs it at every integration step and carries the results
// in each VehicleState, latched, so no reader that loses samples under load can miss the
// moment; `taut run` and `taut sim` both take the outcome from there. Pure (geometry only).

#include <optional>

#include "common/geometry/geometry.hpp"

namespace taut::scenario {

class MissionJudge {
 public:
  MissionJudge() = default;  // no obstacles known: judges the goal only
  MissionJudge(geometry::MultiPolygon true_obstacles, double collision_distance_m)
      : obstacles_(std::move(true_obstacles)), collision_m_(collision_distance_m) {}

  // A new mission: judged afresh from now.
  void set_goal(const geometry::Point& goal, double tolerance_m);
  // The true position at sim time `t_s`.
  void check(double x_m, double y_m, double t_s);

  bool has_goal() const { return has_goal_; }
  std::optional<double> reached_s() const { return reached_s_; }    // first within the tolerance
  std::optional<double> collided_s() const { return collided_s_; }  // first within the distance
  // Closest approach to a true obstacle since the goal; none without obstacles or checks.
  std::optional<double> min_clearance_m() const { return min_clearance_m_; }

 private:
  geometry::MultiPolygon obstacles_;
  double collision_m_ = 0;
  bool has_goal_ = false;
  geometry::Point goal_{0, 0};
  double tolerance_m_ = 0;
  std::optional<double> reached_s_, collided_s_, min_clearance_m_;
};

}  // namespace taut::scenario
