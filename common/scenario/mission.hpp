#pragma once
// Mission files (deploy/missions/*.yaml): what `taut run` flies: a scenario (the true world,
// start and goal), the MissionGoal's speed, clearance d_c and current assumption, the true
// current and navigation errors of the simulated vehicle, and when the run ends.

#include <string>
#include <string_view>

#include "common/geometry/geometry.hpp"
#include "common/scenario/scenario.hpp"
#include "common/vehicle/current_model.hpp"

namespace taut::scenario {

struct MissionCurrentParams {
  vehicle::CurrentKind model = vehicle::CurrentKind::kConstant;
  double speed_mps = 0.5144;   // 1 knot, the paper's section IV
  double direction_deg = 180;  // psi_c = pi: flowing toward south
  bool use_estimate = false;
  template <class V>
  void describe(V& v) {
    v.choice("model", model, vehicle::current_kind_names(),
             "true current of the simulated sea: constant or Gauss-Markov around the mean");
    v.number("speed_mps", speed_mps, 0, 3, "mean current speed u_c [m/s]");
    v.number("direction_deg", direction_deg, -360, 360,
             "direction the water flows toward psi_c, clockwise from north [deg]");
    v.flag("use_estimate", use_estimate,
           "the autopilot estimates the current online instead of assuming the mean");
  }
};

struct MissionNavigationParams {
  double position_noise_m = 0;
  double drift_north_mps = 0;
  double drift_east_mps = 0;
  double tolerance_m = 1;
  template <class V>
  void describe(V& v) {
    v.number("position_noise_m", position_noise_m, 0, 50,
             "standard deviation per axis of the navigation position noise [m]");
    v.number("drift_north_mps", drift_north_mps, -1, 1, "north velocity bias of navigation [m/s]");
    v.number("drift_east_mps", drift_east_mps, -1, 1, "east velocity bias of navigation [m/s]");
    v.number("tolerance_m", tolerance_m, 0, 100,
             "stated navigation tolerance: the run passes its clearance check when the true "
             "minimum clearance is at least clearance_m minus this [m]");
  }
};

// Where the mission's NED origin is on the earth (for charts: Foxglove's Map panel, the
// bridge's /location). Unknown by default: a simulated basin needs none.
struct MissionDatumParams {
  bool known = false;
  double latitude_deg = 0;
  double longitude_deg = 0;
  template <class V>
  void describe(V& v) {
    v.flag("known", known, "the NED origin's latitude and longitude below are known");
    v.number("latitude_deg", latitude_deg, -90, 90, "latitude of the NED origin [deg, WGS 84]");
    v.number("longitude_deg", longitude_deg, -180, 180,
             "longitude of the NED origin [deg, WGS 84]");
  }
};

// Letters, digits, '_', '.' and '-' only, not empty, not "." or "..": safe as a file name.
bool is_plain_name(std::string_view name);

struct MissionParams {
  std::string name = "example";
  std::string description = "one obstacle between start and goal";
  std::string scenario = "deploy/scenarios/fig6a.yaml";
  double speed_mps = 1.5;
  double clearance_m = geometry::kDefaultClearanceM;
  double goal_tolerance_m = 5;
  double timeout_s = 900;
  double collision_distance_m = 0.8;
  bool hold_station = false;
  MissionCurrentParams current;
  MissionNavigationParams navigation;
  MissionDatumParams datum;
  template <class V>
  void describe(V& v) {
    v.text("name", name, "mission name (MissionGoal.mission_id, the run folder's prefix)");
    v.text("description", description, "what the mission shows");
    v.file("scenario", scenario,
           "scenario file: true obstacles, start and goal (relative: to the working directory, "
           "else beside the mission, else in share/taut, the installed deploy/)");
    v.number("speed_mps", speed_mps, 0.1, 2.5, "desired speed through water c_u [m/s]");
    v.number("clearance_m", clearance_m, 0, 500, "clearance d_c, growth into C-obstacles [m]");
    v.number("goal_tolerance_m", goal_tolerance_m, 0.1, 1000,
             "the goal counts as reached within this distance [m]");
    v.number("timeout_s", timeout_s, 1, 1e6, "the run fails after this much sim time [s]");
    v.number("collision_distance_m", collision_distance_m, 0, 10,
             "a collision: the true position comes this close to a true obstacle (half the "
             "REMUS beam plus margin) [m]");
    v.flag("hold_station", hold_station,
           "the mission holds the goal once reached: the vehicle turns into the current before "
           "it (the station-keeping approach); false: it arrives on the planned course "
           "(taut sim --hold-s sets it)");
    v.section("current", current, "the sea current");
    v.section("navigation", navigation, "navigation errors of the simulated vehicle");
    v.section("datum", datum, "the geodetic position of the NED origin (MissionGoal)");
  }
  // The name becomes a folder name (runs/NAME-...): never a path.
  template <class C>
  void validate(C& c) const {
    c.require(is_plain_name(name), "name",
              "'" + name +
                  "': use only letters, digits, '_', '.' and '-' (it names the run "
                  "folder)");
  }
};

struct Mission {
  MissionParams params;
  std::string file;
  Scenario scenario;          // loaded from params.scenario
  std::string scenario_file;  // where it was found
};

// Loads the mission and its scenario; throws config::ConfigError listing every problem.
Mission load_mission(const std::string& path);

}  // namespace taut::scenario
