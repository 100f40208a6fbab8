#include "common/control/autopilot.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "common/vehicle/velocity_triangle.hpp"

namespace taut::control {

const char* mode_name(Mode m) {
  switch (m) {
    case Mode::kIdle:
      return "IDLE";
    case Mode::kTracking:
      return "TRACKING";
    case Mode::kSafeHold:
      return "SAFE_HOLD";
    case Mode::kSafeStop:
      return "SAFE_STOP";
    case Mode::kStationKeeping:
      return "STATION_KEEPING";
  }
  return "?";
}

Autopilot::Autopilot(AutopilotParams p)
    : p_(std::move(p)), heading_(p_.heading), speed_(p_.speed) {}

void Autopilot::set_current_assumption(const CurrentAssumption& c, bool use_estimate) {
  p_.current = c;
  p_.estimate_current = use_estimate;
}

bool Autopilot::path_fresh(double now) const {
  if (!have_path_) return false;
  const double since = now - path_received_s_;
  const auto missed = static_cast<long>(std::floor(since / p_.path_deadline_s));
  return missed <= p_.max_deadline_misses && now - path_.source_stamp_s <= p_.max_data_age_s;
}

void Autopilot::on_path(const PathInput& path, double now) {
  path_ = path;
  have_path_ = true;
  path_received_s_ = now;
  // Only paths to follow count toward leaving a safe mode: a planner that restarted and has
  // not yet received the mission (NO_GOAL) is no reason to resume.
  const bool usable = path.kind == PathKind::kFollow || path.kind == PathKind::kGoalReached;
  fresh_streak_ = usable && now - path.source_stamp_s <= p_.max_data_age_s ? fresh_streak_ + 1 : 0;
}

void Autopilot::on_nav(const NavInput& nav, double now) {
  // Online current estimate: ground velocity minus the water-relative velocity in the world
  // frame, through a first-order low-pass filter.
  const double c = std::cos(nav.psi_rad), s = std::sin(nav.psi_rad);
  const double wn = nav.u_mps * c - nav.v_mps * s;
  const double we = nav.u_mps * s + nav.v_mps * c;
  const double raw_n = nav.ground_north_mps - wn, raw_e = nav.ground_east_mps - we;
  if (!estimate_started_) {
    est_n_ = raw_n;
    est_e_ = raw_e;
    estimate_started_ = true;
  } else {
    const double dt = std::max(0.0, now - nav_s_);
    const double a = 1.0 - std::exp(-dt / p_.current_filter_time_constant_s);
    est_n_ += a * (raw_n - est_n_);
    est_e_ += a * (raw_e - est_e_);
  }
  nav_ = nav;
  nav_s_ = now;
  have_nav_ = true;
}

void Autopilot::enter(Mode m, double now) {
  if (m == mode_) return;
  if (m == Mode::kSafeHold) ++counters_.safe_hold_entries;
  if (m == Mode::kSafeStop) ++counters_.safe_stop_entries;
  if (m == Mode::kTracking && (mode_ == Mode::kSafeHold || mode_ == Mode::kSafeStop)) {
    ++counters_.resumes;
  }
  if (m == Mode::kTracking || m == Mode::kSafeHold || m == Mode::kStationKeeping) {
    // Entering a steering mode from a neutral one: start the reference where the vehicle is.
    if (mode_ == Mode::kIdle || mode_ == Mode::kSafeStop)
      heading_.reset(nav_.psi_rad, nav_.r_radps);
  }
  if (m == Mode::kSafeHold || m == Mode::kSafeStop) fresh_streak_ = 0;
  if (m == Mode::kStationKeeping) station_heading_rad_ = nav_.psi_rad;
  mode_ = m;
  mode_since_s_ = now;
}

void Autopilot::transition(double now) {
  // Navigation that stopped coming makes steering blind: stop.
  const bool fresh = path_fresh(now);
  const bool nav_fresh = have_nav_ && now - nav_s_ <= p_.max_nav_age_s;
  if (!nav_fresh && mode_ != Mode::kIdle) enter(Mode::kSafeStop, now);
  switch (mode_) {
    case Mode::kIdle:
      // A goal already reached (an autopilot restarted at the goal) is held too.
      if (nav_fresh && fresh && path_.kind == PathKind::kFollow) enter(Mode::kTracking, now);
      if (nav_fresh && fresh && path_.kind == PathKind::kGoalReached)
        enter(Mode::kStationKeeping, now);
      break;
    case Mode::kTracking:
    case Mode::kStationKeeping:
      if (!fresh) {
        enter(Mode::kSafeHold, now);
      } else if (path_.kind == PathKind::kNoPath) {
        enter(Mode::kSafeStop, now);
      } else if (path_.kind == PathKind::kNoGoal) {
        // Under way, the planner lost the mission (it restarted): hold, as for stale paths.
        enter(Mode::kSafeHold, now);
      } else if (path_.kind == PathKind::kGoalReached) {
        enter(Mode::kStationKeeping, now);
      } else if (path_.kind == PathKind::kFollow) {
        enter(Mode::kTracking, now);  // a new goal
      }
      break;
    case Mode::kSafeHold:
    case Mode::kSafeStop:
      if (fresh && path_.kind == PathKind::kNoPath) {
        enter(Mode::kSafeStop, now);  // the planner says there is no way: stop, do not hold
      } else if (nav_fresh && fresh && fresh_streak_ >= p_.resume_after_paths) {
        if (path_.kind == PathKind::kFollow) {
          enter(Mode::kTracking, now);
        } else if (path_.kind == PathKind::kGoalReached) {
          enter(Mode::kStationKeeping, now);
        }
      } else if (mode_ == Mode::kSafeHold && now - mode_since_s_ >= p_.safe_hold_s) {
        enter(Mode::kSafeStop, now);
      }
      break;
  }
}

AutopilotOutput Autopilot::update(double now) {
  const double dt = last_update_s_ < 0.0 ? 0.0 : now - last_update_s_;
  last_update_s_ = now;
  AutopilotOutput out;
  transition(now);
  out.mode = mode_;

  // The current eq. 7 compensates for.
  double cn, ce;
  if (p_.estimate_current) {
    cn = est_n_;
    ce = est_e_;
  } else {
    cn = p_.current.speed_mps * std::cos(p_.current.direction_rad);
    ce = p_.current.speed_mps * std::sin(p_.current.direction_rad);
  }
  out.current_north_mps = cn;
  out.current_east_mps = ce;

  if (mode_ == Mode::kIdle || mode_ == Mode::kSafeStop || !have_nav_) {
    speed_.reset();
    out.heading_ref_rad = nav_.psi_rad;
    return out;  // propeller off, rudder neutral
  }

  // The approach, once begun, lasts while the path stays one known leg to the goal: the
  // distance shrinks as the vehicle turns into the current, and a check on every update
  // would hand it back to the path's course and speed half way round.
  if (mode_ != Mode::kTracking || !path_.goal_in_sight) {
    approach_ = false;
  } else if (!approach_) {
    approach_ = approaching(cn, ce);
  }
  if (mode_ == Mode::kStationKeeping || approach_) {
    station_keep(out, cn, ce, dt);
    // SAFE_HOLD from an approach holds the path's course (a leg known to be free), not the
    // heading into the current, which may point across it.
    if (approach_) hold_course_rad_ = path_.course_rad;
    return out;
  }

  double course, speed;
  if (mode_ == Mode::kTracking) {
    course = path_.course_rad;
    speed = path_.speed_mps;
    hold_course_rad_ = course;
    tracked_once_ = true;
  } else {
    course = tracked_once_ ? hold_course_rad_ : nav_.psi_rad;
    speed =
        std::min(p_.safe_speed_mps, path_.speed_mps > 0.0 ? path_.speed_mps : p_.safe_speed_mps);
  }
  // Eq. (7) with the vehicle's actual speed through water (the triangle's c_u); before the
  // vehicle is moving, the commanded speed.
  const double c_u = std::max(nav_.u_mps, 0.5 * speed);
  const auto sol = vehicle::heading_for_course(course, c_u, std::hypot(cn, ce), std::atan2(ce, cn));
  out.course_feasible = sol.feasible;
  if (!sol.feasible) ++counters_.infeasible_updates;
  out.heading_ref_rad = sol.heading_rad;
  out.speed_ref_mps = speed;
  out.rudder_rad = heading_.update(sol.heading_rad, nav_.psi_rad, nav_.r_radps, nav_.u_mps, dt);
  out.thrust_n = speed_.update(speed, nav_.u_mps, dt);
  return out;
}

bool Autopilot::approaching(double cn, double ce) const {
  const StationKeepingParams& k = p_.station;
  const double c = std::hypot(cn, ce);
  if (!hold_station_ || !k.approach || c < k.min_speed_mps) return false;
  const double e = std::hypot(path_.goal_north_m - nav_.north_m, path_.goal_east_m - nav_.east_m);
  const double r_max = p_.heading.turn_rate_max_radps;
  const double turn =
      std::abs(std::remainder(std::atan2(-ce, -cn) - nav_.psi_rad, 2.0 * std::numbers::pi));
  const double reach = c * (turn / r_max + k.approach_lag_s) +
                       k.min_speed_mps / r_max * std::sin(std::min(turn, std::numbers::pi / 2));
  return e <= reach;
}

void Autopilot::station_keep(AutopilotOutput& out, double cn, double ce, double dt) {
  const StationKeepingParams& k = p_.station;
  const double en = path_.goal_north_m - nav_.north_m, ee = path_.goal_east_m - nav_.east_m;
  const double e = std::hypot(en, ee);
  // v_d = k e, saturated to v_max; w = v_d - c, the velocity through the water that makes it.
  const double scale = e > 0.0 ? std::min(k.gain_1ps, k.max_ground_speed_mps / e) : 0.0;
  const double wn = scale * en - cn, we = scale * ee - ce;
  const double w = std::hypot(wn, we);
  if (w >= k.min_command_mps) station_heading_rad_ = std::atan2(we, wn);
  const double speed = std::max(k.min_speed_mps, std::min(w, k.max_speed_mps));
  out.course_feasible = w <= k.max_speed_mps;
  if (!out.course_feasible) ++counters_.infeasible_updates;
  // SAFE_HOLD from here holds this heading's course at the safe speed.
  hold_course_rad_ = station_heading_rad_;
  tracked_once_ = true;
  out.heading_ref_rad = station_heading_rad_;
  out.speed_ref_mps = speed;
  out.rudder_rad =
      heading_.update(station_heading_rad_, nav_.psi_rad, nav_.r_radps, nav_.u_mps, dt);
  out.thrust_n = speed_.update(speed, nav_.u_mps, dt);
}

}  // namespace taut::control
