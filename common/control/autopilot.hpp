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

#include <cstdint>
#include <string>

#include "common/control/heading_controller.hpp"
#include "common/control/speed_controller.hpp"

namespace taut::control {

enum class Mode { kIdle, kTracking, kSafeHold, kSafeStop };
const char* mode_name(Mode m);

// What the planner said (from PlannedPath).
enum class PathKind { kFollow, kGoalReached, kNoGoal, kNoPath };
struct PathInput {
  PathKind kind = PathKind::kFollow;
  double course_rad = 0.0;      // psi_d: course over ground to make good
  double speed_mps = 0.0;       // u_d: speed through water
  double source_stamp_s = 0.0;  // the sonar ping behind the path (sim time)
};

// What navigation said (from VehicleState).
struct NavInput {
  double psi_rad = 0.0, r_radps = 0.0;                   // heading, yaw rate
  double u_mps = 0.0, v_mps = 0.0;                       // velocity through water, body
  double ground_north_mps = 0.0, ground_east_mps = 0.0;  // velocity over ground, world
};

struct CurrentAssumption {
  double speed_mps = 0.0;
  double direction_rad = 0.0;  // toward which the water flows, world NED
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

  AutopilotOutput update(double now_s);

  Mode mode() const { return mode_; }
  const AutopilotCounters& counters() const { return counters_; }
  // The filtered current estimate (north, east) [m/s]; zero before any navigation.
  double estimate_north() const { return est_n_; }
  double estimate_east() const { return est_e_; }

 private:
  bool path_fresh(double now) const;
  void enter(Mode m, double now);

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
};

}  // namespace taut::control
