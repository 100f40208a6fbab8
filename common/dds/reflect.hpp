#pragma once
// Field-by-field reflection of the IDL types, kept next to the IDL by hand: one visit()
// per struct, in IDL order. It drives JSON and text printing (`taut topic echo`), content
// validation of received samples, and the deterministic samples of the exchange tests;
// tests/unit/test_reflect.cpp checks that every field is listed (a missed field would break
// the filled-sample round trip).
//
// A visitor provides: template <class X> void field(std::string_view name, X& value).

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "common/dds/types.hpp"

namespace taut::msg {

template <class V>
void visit(V& v, SampleHeader& m) {
  v.field("seq", m.seq());
  v.field("stamp_s", m.stamp_s());
  v.field("source_stamp_s", m.source_stamp_s());
  v.field("nav_stamp_s", m.nav_stamp_s());
}
template <class V>
void visit(V& v, Vec2& m) {
  v.field("x", m.x());
  v.field("y", m.y());
}
template <class V>
void visit(V& v, Pose2& m) {
  v.field("x_m", m.x_m());
  v.field("y_m", m.y_m());
  v.field("psi_rad", m.psi_rad());
}
template <class V>
void visit(V& v, Ring& m) {
  v.field("points", m.points());
}
template <class V>
void visit(V& v, Polygon& m) {
  v.field("outer", m.outer());
  v.field("holes", m.holes());
}
template <class V>
void visit(V& v, VehicleState& m) {
  v.field("header", m.header());
  v.field("nav", m.nav());
  v.field("truth", m.truth());
  v.field("depth_m", m.depth_m());
  v.field("u_mps", m.u_mps());
  v.field("v_mps", m.v_mps());
  v.field("r_radps", m.r_radps());
  v.field("ground_velocity_mps", m.ground_velocity_mps());
  v.field("current_mps", m.current_mps());
  v.field("true_current_mps", m.true_current_mps());
  v.field("thrust_n", m.thrust_n());
  v.field("rudder_rad", m.rudder_rad());
  v.field("nav_error_m", m.nav_error_m());
  v.field("goal_stamp_s", m.goal_stamp_s());
  v.field("goal_reached_s", m.goal_reached_s());
  v.field("collided_s", m.collided_s());
  v.field("min_clearance_m", m.min_clearance_m());
  v.field("goal_hold_m", m.goal_hold_m());
}
template <class V>
void visit(V& v, SonarImage& m) {
  v.field("header", m.header());
  v.field("ping_stamp_s", m.ping_stamp_s());
  v.field("beam_count", m.beam_count());
  v.field("bin_count", m.bin_count());
  v.field("beam_angles_rad", m.beam_angles_rad());
  v.field("fov_horizontal_rad", m.fov_horizontal_rad());
  v.field("fov_vertical_rad", m.fov_vertical_rad());
  v.field("range_min_m", m.range_min_m());
  v.field("range_resolution_m", m.range_resolution_m());
  v.field("range_max_m", m.range_max_m());
  v.field("sound_speed_mps", m.sound_speed_mps());
  v.field("intensity", m.intensity());
}
template <class V>
void visit(V& v, Obstacle& m) {
  v.field("id", m.id());
  v.field("shape", m.shape());
  v.field("hits", m.hits());
  v.field("confirmed", m.confirmed());
  v.field("known_a_priori", m.known_a_priori());
  v.field("first_seen_s", m.first_seen_s());
  v.field("last_seen_s", m.last_seen_s());
  v.field("moving", m.moving());
  v.field("velocity_mps", m.velocity_mps());
  v.field("velocity_cov_nn", m.velocity_cov_nn());
  v.field("velocity_cov_ne", m.velocity_cov_ne());
  v.field("velocity_cov_ee", m.velocity_cov_ee());
  v.field("position_sigma_m", m.position_sigma_m());
  v.field("stamp_s", m.stamp_s());
}
template <class V>
void visit(V& v, CObstacle& m) {
  v.field("shape", m.shape());
  v.field("obstacle_ids", m.obstacle_ids());
}
template <class V>
void visit(V& v, ObstacleMap& m) {
  v.field("header", m.header());
  v.field("map_version", m.map_version());
  v.field("clearance_m", m.clearance_m());
  v.field("obstacles", m.obstacles());
  v.field("c_obstacles", m.c_obstacles());
  v.field("known_area", m.known_area());
}
template <class V>
void visit(V& v, PathSegment& m) {
  v.field("kind", m.kind());
  v.field("start_m", m.start_m());
  v.field("end_m", m.end_m());
  v.field("center_m", m.center_m());
  v.field("radius_m", m.radius_m());
  v.field("clockwise", m.clockwise());
  v.field("length_m", m.length_m());
  v.field("travel_time_s", m.travel_time_s());
  v.field("along_obstacle", m.along_obstacle());
  v.field("in_unknown", m.in_unknown());
}
template <class V>
void visit(V& v, PlannedPath& m) {
  v.field("header", m.header());
  v.field("status", m.status());
  v.field("reason", m.reason());
  v.field("start_m", m.start_m());
  v.field("goal_m", m.goal_m());
  v.field("segments", m.segments());
  v.field("cost_s", m.cost_s());
  v.field("length_m", m.length_m());
  v.field("desired_heading_rad", m.desired_heading_rad());
  v.field("desired_speed_mps", m.desired_speed_mps());
  v.field("planning_time_s", m.planning_time_s());
  v.field("graph_nodes", m.graph_nodes());
  v.field("graph_edges", m.graph_edges());
  v.field("map_version", m.map_version());
}
template <class V>
void visit(V& v, ActuatorCommand& m) {
  v.field("header", m.header());
  v.field("thrust_n", m.thrust_n());
  v.field("rudder_rad", m.rudder_rad());
  v.field("mode", m.mode());
  v.field("heading_ref_rad", m.heading_ref_rad());
  v.field("speed_ref_mps", m.speed_ref_mps());
}
template <class V>
void visit(V& v, MissionGoal& m) {
  v.field("header", m.header());
  v.field("mission_id", m.mission_id());
  v.field("goal_m", m.goal_m());
  v.field("goal_tolerance_m", m.goal_tolerance_m());
  v.field("desired_speed_mps", m.desired_speed_mps());
  v.field("clearance_m", m.clearance_m());
  v.field("current_speed_mps", m.current_speed_mps());
  v.field("current_direction_rad", m.current_direction_rad());
  v.field("use_current_estimate", m.use_current_estimate());
  v.field("navigation_tolerance_m", m.navigation_tolerance_m());
  v.field("has_datum", m.has_datum());
  v.field("datum_latitude_deg", m.datum_latitude_deg());
  v.field("datum_longitude_deg", m.datum_longitude_deg());
  v.field("hold_station", m.hold_station());
}
template <class V>
void visit(V& v, Contact& m) {
  v.field("header", m.header());
  v.field("id", m.id());
  v.field("position_m", m.position_m());
  v.field("velocity_mps", m.velocity_mps());
  v.field("radius_m", m.radius_m());
  v.field("outline", m.outline());
  v.field("position_sigma_m", m.position_sigma_m());
  v.field("velocity_sigma_mps", m.velocity_sigma_mps());
  v.field("timeout_s", m.timeout_s());
}
template <class V>
void visit(V& v, TopicHealth& m) {
  v.field("topic", m.topic());
  v.field("is_writer", m.is_writer());
  v.field("matched", m.matched());
  v.field("samples", m.samples());
  v.field("deadline_misses", m.deadline_misses());
  v.field("liveliness_changes", m.liveliness_changes());
  v.field("alive_writers", m.alive_writers());
  v.field("lost", m.lost());
  v.field("rejected", m.rejected());
  v.field("last_sample_age_s", m.last_sample_age_s());
  v.field("deadline_s", m.deadline_s());
  v.field("max_gap_s", m.max_gap_s());
}
template <class V>
void visit(V& v, Counter& m) {
  v.field("name", m.name());
  v.field("value", m.value());
}
template <class V>
void visit(V& v, Latency& m) {
  v.field("name", m.name());
  v.field("sim_time", m.sim_time());
  v.field("count", m.count());
  v.field("p50_s", m.p50_s());
  v.field("p99_s", m.p99_s());
  v.field("max_s", m.max_s());
}
template <class V>
void visit(V& v, Health& m) {
  v.field("header", m.header());
  v.field("component_name", m.component_name());
  v.field("host", m.host());
  v.field("pid", m.pid());
  v.field("state", m.state());
  v.field("mode", m.mode());
  v.field("topics", m.topics());
  v.field("cycles", m.cycles());
  v.field("cycle_p50_s", m.cycle_p50_s());
  v.field("cycle_p99_s", m.cycle_p99_s());
  v.field("cycle_max_s", m.cycle_max_s());
  v.field("errors", m.errors());
  v.field("last_error", m.last_error());
  v.field("counters", m.counters());
  v.field("latencies", m.latencies());
  v.field("notes", m.notes());
}

// Names of enumerators, in IDL order.
inline std::span<const std::string_view> enum_names(PathStatus) {
  static constexpr std::array<std::string_view, 6> n{"PATH_OK",           "PATH_NO_PATH",
                                                     "PATH_GOAL_REACHED", "PATH_ESCAPING",
                                                     "PATH_NO_GOAL",      "PATH_WALL_FOLLOWING"};
  return n;
}
inline std::span<const std::string_view> enum_names(SegmentKind) {
  static constexpr std::array<std::string_view, 2> n{"SEGMENT_LINE", "SEGMENT_ARC"};
  return n;
}
inline std::span<const std::string_view> enum_names(AutopilotMode) {
  static constexpr std::array<std::string_view, 5> n{"AUTOPILOT_IDLE", "AUTOPILOT_TRACKING",
                                                     "AUTOPILOT_SAFE_HOLD", "AUTOPILOT_SAFE_STOP",
                                                     "AUTOPILOT_STATION_KEEPING"};
  return n;
}
inline std::span<const std::string_view> enum_names(ComponentState) {
  static constexpr std::array<std::string_view, 5> n{
      "STATE_UNCONFIGURED", "STATE_INACTIVE", "STATE_ACTIVE", "STATE_DEGRADED", "STATE_FINALIZED"};
  return n;
}

template <class E>
std::string_view enum_name(E e) {
  auto names = enum_names(e);
  const auto i = static_cast<std::size_t>(e);
  return i < names.size() ? names[i] : std::string_view("UNKNOWN");
}

}  // namespace taut::msg

namespace taut::dds {

template <class T>
concept Reflectable = requires(T& t, int& v) {
  taut::msg::visit(v, t);
};

template <class T>
concept IdlEnum = std::is_enum_v<T>;

template <class T>
struct IsVector : std::false_type {};
template <class T, class A>
struct IsVector<std::vector<T, A>> : std::true_type {};

}  // namespace taut::dds
