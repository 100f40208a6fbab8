#pragma once
// Pose at a ping's time from a short history of navigation fixes.

#include <utility>
#include <vector>

#include "common/mapping/frame.hpp"

namespace taut::mapping {

// Pose at time t from a short history of navigation fixes (linear in position, shortest
// way in heading); clamps to the ends. Times must increase.
class PoseHistory {
 public:
  explicit PoseHistory(double keep_s = 5.0) : keep_s_(keep_s) {}
  void add(double t_s, const Pose& p);
  bool empty() const { return items_.empty(); }
  // False when t is more than `max_extrapolation_s` outside the history.
  bool at(double t_s, Pose& out, double max_extrapolation_s = 0.25) const;

 private:
  double keep_s_;
  std::vector<std::pair<double, Pose>> items_;
};

}  // namespace taut::mapping
