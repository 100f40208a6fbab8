#pragma once
// The autopilot as a pure library (PX4's PositionControl shape): the component hands it the
// newest planned path and vehicle state with their times, and asks for actuator demands.
//
//   psi_d, u_d (planner) --eq. 7--> psi_r --HeadingController--> rudder
//                                    u_d --SpeedController-----> thrust
//
// The current used by eq. 7 is either the assumed one (the paper's Assumption 2, from config
// or the MissionGoal) or an online estimate: ground velocity minus the velocity through the
// water, low-pass filtered (beyond the paper).
//
// Fail-safe: paths are fresh while they keep arriving within path_deadline_s (at most
// max_deadline_misses deadlines missed in a row) and their ping age (now - source stamp)
// stays within max_data_age_s. When they stop being fresh the autopilot enters SAFE_HOLD
// (hold the last course at safe_speed_mps), then SAFE_STOP after safe_hold_s (propeller off,
// rudder neutral). A fresh PATH_NO_PATH, or navigation older than max_nav_age_s, stops at
// once. It returns to TRACKING after resume_after_paths fresh paths in a row.
//
// At the goal (beyond the paper): a torpedo vehicle cannot hover, and a stopped propeller in
// a current drifts it back into the obstacles it avoided. On PATH_GOAL_REACHED the autopilot
// keeps station on the goal the path names (STATION_KEEPING), from the navigation position:
//   e = goal - p_nav,  v_d = k e saturated to v_max  (ground velocity to make good)
//   w = v_d - c                                        (velocity through the water, c as eq. 7)
//   psi_cmd = atan2(w_e, w_n),  u_cmd = clamp(|w|, u_min, u_max)
// In a current the vehicle points into it and makes good v_d; in still water |w| < u_min and
// the law is a pure pursuit of the goal, which settles into a circle of radius about
// u_min / r_max around it (a loiter). Where |w| is below min_command_mps the last heading is
// kept. Stale paths or navigation leave it for SAFE_HOLD / SAFE_STOP as from TRACKING.
//
// The approach: a vehicle that reaches the goal on a course away from the current must then
// turn into it, and the current carries it off while it turns (0.5 m/s for the 36 s of a
// reversal at 5 deg/s: 18 m). So, tracking a path that is one free leg to the goal, the
// autopilot flies the same law from the distance
//   D = c (|psi_into - psi| / r_max + t_lag) + (u_min / r_max) sin(min(|psi_into - psi|, 90 deg))
// (what the current carries it while it turns, and how far forward the turn itself reaches),
// stays under it while the path remains that one leg, and arrives pointing into the current.
// Against the current D is the lag's share only, and in water slower than u_min (nothing to point
// into) there is no approach. Its mode stays TRACKING until the planner says the goal is reached.

#include <cstdint>
#include <string>

#include "common/control/heading_controller.hpp"
#include "common/control/speed_controller.hpp"

namespace taut::control {

enum class Mode { kIdle, kTracking, kSafeHold, kSafeStop, kStationKeeping };
const char* mode_name(Mode m);

// What the planner said (from PlannedPath).
enum class PathKind { kFollow, kGoalReached, kNoGoal, kNoPath };
struct PathInput {
  PathKind kind = PathKind::kFollow;
  double course_rad = 0.0;                       // psi_d: course over ground to make good
  double speed_mps = 0.0;                        // u_d: speed through water
  double source_stamp_s = 0.0;                   // the sonar ping behind the path (sim time)
  double goal_north_m = 0.0, goal_east_m = 0.0;  // q_goal, world NED (station keeping)
  bool goal_in_sight = false;  // the path is one known, free leg to the goal (the approach may
                               // start)
};

// What navigation said (from VehicleState).
struct NavInput {
  double psi_rad = 0.0, r_radps = 0.0;                   // heading, yaw rate
  double u_mps = 0.0, v_mps = 0.0;                       // velocity through water, body
  double ground_north_mps = 0.0, ground_east_mps = 0.0;  // velocity over ground, world
  double north_m = 0.0, east_m = 0.0;                    // position, world NED
};

struct CurrentAssumption {
  double speed_mps = 0.0;
  double direction_rad = 0.0;  // toward which the water flows, world NED
};

// The station-keeping law at the goal (see the top of this file).
struct StationKeepingParams {
  double gain_1ps = 0.02;             // k [1/s]: ground velocity asked per metre of error
  double max_ground_speed_mps = 0.2;  // v_max [m/s]: below current - u_min, so it never turns
                                      // downstream to chase a small upstream error
  double min_speed_mps = 0.3;         // u_min [m/s]: the rudder keeps authority
  double max_speed_mps = 1.5;         // u_max [m/s]
  double min_command_mps = 0.02;      // |w| below this keeps the last heading [m/s]
  bool approach = true;               // start the law before the goal (see the top of the file)
  double approach_lag_s = 8.0;        // t_lag [s]: the heading loop's lag and the slowing (4 s
                                      // left a quartering 0.5 m/s current at 5.19 m)

