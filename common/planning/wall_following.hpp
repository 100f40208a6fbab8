#pragma once
// Wall following (Fig. 5; the paper admits the plain method may follow a wall forever): after
// travelling `trigger_m` without getting `progress_m` closer to the goal, the two sides are
// searched in turn with doubling leashes measured across the line from where progress stopped
// to the goal: side A out to D, side B out to 2D, side A out to 4D... (the doubling strategy
// of the linear search problem, 9-competitive in distance). It ends once the vehicle is
// `progress_m` closer than where it began.

#include "common/geometry/geometry.hpp"
#include "common/planning/problem.hpp"

namespace taut::planning {

class WallFollower {
 public:
  WallFollower(double trigger_m, double progress_m)
      : trigger_m_(trigger_m), progress_m_(progress_m) {}
  // Once per cycle: q(t), the goal, and the side chosen last cycle (where the search starts).
  void track(const geometry::Point& q, const geometry::Point& goal, Side last_side);
  bool active() const { return active_; }
  // The side to search from q now, flipping (and doubling the leash) when the leash is reached.
  Side side(const geometry::Point& q);
  double leash_m() const { return leash_m_; }
  void reset() {
    have_last_ = false;
    active_ = false;
  }

 private:
  double trigger_m_, progress_m_;
  // Progress toward the goal.
  bool have_last_ = false;
  geometry::Point last_pos_, goal_, best_pos_;
  double best_dist_ = 0, stalled_m_ = 0;
  // The doubling search.
  bool active_ = false;
  geometry::Point origin_;
  double origin_dist_ = 0, leash_m_ = 0;
  Side side_ = Side::kRight;
};

}  // namespace taut::planning
