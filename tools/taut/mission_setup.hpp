#pragma once
// What `taut run` and `taut sim` share about a mission: each component's config with the
// mission's values put in (same keys, same values, whether written to a file for a process or
// loaded in-process), and the judge that ends a mission (goal reached, collision).

#include <cstdint>
#include <string>

#include <yaml-cpp/yaml.h>

#include "common/geometry/geometry.hpp"
#include "common/scenario/mission.hpp"
#include "taut/msg/vehicle_state.h"

namespace taut::cli {

// The five components, in launch order.
inline constexpr const char* kComponentNames[] = {"vehicle", "sonar", "modeller", "planner",
                                                  "autopilot"};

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

// Ends a mission from the true vehicle state.
class MissionJudge {
 public:
  explicit MissionJudge(const scenario::Mission& m);
  void check(const msg::VehicleState& s);
  bool reached() const { return reached_; }
  bool collided() const { return collided_; }
  double min_clearance_m() const { return min_clearance_m_; }

 private:
  geometry::MultiPolygon obstacles_;
  geometry::Point goal_;
  double tolerance_m_, collision_m_;
  double min_clearance_m_ = 1e18;
  bool reached_ = false, collided_ = false;
};

}  // namespace taut::cli
