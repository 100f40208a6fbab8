#include "components/planner/conversions.hpp"

#include <cmath>

namespace taut::components {

void from_msg(const msg::ObstacleMap& m, planning::Problem& pr) {
  // The C-obstacles arrive united (ObstacleMap's contract, the modeller's output): taken
  // as they are, not united again on every map.
  pr.cb.clear();
  for (const auto& c : m.c_obstacles()) pr.cb.push_back(from_msg(c.shape()));
  pr.obstacles.clear();
  for (const auto& o : m.obstacles()) pr.obstacles.push_back(from_msg(o.shape()));
  pr.clearance_m = m.clearance_m();
  pr.known_area.clear();
  for (const auto& k : m.known_area()) pr.known_area.push_back(from_msg(k));
}

std::string invalid_shapes(const msg::ObstacleMap& m) {
  for (std::size_t i = 0; i < m.c_obstacles().size(); ++i) {
    const std::string why = invalid_shape(m.c_obstacles()[i].shape());
    if (!why.empty()) return "c_obstacles[" + std::to_string(i) + "].shape: " + why;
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
