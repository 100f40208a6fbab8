#include "common/mapping/pose_history.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace taut::mapping {
namespace {

double wrap(double a) { return std::remainder(a, 2.0 * std::numbers::pi); }

}  // namespace

void PoseHistory::add(double t, const Pose& p) {
  if (!items_.empty() && t <= items_.back().first) return;
  items_.emplace_back(t, p);
  while (items_.size() > 2 && items_.front().first < t - keep_s_) items_.erase(items_.begin());
}

bool PoseHistory::at(double t, Pose& out, double max_extra) const {
  if (items_.empty()) return false;
  if (t <= items_.front().first) {
    out = items_.front().second;
    return items_.front().first - t <= max_extra;
  }
  if (t >= items_.back().first) {
    out = items_.back().second;
    return t - items_.back().first <= max_extra;
  }
  auto hi = std::lower_bound(items_.begin(), items_.end(), t,
                             [](const auto& item, double v) { return item.first < v; });
  auto lo = hi - 1;
  const double f = (t - lo->first) / (hi->first - lo->first);
  out.x_m = lo->second.x_m + f * (hi->second.x_m - lo->second.x_m);
  out.y_m = lo->second.y_m + f * (hi->second.y_m - lo->second.y_m);
  out.psi_rad = wrap(lo->second.psi_rad + f * wrap(hi->second.psi_rad - lo->second.psi_rad));
  return true;
}

}  // namespace taut::mapping
