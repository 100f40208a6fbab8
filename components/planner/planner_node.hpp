#pragma once
// The planner's logic on Taut's samples, without DDS: the MissionGoal, VehicleState and
// ObstacleMap in, a PlannedPath out per step. It steps on every ObstacleMap (from the newest
// navigation pose), and without maps at its rate (Schedule: on trigger, at least at
// rate_hz). taut-planner wraps it with DDS readers and a writer; `taut sim` calls it directly.

#include <optional>

#include "common/planning/planner.hpp"
#include "common/status/schedule.hpp"
#include "common/status/status.hpp"
#include "components/common/contacts.hpp"
#include "components/common/polygon_msgs.hpp"
#include "components/common/provenance.hpp"
#include "taut/msg/mission_goal.h"
#include "taut/msg/obstacle_map.h"
#include "taut/msg/planned_path.h"
#include "taut/msg/vehicle_state.h"

namespace taut::components {

struct PlannerComponentParams {
  double rate_hz = 15.0;
  double budget_s = 0.0667;
  double turn_rate_max_deg_s = 5.0;
  planning::PlannerParams planner;  // the library's own (common/planning/problem.hpp)
  bool fly_turns = true;
  double turn_min_speed_mps = 0.6;
  double turn_lag_s = 4.0;
  double turn_margin_m = 0.0;
  double coast_length_m = 19.4;

  template <class V>
  void describe(V& v) {
    v.number("rate_hz", rate_hz, 1.0, 100.0,
             "replanning rate without ObstacleMaps (it replans on each map, and from the vehicle's "
             "motion at this rate once none came for 1.5 periods), sim time [Hz]");
    v.number("budget_s", budget_s, 0.001, 10.0,
             "compute budget of one cycle [s, wall]; cycles over it are counted in Health");
    v.number(
        "turn_rate_max_deg_s", turn_rate_max_deg_s, 0.1, 90.0,
        "the autopilot's turn-rate limit r_max, for R_min = u / r_max (Remark 1: d_c > 2 R_min)");
    v.section("planner", planner, "the VRBVG planner: ties, escapes, wall following");
    v.flag("fly_turns", fly_turns,
           "slow down for the turns ahead so that each fits within the clearance at R = u / "
           "r_max, slow before a reversal, and turn the long way when only that fits "
           "(false: always the mission's speed, the paper's method)");
    v.number("turn_min_speed_mps", turn_min_speed_mps, 0.1, 2.5,
             "the slowest speed asked for a turn (rudder authority; at least 1.5 x the current) "
             "[m/s]");
    v.number("turn_lag_s", turn_lag_s, 0.0, 10.0,
             "from a new heading to the full turn rate (the heading loop's lag) [s]");
    v.number("turn_margin_m", turn_margin_m, 0.0, 10.0,
             "how far a turn may reach into a C-obstacle (a share of the clearance's tolerance) "
             "[m]");
    v.number("coast_length_m", coast_length_m, 1.0, 1000.0,
             "coasting, the speed falls by a factor e over this distance (m / X_u|u|) [m]");
  }
};

// The planner's modes (Health) before it can plan; once it plans, its mode is the status of
// the last plan (planning::status_name: OK, NO_PATH, GOAL_REACHED, ESCAPING, WALL_FOLLOWING).
enum class PlannerMode { kNoGoal, kNoState };
constexpr const char* mode_name(PlannerMode m) {
  return m == PlannerMode::kNoGoal ? "NO_GOAL" : "NO_STATE";
}

class PlannerNode {
 public:
  // What a cycle takes: the newest of each input that came since the last cycle.
  struct Inputs {
    std::optional<msg::MissionGoal> goal;
    std::optional<msg::VehicleState> state;
    std::optional<msg::ObstacleMap> map;
    std::vector<msg::Contact> contacts;  // every report since the last cycle
  };

  explicit PlannerNode(const PlannerComponentParams& p);
  void start(runtime::Status& st);
  // One cycle, the same in taut-planner and in `taut sim` (docs/architecture.md): takes the
  // inputs, and plans on a fresh map, or at the rate once maps stop; a wake that brought no
  // map plans nothing. The path goes to `emit`, with where its data came from (the ping of the
  // map it used, none before the first map; the state it planned from), and the hop from the
  // map's stamp to the path's is recorded. Returns whether a map came.
  bool cycle(runtime::Status& st, double now, runtime::Wake why, Inputs in,
             const Emit<msg::PlannedPath>& emit);

  // The parts of a cycle, for tests.
  void on_goal(const msg::MissionGoal& g);
  void on_state(const msg::VehicleState& s) { state_ = s; }
  void on_map(runtime::Status& st, msg::ObstacleMap m);
  // A contact report: kept (the newest per id), or refused and counted.
  void on_contact(runtime::Status& st, const msg::Contact& c);
  // One plan at sim time `now`: the path to publish, and where its data came from.
  msg::PlannedPath step(runtime::Status& st, double now, Provenance& from);
  // When it cycles: on each map, at least at rate_hz.
  runtime::Schedule schedule() const { return {params_.rate_hz, true}; }

 private:
  PlannerComponentParams params_;
  planning::Planner planner_;
  std::optional<msg::MissionGoal> goal_;
  std::optional<msg::VehicleState> state_;
  std::optional<msg::ObstacleMap> map_;
  bool fresh_map_ = false;  // a map came since the last step
  // The problem planned every cycle. Its map part is set when a map comes, not copied each
  // cycle; the vehicle's position, the goal and the current are set on each.
  planning::Problem problem_;
  ShapeMemo c_obstacle_shapes_;  // checked as each map comes
  ContactBook contacts_;         // planned against where they will be (planning/moving.hpp)
  std::vector<planning::MovingObstacle> map_moving_;  // the last map's moving tracks
  std::uint64_t contacts_rejected_ = 0;
  std::string config_rate() const;
  std::uint64_t over_budget_ = 0, no_path_ = 0, map_late_ = 0, unsafe_paths_ = 0,
                invalid_map_shapes_ = 0, evasions_ = 0;
  std::string remark1_note_;     // empty while d_c > 2 R_min (Remark 1) holds
  double full_rudder_radius_m_;  // REMUS's steady full-rudder turn (the same at every speed)
  bool goal_reached_ = false;    // latched until the next MissionGoal: the mission is complete
  std::string goal_reached_reason_;
  std::string reached_reason(double nav_distance_m) const;
  // Why the path is planned without a fresh map ("" when one came).
  std::string map_note(double now, bool map_late) const;
  // Plans from the state to the goal into `out`, and reports it in `ctx`.
  void plan_to_goal(runtime::Status& ctx, bool map_late, const std::string& map_note,
                    msg::PlannedPath& out);
  // The speed and course that make the plan's turns flyable; returns the turn note.
  std::string fly_turns(const planning::Plan& plan, const planning::Problem& pr,
                        msg::PlannedPath& out) const;
};

}  // namespace taut::components
