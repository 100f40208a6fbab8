#include "components/autopilot/autopilot_node.hpp"

#include <numbers>

#include "components/autopilot/conversions.hpp"

namespace taut::components {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

control::AutopilotParams control_params(const AutopilotComponentParams& p) {
  control::AutopilotParams c;
  c.heading = p.heading;
  c.speed = p.speed;
  c.estimate_current = p.current.source == CurrentSource::kEstimate;
  c.current = {p.current.speed_mps, p.current.direction_deg * kDegToRad};
  c.current_filter_time_constant_s = p.current.filter_time_constant_s;
  c.path_deadline_s = p.fail_safe.path_deadline_s;
  c.max_deadline_misses = p.fail_safe.max_deadline_misses;
  c.max_data_age_s = p.fail_safe.max_data_age_s;
  c.safe_speed_mps = p.fail_safe.safe_speed_mps;
  c.safe_hold_s = p.fail_safe.safe_hold_s;
  c.resume_after_paths = p.fail_safe.resume_after_paths;
  c.max_nav_age_s = p.fail_safe.max_nav_age_s;
  c.station = p.station;
  return c;
}

}  // namespace

AutopilotNode::AutopilotNode(const AutopilotComponentParams& p)
    : params_(p), autopilot_(control_params(p)) {}

void AutopilotNode::start(runtime::Status& st) {
  st.set_mode(autopilot_.mode());
  for (const auto c : {runtime::Counter::kSafeHoldEntries, runtime::Counter::kSafeStopEntries,
                       runtime::Counter::kResumes, runtime::Counter::kInfeasibleCycles}) {
    st.set_counter(c, 0);
  }
}

void AutopilotNode::on_goal(const msg::MissionGoal& goal) {
  autopilot_.set_hold_station(goal.hold_station());
  if (params_.current.source == CurrentSource::kMission) {
    autopilot_.set_current_assumption({goal.current_speed_mps(), goal.current_direction_rad()},
                                      goal.use_current_estimate());
  }
}

void AutopilotNode::on_state(const msg::VehicleState& s) {
  autopilot_.on_nav(from_msg(s), s.header().stamp_s());
  nav_stamp_s_ = s.header().stamp_s();
  have_nav_ = true;
}

void AutopilotNode::on_path(const msg::PlannedPath& p, double now) {
  autopilot_.on_path(from_msg(p), now);
  path_source_stamp_s_ = p.header().source_stamp_s();
  path_from_map_ = p.map_version() > 0;
}

bool AutopilotNode::cycle(runtime::Status& st, double now, runtime::Wake why, const Inputs& in,
                          const Emit<msg::ActuatorCommand>& emit) {
  if (in.goal) on_goal(*in.goal);
  for (const auto& s : in.states) on_state(s);
  for (const auto& p : in.paths) on_path(p, now);
  const bool took_input = !in.states.empty() || !in.paths.empty();
  if (!took_input && why == runtime::Wake::kInput) return false;
  Provenance from;
  msg::ActuatorCommand cmd = step(st, now, from);
  const double sent = emit(cmd, from);
  published(st, sent, from, in.paths.empty() ? -1.0 : in.paths.back().header().stamp_s());
  return took_input;
}

void AutopilotNode::published(runtime::Status& st, double stamp_s, const Provenance& from,
                              double path_stamp_s) {
  if (from.nav_s) st.add_age("nav_age", stamp_s - *from.nav_s);
  if (path_stamp_s >= 0.0) st.add_latency("hop", stamp_s - path_stamp_s);
  if (!from.ping_s) return;  // not steering by a path planned on a map
  st.add_age("ping_age", stamp_s - *from.ping_s);
  if (*from.ping_s != reacted_ping_s_) {
    st.add_latency("reaction", stamp_s - *from.ping_s);
    reacted_ping_s_ = *from.ping_s;
  }
}

msg::ActuatorCommand AutopilotNode::step(runtime::Status& ctx, double now, Provenance& from) {
  const control::AutopilotOutput out = autopilot_.update(now);
  msg::ActuatorCommand cmd = to_msg(out);
  const bool steering = out.mode == control::Mode::kTracking;
  from = {};
  if (steering && path_from_map_) from.ping_s = path_source_stamp_s_;
  if (have_nav_) from.nav_s = nav_stamp_s_;

  ctx.set_mode(out.mode);
  ctx.set_note("current", out.course_feasible
                              ? ""
                              : "the current is too strong for the path's course: no heading "
                                "makes it good (eq. 7); steering to cancel what cross current "
                                "it can");
  ctx.set_degraded(out.mode == control::Mode::kSafeHold || out.mode == control::Mode::kSafeStop ||
                   !out.course_feasible);
  const auto& c = autopilot_.counters();
  ctx.set_counter(runtime::Counter::kSafeHoldEntries, c.safe_hold_entries);
  ctx.set_counter(runtime::Counter::kSafeStopEntries, c.safe_stop_entries);
  ctx.set_counter(runtime::Counter::kResumes, c.resumes);
  ctx.set_counter(runtime::Counter::kInfeasibleCycles, c.infeasible_updates);
  return cmd;
}

}  // namespace taut::components
