#include "components/autopilot/conversions.hpp"

namespace taut::components {

control::PathInput from_msg(const msg::PlannedPath& p) {
  control::PathInput in;
  switch (p.status()) {
    case msg::PATH_OK:
    case msg::PATH_ESCAPING:
    case msg::PATH_WALL_FOLLOWING:
      in.kind = control::PathKind::kFollow;
      break;
    case msg::PATH_GOAL_REACHED:
      in.kind = control::PathKind::kGoalReached;
      break;
    case msg::PATH_NO_GOAL:
      in.kind = control::PathKind::kNoGoal;
      break;
    case msg::PATH_NO_PATH:
      in.kind = control::PathKind::kNoPath;
      break;
  }
  in.course_rad = p.desired_heading_rad();
  in.speed_mps = p.desired_speed_mps();
  in.source_stamp_s = p.header().source_stamp_s();
  in.goal_north_m = p.goal_m().x();
  in.goal_east_m = p.goal_m().y();
  in.goal_in_sight =
      p.status() == msg::PATH_OK && p.segments().size() == 1 && !p.segments()[0].in_unknown();
  return in;
}

control::NavInput from_msg(const msg::VehicleState& s) {
  control::NavInput n;
  n.psi_rad = s.nav().psi_rad();
  n.r_radps = s.r_radps();
  n.u_mps = s.u_mps();
  n.v_mps = s.v_mps();
  n.ground_north_mps = s.ground_velocity_mps().x();
  n.ground_east_mps = s.ground_velocity_mps().y();
  n.north_m = s.nav().x_m();
  n.east_m = s.nav().y_m();
  return n;
}

msg::AutopilotMode to_msg(control::Mode m) {
  switch (m) {
    case control::Mode::kIdle:
      return msg::AUTOPILOT_IDLE;
    case control::Mode::kTracking:
      return msg::AUTOPILOT_TRACKING;
    case control::Mode::kSafeHold:
      return msg::AUTOPILOT_SAFE_HOLD;
    case control::Mode::kSafeStop:
      return msg::AUTOPILOT_SAFE_STOP;
    case control::Mode::kStationKeeping:
      return msg::AUTOPILOT_STATION_KEEPING;
  }
  return msg::AUTOPILOT_IDLE;
}

msg::ActuatorCommand to_msg(const control::AutopilotOutput& o) {
  msg::ActuatorCommand c;
  c.thrust_n(o.thrust_n);
  c.rudder_rad(o.rudder_rad);
  c.mode(to_msg(o.mode));
  c.heading_ref_rad(o.heading_ref_rad);
  c.speed_ref_mps(o.speed_ref_mps);
  return c;
}

}  // namespace taut::components
