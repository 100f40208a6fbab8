#include "components/planner/planner_node.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "common/planning/turns.hpp"
#include "common/vehicle/remus_model.hpp"
#include "components/planner/conversions.hpp"

namespace taut::components {

PlannerNode::PlannerNode(const PlannerComponentParams& p)
    : params_(p),
      planner_(p.planner),
      full_rudder_radius_m_(vehicle::min_turning_radius(vehicle::RemusModel{}, 1.0,
                                                        std::numeric_limits<double>::infinity())) {}

void PlannerNode::start(runtime::Status& st) {
  st.set_mode(PlannerMode::kNoGoal);
  st.set_counter(runtime::Counter::kCyclesOverBudget, 0);
  st.set_counter(runtime::Counter::kNoPathCycles, 0);
  st.set_counter(runtime::Counter::kMapLateCycles, 0);
  st.set_counter(runtime::Counter::kUnsafePathsRefused, 0);
  st.set_counter(runtime::Counter::kEvasionCycles, 0);
  st.set_counter(runtime::Counter::kContactsRejected, 0);
}

std::string PlannerNode::config_rate() const {
  char b[32];
  std::snprintf(b, sizeof b, "%g Hz", params_.rate_hz);
  return b;
}

void PlannerNode::on_goal(const msg::MissionGoal& g) {
  goal_ = g;
  goal_reached_ = false;
  planner_.reset();
  // Remark 1: d_c > 2 R_min, R_min = u / r_max at the mission's speed.
  vehicle::RemusModel model;
  const double r_min =
      vehicle::min_turning_radius(model, std::max(g.desired_speed_mps(), 0.3),
                                  params_.turn_rate_max_deg_s * std::numbers::pi / 180.0);
  remark1_note_.clear();
  if (g.clearance_m() <= 2.0 * r_min) {
    char b[320];
    std::snprintf(b, sizeof b, "d_c %.1f m is not above 2 R_min %.1f m (Remark 1)", g.clearance_m(),
                  2.0 * r_min);
    remark1_note_ = b;
    std::snprintf(b, sizeof b,
                  "taut-planner: warning: d_c = %.1f m is not above 2 R_min = %.1f m (Remark 1; "
                  "R_min = u / r_max at %.2f m/s and %.1f deg/s): turns may cut the clearance",
                  g.clearance_m(), 2.0 * r_min, g.desired_speed_mps(), params_.turn_rate_max_deg_s);
    runtime::warn(b);
  }
}

void PlannerNode::on_map(runtime::Status& st, msg::ObstacleMap m) {
  // Reported, not refused: the modeller publishes only valid shapes (issue 33), but a map from
  // another publisher with a bow tie is counted and named in Health, and flown on.
  if (std::string why = c_obstacle_shapes_.first_invalid(m.c_obstacles(), "c_obstacles");
      !why.empty()) {
    st.set_counter(runtime::Counter::kInvalidMapShapes, ++invalid_map_shapes_);
    st.set_note("invalid_map_shape", "map " + std::to_string(m.map_version()) + ": " + why);
  }
  for (std::size_t i = 0; i < m.obstacles().size(); ++i) {
    if (!m.obstacles()[i].moving()) continue;
    if (std::string why = moving_problem(m.obstacles()[i]); !why.empty()) {
      st.set_counter(runtime::Counter::kInvalidMapShapes, ++invalid_map_shapes_);
      st.set_note("invalid_map_shape", "map " + std::to_string(m.map_version()) + ": obstacles[" +
                                           std::to_string(i) + "] (moving), left out: " + why);
    }
  }
  from_msg(m, problem_, map_moving_);
  map_ = std::move(m);
  fresh_map_ = true;
}

void PlannerNode::on_contact(runtime::Status& st, const msg::Contact& c) {
  if (std::string why = contacts_.take(c); !why.empty()) {
    st.set_counter(runtime::Counter::kContactsRejected, ++contacts_rejected_);
    st.set_note("contact_rejected", "contact '" + c.id().substr(0, 64) + "': " + why);
  }
}

bool PlannerNode::cycle(runtime::Status& st, double now, runtime::Wake why, Inputs in,
                        const Emit<msg::PlannedPath>& emit) {
  for (const auto& c : in.contacts) on_contact(st, c);
  if (in.goal) on_goal(*in.goal);
  if (in.state) on_state(*in.state);
  const bool fresh = in.map.has_value();
  const double map_stamp_s = fresh ? in.map->header().stamp_s() : 0.0;
  if (fresh) on_map(st, std::move(*in.map));
  // One path per map; the rate is the watchdog for when maps stop coming. A wake that
  // brought no map (a match event, or a map an earlier cycle already took) plans nothing.
  if (!fresh && why == runtime::Wake::kInput) return false;
  Provenance from;
  msg::PlannedPath path = step(st, now, from);
  const double sent = emit(path, from);
  if (fresh) st.add_latency("hop", sent - map_stamp_s);  // map to path
  return fresh;
}

std::string PlannerNode::reached_reason(double nav_distance_m) const {
  // The planner sees only the navigation estimate: say how far the truth may be from it.
  char b[360];
  const double nav_tol = goal_->navigation_tolerance_m();
  if (nav_tol > 0) {
    std::snprintf(b, sizeof b,
                  "mission complete: the goal was reached by the navigation estimate (%.1f m "
                  "from it, tolerance %g m); the stated navigation tolerance is %g m, so the true "
                  "position may be up to %g m from the goal; holding station, waiting for a new "
                  "MissionGoal",
                  nav_distance_m, goal_->goal_tolerance_m(), nav_tol,
                  goal_->goal_tolerance_m() + nav_tol);
  } else {
    std::snprintf(b, sizeof b,
                  "mission complete: the goal was reached by the navigation estimate (%.1f m "
                  "from it, tolerance %g m); no navigation tolerance stated, the true position "
                  "may be further; holding station, waiting for a new MissionGoal",
                  nav_distance_m, goal_->goal_tolerance_m());
  }
  return b;
}

std::string PlannerNode::map_note(double now, bool map_late) const {
  if (!map_) return "no ObstacleMap yet: planned at " + config_rate() + " through unknown water";
  if (!map_late) return "";
  char b[160];
  std::snprintf(b, sizeof b,
                "no ObstacleMap for %.2f s: replanned at %s from the vehicle's motion "
                "through the map of ping %.2f s",
                now - map_->header().stamp_s(), config_rate().c_str(),
                map_->header().source_stamp_s());
  return b;
}

std::string PlannerNode::fly_turns(const planning::Plan& plan, const planning::Problem& pr,
                                   msg::PlannedPath& out) const {
  const auto& nav = state_->nav();
  const auto& gv = state_->ground_velocity_mps();
  const double course =
      std::hypot(gv.x(), gv.y()) > 0.2 ? std::atan2(gv.y(), gv.x()) : nav.psi_rad();
  planning::TurnLimits lim;
  lim.turn_rate_max_radps = params_.turn_rate_max_deg_s * std::numbers::pi / 180.0;
  lim.min_speed_mps = std::max(params_.turn_min_speed_mps, 1.5 * pr.c_v_mps);
  lim.lag_s = params_.turn_lag_s;
  lim.margin_m = params_.turn_margin_m;
  lim.coast_length_m = params_.coast_length_m;
  lim.full_rudder_radius_m = full_rudder_radius_m_;
  const planning::TurnCommand tc = planning::fly_turns(plan, pr, course, state_->u_mps(), lim);
  out.desired_speed_mps(tc.speed_mps);
  out.desired_heading_rad(tc.course_rad);
  return tc.note;
}

void PlannerNode::plan_to_goal(runtime::Status& ctx, bool map_late, const std::string& map_note,
                               msg::PlannedPath& out) {
  planning::Problem& pr = problem_;
  pr.start = {state_->nav().x_m(), state_->nav().y_m()};
  pr.goal = {goal_->goal_m().x(), goal_->goal_m().y()};
  pr.c_u_mps = goal_->desired_speed_mps();
  if (goal_->use_current_estimate()) {
    pr.c_v_mps = std::hypot(state_->current_mps().x(), state_->current_mps().y());
    pr.psi_c_rad = std::atan2(state_->current_mps().y(), state_->current_mps().x());
  } else {
    pr.c_v_mps = goal_->current_speed_mps();
    pr.psi_c_rad = goal_->current_direction_rad();
  }
  pr.goal_tolerance_m = goal_->goal_tolerance_m();
  // d_c comes with each map (what its C-obstacles were grown by); before the first, the goal's
  // holds, for the contacts planned against meanwhile.
  if (!map_) pr.clearance_m = goal_->clearance_m();
  // Contacts: planned against where they will be from the state's time on.
  pr.now_s = state_->header().stamp_s();
  contacts_.expire(pr.now_s);
  pr.moving = map_moving_;  // the modeller's tracks
  {
    // For the first leg's turn beside a vessel (problem.hpp): the course now and the radius
    // of a turn at the turn rate the planner assumes.
    const auto& gv = state_->ground_velocity_mps();
    pr.course_rad =
        std::hypot(gv.x(), gv.y()) > 0.2 ? std::atan2(gv.y(), gv.x()) : state_->nav().psi_rad();
    pr.turn_radius_m =
        std::max(state_->u_mps(), 0.3) / (params_.turn_rate_max_deg_s * std::numbers::pi / 180.0);
  }
  for (const auto& [id, c] : contacts_.contacts()) {
    planning::MovingObstacle m;
    m.shape = contact_shape(c);
    m.stamp_s = c.header().stamp_s();
    m.velocity_mps = {c.velocity_mps().x(), c.velocity_mps().y()};
    m.position_sigma_m = c.position_sigma_m();
    m.velocity_sigma_mps = c.velocity_sigma_mps();
    pr.moving.push_back(std::move(m));
  }
  const planning::Plan plan = planner_.plan(pr);
  fill(out, plan);
  if (plan.status == planning::Status::kGoalReached) {
    goal_reached_ = true;
    goal_reached_reason_ = reached_reason(geometry::bg::distance(pr.start, pr.goal));
    out.reason(goal_reached_reason_);
  }
  out.start_m().x(pr.start.x());
  out.start_m().y(pr.start.y());
  out.goal_m(goal_->goal_m());
  const bool moving = plan.status == planning::Status::kOk ||
                      plan.status == planning::Status::kEscaping ||
                      plan.status == planning::Status::kWallFollowing;
  double speed = goal_->desired_speed_mps();
  // A first leg planned slower to let a contact pass is flown at that speed.
  if (!plan.segments.empty() && plan.segments.front().speed_mps > 0) {
    speed = std::min(speed, plan.segments.front().speed_mps);
  }
  out.desired_speed_mps(moving ? speed : 0.0);
  const std::string turn_note = moving && params_.fly_turns ? fly_turns(plan, pr, out) : "";
  if (map_) out.map_version(map_->map_version());
  if (plan.status == planning::Status::kNoPath)
    ctx.set_counter(runtime::Counter::kNoPathCycles, ++no_path_);
  if (map_late) ctx.set_counter(runtime::Counter::kMapLateCycles, ++map_late_);
  // The clearance guard refused this cycle's path: counted and named (it must never happen).
  if (!plan.refused.empty()) {
    ctx.set_counter(runtime::Counter::kUnsafePathsRefused, ++unsafe_paths_);
    ctx.set_note("unsafe_path", plan.refused);
    runtime::warn("taut-planner: " + plan.refused);
  }
  // No path kept clear of a vessel: the evasion, counted, and why in a note while it lasts.
  if (plan.evasion) ctx.set_counter(runtime::Counter::kEvasionCycles, ++evasions_);
  ctx.set_note("evasion", plan.evasion ? plan.reason : "");
  if (!map_note.empty() && out.reason().empty()) out.reason(map_note);
  // A silent sonar is a fault: degraded, and the note says for how long.
  ctx.set_note("map_late", map_late ? map_note : "");
  ctx.set_degraded(map_late);
  ctx.set_mode(planning::status_name(plan.status));
  ctx.set_note("remark1", remark1_note_);
  ctx.set_note("turns", turn_note);
}

msg::PlannedPath PlannerNode::step(runtime::Status& ctx, double now, Provenance& from) {
  const auto t0 = std::chrono::steady_clock::now();
  msg::PlannedPath out;
  from = {};
  if (map_) from.ping_s = map_->header().source_stamp_s();
  if (state_) from.nav_s = state_->header().stamp_s();
  // A step on no fresh map is the watchdog's: no map came for 1.5 periods, and the plan goes
  // on from the vehicle's motion through the last one. Say so: a silent sonar is a fault.
  const bool map_late = map_ && !fresh_map_;
  fresh_map_ = false;
  if (!goal_ || !state_ || goal_reached_) {
    ctx.set_note("map_late", "");  // nothing is planned: no map is late
    ctx.set_degraded(false);
  }
  if (!goal_ || !state_) {
    out.status(msg::PATH_NO_GOAL);
    out.reason(!goal_ ? "no MissionGoal received yet" : "no VehicleState received yet");
    ctx.set_mode(!goal_ ? PlannerMode::kNoGoal : PlannerMode::kNoState);
  } else if (goal_reached_) {
    // The mission is complete: drifting out of the tolerance afterwards does not restart it.
    out.status(msg::PATH_GOAL_REACHED);
    out.reason(goal_reached_reason_);
    out.start_m().x(state_->nav().x_m());
    out.start_m().y(state_->nav().y_m());
    out.goal_m(goal_->goal_m());
    out.desired_speed_mps(0.0);
    ctx.set_mode(planning::status_name(planning::Status::kGoalReached));
  } else {
    plan_to_goal(ctx, map_late, map_note(now, map_late), out);
  }
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.planning_time_s(took);
  if (took > params_.budget_s) {
    ctx.set_counter(runtime::Counter::kCyclesOverBudget, ++over_budget_);
    ctx.report_error("cycle took " + std::to_string(took) + " s, over the " +
                     std::to_string(params_.budget_s) + " s budget");
  }
  return out;
}

}  // namespace taut::components
