#include "components/planner/conversions.hpp"

#include <algorithm>
#include <cmath>

namespace taut::components {

void from_msg(const msg::ObstacleMap& m, planning::Problem& pr,
              std::vector<planning::MovingObstacle>& moving) {
  // The C-obstacles arrive united (ObstacleMap's contract, the modeller's output): taken
  // as they are, not united again on every map.
  pr.cb.clear();
  for (const auto& c : m.c_obstacles()) pr.cb.push_back(from_msg(c.shape()));
  pr.obstacles.clear();
  moving.clear();
  for (const auto& o : m.obstacles()) {
    if (!o.moving()) {
      pr.obstacles.push_back(from_msg(o.shape()));
      continue;
    }
    if (!moving_problem(o).empty()) continue;  // counted by the node (invalid_shapes)
    planning::MovingObstacle mo;
    mo.shape = from_msg(o.shape());
    mo.stamp_s = o.stamp_s();
    mo.velocity_mps = {o.velocity_mps().x(), o.velocity_mps().y()};
    mo.position_sigma_m = o.position_sigma_m();
    mo.velocity_sigma_mps = std::sqrt(std::max(o.velocity_cov_nn(), o.velocity_cov_ee()));
    moving.push_back(std::move(mo));
  }
  pr.clearance_m = m.clearance_m();
  pr.known_area.clear();
  for (const auto& k : m.known_area()) pr.known_area.push_back(from_msg(k));
}

std::string moving_problem(const msg::Obstacle& o) {
  const double v = std::hypot(o.velocity_mps().x(), o.velocity_mps().y());
  if (!(v <= kMaxContactSpeed_mps)) return "a speed above 30 m/s or not a number";
  if (!(o.velocity_cov_nn() >= 0 && o.velocity_cov_ee() >= 0 && o.position_sigma_m() >= 0 &&
        std::isfinite(o.velocity_cov_ne()) && std::isfinite(o.stamp_s()) &&
        o.velocity_cov_ne() * o.velocity_cov_ne() <=
            o.velocity_cov_nn() * o.velocity_cov_ee() * (1 + 1e-9)))
    return "a covariance or sigma that is not one, or no stamp";
  if (std::string why = invalid_shape(o.shape()); !why.empty()) return why;
  return {};
}

std::string invalid_shapes(const msg::ObstacleMap& m) {
  for (std::size_t i = 0; i < m.c_obstacles().size(); ++i) {
    const std::string why = invalid_shape(m.c_obstacles()[i].shape());
    if (!why.empty()) return "c_obstacles[" + std::to_string(i) + "].shape: " + why;
  }
  for (std::size_t i = 0; i < m.obstacles().size(); ++i) {
    if (!m.obstacles()[i].moving()) continue;
    const std::string why = moving_problem(m.obstacles()[i]);
    if (!why.empty()) return "obstacles[" + std::to_string(i) + "] (moving): " + why;
  }
  return {};
}

msg::PathStatus to_msg(planning::Status s) {
  switch (s) {
    case planning::Status::kOk:
      return msg::PATH_OK;
    case planning::Status::kNoPath:
      return msg::PATH_NO_PATH;
    case planning::Status::kGoalReached:
      return msg::PATH_GOAL_REACHED;
    case planning::Status::kEscaping:
      return msg::PATH_ESCAPING;
    case planning::Status::kWallFollowing:
      return msg::PATH_WALL_FOLLOWING;
  }
  return msg::PATH_NO_PATH;
}

void fill(msg::PlannedPath& out, const planning::Plan& p) {
  out.status(to_msg(p.status));
  out.reason(p.reason);
  out.segments().clear();
  for (const auto& s : p.segments) {
    msg::PathSegment m;
    m.kind(msg::SEGMENT_LINE);
    m.start_m().x(s.start.x());
    m.start_m().y(s.start.y());
    m.end_m().x(s.end.x());
    m.end_m().y(s.end.y());
    m.length_m(s.length_m);
    m.travel_time_s(s.travel_time_s);
    m.along_obstacle(s.along_obstacle);
    m.in_unknown(s.in_unknown);
    out.segments().push_back(m);
  }
  const bool has_path = p.status == planning::Status::kOk ||
                        p.status == planning::Status::kEscaping ||
                        p.status == planning::Status::kWallFollowing;
  // +inf never appears on the wire (an escape against too strong a current can cost it).
  out.cost_s(has_path && std::isfinite(p.cost_s) ? p.cost_s : 0.0);
  out.length_m(p.length_m);
  out.desired_heading_rad(p.first_heading_rad);
  out.graph_nodes(static_cast<std::uint32_t>(p.graph_nodes));
  out.graph_edges(static_cast<std::uint32_t>(p.graph_edges));
}

}  // namespace taut::components
