#pragma once
// What `taut run` and `taut sim` share about a mission: each component's config with the
// mission's values put in (same keys, same values, whether written to a file for a process or
// loaded in-process), and how a mission ended, read from the vehicle's judgment of the truth.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>

#include <yaml-cpp/yaml.h>

#include "common/geometry/geometry.hpp"
#include "common/scenario/mission.hpp"
#include "taut/msg/mission_goal.h"
#include "taut/msg/vehicle_state.h"

namespace taut::harness {

// The five components, in launch order.
inline constexpr const char* kComponentNames[] = {"vehicle", "sonar", "modeller", "planner",
                                                  "autopilot"};

// Component config files given with `--config COMPONENT=FILE[,COMPONENT=FILE...]` (taut run,
// taut sim, taut soak): each replaces the component's built-in defaults, and the mission's
// values still go on top (the scenario, start, current, navigation errors, seeds).
using ConfigFiles = std::map<std::string, std::string>;  // component -> file
// Throws std::invalid_argument naming the entry and what was expected: a known component,
// given once, and a regular file that exists.
ConfigFiles parse_config_files(const std::string& option);
// The YAML a component's config starts from: FILE's text for a component in `files`, else
// `defaults`.
std::string config_base(const ConfigFiles& files, const std::string& component,
                        const std::string& defaults);

// A component's complete config (its example YAML) with the mission's values in. `seed`, if
// non-zero, replaces every random seed (sonar noise, current, navigation errors).
YAML::Node mission_config(const std::string& component, const std::string& example_yaml,
                          const scenario::Mission& m, std::uint32_t seed);

// Loads a mission file (looked up as runtime::find_data_file does). On failure prints the
// error, naming file, line and key for a bad file, and returns false (the command exits 2).
bool load_mission_or_report(const char* tool, const std::string& path, scenario::Mission& out);

// The way back: `m` with start and goal swapped (a soak flies there and back with the same
// processes).
scenario::Mission return_leg(const scenario::Mission& m);

// The MissionGoal that starts flying `m` (goal, tolerance, speed, d_c, current), header
// unset: the same sample for `taut run`, which publishes it, and `taut sim`, which hands it on.
msg::MissionGoal mission_goal(const scenario::Mission& m);

// How a mission (or a soak's leg) ended. The names are what recordings, summaries and
// batch.csv carry.
// kLeftGoal: `taut sim --hold-s`, the goal was reached but the true position left its
// tolerance while holding it.
enum class Outcome {
  kGoalReached,
  kCollision,
  kTimeout,
  kInterrupted,
  kFailed,
  kFailedToStart,
  kLeftGoal
};
std::string_view to_string(Outcome o);
std::optional<Outcome> parse_outcome(std::string_view name);
// The exit status of `taut run` and `taut sim` for an outcome: 0 goal reached, 3 collision,
// 4 timeout, 6 left the goal while holding it, 130 interrupted, 5 otherwise.
int exit_status(Outcome o);

// How a leg ended, as the vehicle judged it from the truth (VehicleState.goal_reached_s and
// collided_s for the MissionGoal stamped `goal_stamp_s`): the same for `taut run`, whose
// recorder may lose samples, and `taut sim`. None while it flies on.
struct Judged {
  Outcome outcome = Outcome::kFailed;  // kGoalReached or kCollision
  std::string reason;
  double at_s = 0;  // [s, sim time] when
};
std::optional<Judged> judged(const msg::VehicleState& s, double goal_stamp_s,
                             const scenario::MissionParams& p);
// The same with a hold (`taut sim --hold-s`): the leg flies on for `hold_s` after the goal was
// reached; a collision before the end is a collision, then the largest true distance from the
// goal since it was reached (VehicleState.goal_hold_m) decides: kGoalReached within the goal
// tolerance, else kLeftGoal. None while it flies on.
std::optional<Judged> judged_hold(const msg::VehicleState& s, double goal_stamp_s,
                                  const scenario::MissionParams& p, double hold_s);
// A leg that ran out of time (`timeout_s` of sim time after its goal).
Judged timed_out(double timeout_s, double at_s);

}  // namespace taut::harness