  template <class V>
  void describe(V& v) {
    v.number("gain_1ps", gain_1ps, 0.0001, 1.0,
             "ground velocity made good toward the goal per metre of position error [1/s]");
    v.number("max_ground_speed_mps", max_ground_speed_mps, 0.0, 2.0,
             "largest ground velocity asked toward the goal [m/s]");
    v.number(
        "min_speed_mps", min_speed_mps, 0.1, 2.5,
        "least speed through water, so the rudder keeps authority; in still water the "
        "vehicle circles the goal at this speed, radius about min_speed / turn_rate_max [m/s]");
    v.number("max_speed_mps", max_speed_mps, 0.1, 2.5, "largest speed through water [m/s]");
    v.number("min_command_mps", min_command_mps, 0.0, 1.0,
             "a water velocity command below this keeps the last heading [m/s]");
    v.flag("approach", approach,
           "with the goal in sight, start the law as far before the goal as the current "
           "carries the vehicle while it turns into it (false: at the goal)");
    v.number("approach_lag_s", approach_lag_s, 0.0, 60.0,
             "the heading loop's lag the approach allows for [s]");
  }
};

struct AutopilotParams {
  HeadingControllerParams heading;
  SpeedControllerParams speed;
  bool estimate_current = false;  // false: the assumed current; true: the estimate
  CurrentAssumption current;      // used unless estimate_current
  double current_filter_time_constant_s = 20.0;
  double path_deadline_s = 0.1;  // 1.5 periods of 15 Hz
  int max_deadline_misses = 3;
  double max_data_age_s = 1.0;
  double safe_speed_mps = 0.8;
  double safe_hold_s = 10.0;
  int resume_after_paths = 3;
  double max_nav_age_s = 0.5;  // older navigation: SAFE_STOP
  StationKeepingParams station;
};

struct AutopilotOutput {
  double thrust_n = 0.0;
  double rudder_rad = 0.0;
  Mode mode = Mode::kIdle;
  double heading_ref_rad = 0.0;  // psi_r after current compensation
  double speed_ref_mps = 0.0;
  bool course_feasible = true;  // false: the current is too strong for the course
  double current_north_mps = 0.0, current_east_mps = 0.0;  // current used by eq. 7
};

struct AutopilotCounters {
  std::uint64_t safe_hold_entries = 0;
  std::uint64_t safe_stop_entries = 0;
  std::uint64_t resumes = 0;
  std::uint64_t infeasible_updates = 0;
};

class Autopilot {
 public:
  explicit Autopilot(AutopilotParams p);

  void on_path(const PathInput& path, double now_s);
  void on_nav(const NavInput& nav, double now_s);
  // The assumed current (e.g. from the MissionGoal); optionally switches to the estimate.
  void set_current_assumption(const CurrentAssumption& c, bool use_estimate);
  // The mission holds the goal once reached (MissionGoal.hold_station): only then does the
  // vehicle turn into the current before the goal (the approach); a mission that only reaches
  // the goal arrives on the planned course.
  void set_hold_station(bool hold) { hold_station_ = hold; }

  AutopilotOutput update(double now_s);

  Mode mode() const { return mode_; }
  const AutopilotCounters& counters() const { return counters_; }
  // The filtered current estimate (north, east) [m/s]; zero before any navigation.
  double estimate_north() const { return est_n_; }
  double estimate_east() const { return est_e_; }

 private:
  bool path_fresh(double now) const;
  void enter(Mode m, double now);
  // The mode transitions of one update (the fail-safe state machine, docs/commands.md).
  void transition(double now);
  // Close enough to the goal in sight to start the station-keeping law (update() checks
  // TRACKING and the goal in sight).
  bool approaching(double cn, double ce) const;
  // STATION_KEEPING's law, with the current (cn, ce) eq. 7 would use.
  void station_keep(AutopilotOutput& out, double cn, double ce, double dt);

  AutopilotParams p_;
  HeadingController heading_;
  SpeedController speed_;
  Mode mode_ = Mode::kIdle;
  AutopilotCounters counters_;

  bool have_path_ = false, have_nav_ = false;
  PathInput path_;
  double path_received_s_ = 0.0;
  int fresh_streak_ = 0;
  NavInput nav_;
  double nav_s_ = 0.0;
  bool estimate_started_ = false;
  double est_n_ = 0.0, est_e_ = 0.0;
  double last_update_s_ = -1.0;
  double mode_since_s_ = 0.0;
  double hold_course_rad_ = 0.0;
  bool tracked_once_ = false;
  double station_heading_rad_ = 0.0;  // the last station-keeping heading command
  bool approach_ = false;             // TRACKING under the station-keeping law
  bool hold_station_ = false;         // the mission holds the goal (set_hold_station)
};

}  // namespace taut::control
