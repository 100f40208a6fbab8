#pragma once
// A mission judged from the truth: goal reached (within the tolerance of the goal), collision
// (within collision_distance_m of a true obstacle, a moving one where it is at that instant),
// the closest approach to the true obstacles and, once reached, how far the vehicle strayed from
// the goal while holding it. The vehicle simulator runs it at every integration step and carries
// the results in each VehicleState, latched, so no reader that loses samples under load can miss
// the moment; `taut run` and `taut sim` both take the outcome from there. Pure (geometry only).

#include <optional>
#include <vector>

#include "common/geometry/geometry.hpp"
#include "common/scenario/scenario.hpp"

namespace taut::scenario {

// The true obstacles a judge measures against: those that stand still, united once, and those
// that move, placed where they are at each check.
struct TrueObstacles {
  TrueObstacles(geometry::MultiPolygon still_ones = {}, std::vector<Obstacle> moving_ones = {})
      : still(std::move(still_ones)), moving(std::move(moving_ones)) {}
  geometry::MultiPolygon still;
  std::vector<Obstacle> moving;
  static TrueObstacles of(const Scenario& s);
};

class MissionJudge {
 public:
  MissionJudge() = default;  // no obstacles known: judges the goal only
  MissionJudge(geometry::MultiPolygon true_obstacles, double collision_distance_m)
      : obstacles_(std::move(true_obstacles)), collision_m_(collision_distance_m) {}
  MissionJudge(TrueObstacles true_obstacles, double collision_distance_m)
      : obstacles_(std::move(true_obstacles.still)),
        moving_(std::move(true_obstacles.moving)),
        collision_m_(collision_distance_m) {}

  // A new mission: judged afresh from now.
  void set_goal(const geometry::Point& goal, double tolerance_m);
  // The true position at sim time `t_s` (moving obstacles are where they are at t_s).
  void check(double x_m, double y_m, double t_s);

  bool has_goal() const { return r_.has_goal; }
  std::optional<double> reached_s() const { return r_.reached_s; }    // first within the tolerance
  std::optional<double> collided_s() const { return r_.collided_s; }  // first within the distance
  // Closest approach to a true obstacle since the goal; none without obstacles or checks.
  std::optional<double> min_clearance_m() const { return r_.min_clearance_m; }
  // Station keeping judged from the truth: the largest true distance from the goal since it
  // was first reached (the reaching step included); none before.
  std::optional<double> hold_m() const { return r_.hold_m; }

  // The mission and what has been judged of it: a restarted simulator saves it and gives it
  // back, so a collision before the restart is not forgotten.
  struct Record {
    bool has_goal = false;
    geometry::Point goal{0, 0};
    double tolerance_m = 0;
    std::optional<double> reached_s, collided_s, min_clearance_m, hold_m;
  };
  const Record& record() const { return r_; }
  void restore(const Record& r) { r_ = r; }

 private:
  geometry::MultiPolygon obstacles_;
  std::vector<Obstacle> moving_;
  double collision_m_ = 0;
  Record r_;
};

}  // namespace taut::scenario
