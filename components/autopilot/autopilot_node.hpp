#pragma once
// The autopilot's logic on Taut's samples, without DDS: MissionGoal (the current to assume),
// VehicleState and PlannedPath in, an ActuatorCommand out per step from control::Autopilot.
// It steps on each VehicleState (its control loop) and on each PlannedPath (so a new plan
// reaches the rudder at once), and at least at rate_hz (the fail-safe's clock when inputs
// stop). taut-autopilot wraps it with DDS; `taut sim` calls it directly.

#include <optional>
#include <string>
#include <vector>

#include "common/control/autopilot.hpp"
#include "common/status/schedule.hpp"
#include "common/status/status.hpp"
#include "components/common/provenance.hpp"
#include "taut/msg/actuator_command.h"
#include "taut/msg/mission_goal.h"
#include "taut/msg/planned_path.h"
#include "taut/msg/vehicle_state.h"

namespace taut::components {

// Where the autopilot takes the current it corrects for (eq. 7).
enum class CurrentSource { kMission, kAssumed, kEstimate };

struct AutopilotComponentParams {
  double rate_hz = 20.0;
  struct Current {
    CurrentSource source = CurrentSource::kMission;
    double speed_mps = 0.0, direction_deg = 0.0;
    double filter_time_constant_s = 20.0;
    template <class V>
    void describe(V& v) {
      v.choice("source", source,
               {{"mission", CurrentSource::kMission},
                {"assumed", CurrentSource::kAssumed},
                {"estimate", CurrentSource::kEstimate}},
               "mission: the MissionGoal's assumption or estimate flag (until one arrives, the "
               "assumed values below); assumed: speed_mps and direction_deg (Assumption 2); "
               "estimate: ground velocity minus water velocity, filtered");
      v.number("speed_mps", speed_mps, 0.0, 3.0, "assumed current speed [m/s]");
      v.number("direction_deg", direction_deg, -360.0, 360.0,
               "assumed direction the water flows toward, clockwise from north [deg]");
      v.number("filter_time_constant_s", filter_time_constant_s, 0.1, 1000.0,
               "low-pass time constant of the online estimate [s]");
    }
  } current;
  struct FailSafe {
    double path_deadline_s = 0.1;
    int max_deadline_misses = 3;
    double max_data_age_s = 1.0;
    double safe_speed_mps = 0.8;
    double safe_hold_s = 10.0;
    int resume_after_paths = 3;
    double max_nav_age_s = 0.5;
    template <class V>
    void describe(V& v) {
      v.number("path_deadline_s", path_deadline_s, 0.005, 10.0,
               "a PlannedPath is due within this long of the previous one [s, sim time]");
      v.integer("max_deadline_misses", max_deadline_misses, 0, 1000,
                "deadlines missed in a row before SAFE_HOLD");
      v.number("max_data_age_s", max_data_age_s, 0.01, 60.0,
               "a path whose sonar ping (its source) is older than this is stale [s, sim time]");
      v.number("safe_speed_mps", safe_speed_mps, 0.0, 2.5, "SAFE_HOLD speed through water [m/s]");
      v.number("safe_hold_s", safe_hold_s, 0.0, 600.0,
               "SAFE_HOLD lasts this long, then SAFE_STOP [s]");
      v.integer("resume_after_paths", resume_after_paths, 1, 1000,
                "fresh paths in a row needed to leave a safe mode");
      v.number(
          "max_nav_age_s", max_nav_age_s, 0.05, 60.0,
          "VehicleState older than this: SAFE_STOP (steering blind is not safe) [s, sim time]");
    }
  } fail_safe;
  control::StationKeepingParams station;
  control::HeadingControllerParams heading;
  control::SpeedControllerParams speed;

  template <class V>
  void describe(V& v) {
    v.number(
        "rate_hz", rate_hz, 20.0, 200.0,
        "the least ActuatorCommand rate (it commands on each VehicleState and PlannedPath, and "
        "at this rate once neither came for 1.5 periods), sim time [Hz]");
    v.section("current", current, "the current eq. 7 compensates for");
    v.section("fail_safe", fail_safe, "stale-path handling");
    v.section("station", station,
              "at the goal: hold position against the current (a loiter circle in still water)");
    v.section("heading", heading, "heading controller");
    v.section("speed", speed, "speed controller");
  }
};

class AutopilotNode {
 public:
  // What a cycle takes: the newest goal, and every state and path that came since the last
  // cycle, oldest first.
  struct Inputs {
    std::optional<msg::MissionGoal> goal;
    std::vector<msg::VehicleState> states;
    std::vector<msg::PlannedPath> paths;
  };

  explicit AutopilotNode(const AutopilotComponentParams& p);
  void start(runtime::Status& st);
  // One cycle, the same in taut-autopilot and in `taut sim` (docs/architecture.md): a command
  // per state and per path, and at the rate when both stop (the fail-safe's clock); a wake
  // that brought neither commands nothing. The command goes to `emit`, then published()
  // records its latencies. Returns whether a state or a path came.
  bool cycle(runtime::Status& st, double now, runtime::Wake why, const Inputs& in,
             const Emit<msg::ActuatorCommand>& emit);

  // The parts of a cycle, for tests.
  void on_goal(const msg::MissionGoal& g);
  void on_state(const msg::VehicleState& s);
  void on_path(const msg::PlannedPath& p, double now);
  // One step at sim time `now`: the command to publish, and where its data came from (the
  // ping behind the path it follows, none unless tracking a path planned on a map; the state
  // it steered from).
  msg::ActuatorCommand step(runtime::Status& st, double now, Provenance& from);
  control::Mode mode() const { return autopilot_.mode(); }
  // When it steps: on each VehicleState and PlannedPath, at least at rate_hz.
  runtime::Schedule schedule() const { return {params_.rate_hz, true}; }
  // The command of the last step went out at `stamp_s`; `path_stamp_s` is the stamp of the
  // path taken for it (< 0: none). Into st's latencies [s, sim time]:
  //   reaction  the ping to the first command derived from it (a path planned on a map);
  //   hop       a path's stamp to the command it produced;
  //   ping_age  every command's stamp less its ping's, while tracking (an age: sim time);
  //   nav_age   every command's stamp less its navigation state's (an age: sim time).
  void published(runtime::Status& st, double stamp_s, const Provenance& from, double path_stamp_s);

 private:
  AutopilotComponentParams params_;
  control::Autopilot autopilot_;
  double path_source_stamp_s_ = 0.0;
  double nav_stamp_s_ = 0.0;  // of the newest VehicleState
  bool have_nav_ = false;
  bool path_from_map_ = false;    // the newest path was planned on an ObstacleMap
  double reacted_ping_s_ = -1.0;  // the ping of the last reaction measured
};

}  // namespace taut::components
