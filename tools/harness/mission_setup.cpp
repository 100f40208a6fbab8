#include "tools/harness/mission_setup.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "common/config/config.hpp"
#include "common/util/data_path.hpp"
#include "common/util/text.hpp"

namespace taut::harness {

YAML::Node mission_config(const std::string& name, const std::string& example_yaml,
                          const scenario::Mission& m, std::uint32_t seed) {
  const auto& p = m.params;
  const auto& sc = m.scenario;
  const std::string scenario_file = std::filesystem::weakly_canonical(m.scenario_file).string();
  bool any_known = false;
  for (const auto& o : sc.obstacles) any_known = any_known || o.known;
  YAML::Node y = YAML::Load(example_yaml);
  if (name == "vehicle") {
    y["judge"]["scenario"] = scenario_file;
    y["judge"]["collision_distance_m"] = p.collision_distance_m;
    y["start"]["x_m"] = sc.start.x();
    y["start"]["y_m"] = sc.start.y();
    y["start"]["heading_deg"] = sc.start_heading_rad * 180.0 / std::numbers::pi;
    y["current"]["model"] = vehicle::name_of(p.current.model);
    y["current"]["speed_mps"] = p.current.speed_mps;
    y["current"]["direction_deg"] = p.current.direction_deg;
    y["navigation"]["position_noise_m"] = p.navigation.position_noise_m;
    y["navigation"]["drift_north_mps"] = p.navigation.drift_north_mps;
    y["navigation"]["drift_east_mps"] = p.navigation.drift_east_mps;
    if (seed != 0) {
      y["current"]["seed"] = seed % 2147483647u;
      y["navigation"]["seed"] = seed;
    }
  } else if (name == "sonar") {
    y["scenario"] = scenario_file;
    if (seed != 0) y["sonar"]["seed"] = seed;
  } else if (name == "modeller") {
    // d_c is not written here: it comes with the MissionGoal, its one route.
    y["known_obstacles_scenario"] = any_known ? scenario_file : std::string();
    // The navigation's stated error is the simulated vehicle's noise, unless the config
    // states more.
    if (p.navigation.position_noise_m > y["modeller"]["position_sigma_m"].as<double>(0.0))
      y["modeller"]["position_sigma_m"] = p.navigation.position_noise_m;
  }
  return y;
}

ConfigFiles parse_config_files(const std::string& option) {
  ConfigFiles out;
  for (const std::string& entry : util::split(option, ',')) {
    const auto eq = entry.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == entry.size()) {
      throw std::invalid_argument("--config: expected COMPONENT=FILE, got '" + entry + "'");
    }
    const std::string component = entry.substr(0, eq), file = entry.substr(eq + 1);
    bool known = false;
    for (const char* c : kComponentNames) known = known || component == c;
    if (!known) {
      throw std::invalid_argument("--config: no component '" + component +
                                  "' (expected vehicle, sonar, modeller, planner or autopilot)");
    }
    if (out.count(component)) {
      throw std::invalid_argument("--config: " + component + " is given twice");
    }
    if (const std::string why = config::check_regular_file(file); !why.empty()) {
      throw std::invalid_argument("--config " + component + "=" + file + ": " + why);
    }
    out[component] = file;
  }
  return out;
}

std::string config_base(const ConfigFiles& files, const std::string& component,
                        const std::string& defaults) {
  const auto it = files.find(component);
  if (it == files.end()) return defaults;
  std::ifstream in(it->second);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in && !in.eof()) throw std::runtime_error(it->second + ": cannot be read");
  return text.str();
}

msg::MissionGoal mission_goal(const scenario::Mission& m) {
  const auto& p = m.params;
  msg::MissionGoal g;
  g.mission_id(p.name);
  g.goal_m().x(m.scenario.goal.x());
  g.goal_m().y(m.scenario.goal.y());
  g.goal_tolerance_m(p.goal_tolerance_m);
  g.desired_speed_mps(p.speed_mps);
  g.clearance_m(p.clearance_m);
  g.current_speed_mps(p.current.speed_mps);
  g.current_direction_rad(p.current.direction_deg * std::numbers::pi / 180.0);
  g.use_current_estimate(p.current.use_estimate);
  g.navigation_tolerance_m(p.navigation.tolerance_m);
  g.has_datum(p.datum.known);
  g.datum_latitude_deg(p.datum.latitude_deg);
  g.datum_longitude_deg(p.datum.longitude_deg);
  g.hold_station(p.hold_station);
  return g;
}

namespace {
constexpr std::pair<Outcome, std::string_view> kOutcomeNames[] = {
    {Outcome::kGoalReached, "goal_reached"},
    {Outcome::kCollision, "collision"},
    {Outcome::kTimeout, "timeout"},
    {Outcome::kInterrupted, "interrupted"},
    {Outcome::kFailed, "failed"},
    {Outcome::kFailedToStart, "failed_to_start"},
    {Outcome::kLeftGoal, "left_goal"}};
}  // namespace

std::string_view to_string(Outcome o) {
  for (const auto& [v, name] : kOutcomeNames)
    if (v == o) return name;
  return "?";
}

std::optional<Outcome> parse_outcome(std::string_view name) {
  for (const auto& [v, n] : kOutcomeNames)
    if (n == name) return v;
  return std::nullopt;
}

int exit_status(Outcome o) {
  switch (o) {
    case Outcome::kGoalReached:
      return 0;
    case Outcome::kCollision:
      return 3;
    case Outcome::kTimeout:
      return 4;
    case Outcome::kInterrupted:
      return 130;
    case Outcome::kLeftGoal:
      return 6;
    case Outcome::kFailed:
    case Outcome::kFailedToStart:
      return 5;
  }
  return 5;
}

Judged timed_out(double timeout_s, double at_s) {
  return Judged{Outcome::kTimeout,
                "goal not reached after " + config::format_number(timeout_s) + " s (sim)", at_s};
}

std::optional<Judged> judged(const msg::VehicleState& s, double goal_stamp_s,
                             const scenario::MissionParams& p) {
  if (s.goal_stamp_s() != goal_stamp_s) return std::nullopt;  // judged against another goal
  const double hit = s.collided_s(), reached = s.goal_reached_s();
  if (hit >= 0 && (reached < 0 || hit <= reached)) {
    return Judged{Outcome::kCollision,
                  "the true position came within " + config::format_number(p.collision_distance_m) +
                      " m of a true obstacle",
                  hit};
  }
  if (reached >= 0) {
    return Judged{Outcome::kGoalReached,
                  "within " + config::format_number(p.goal_tolerance_m) + " m of the goal",
                  reached};
  }
  return std::nullopt;
}

std::optional<Judged> judged_hold(const msg::VehicleState& s, double goal_stamp_s,
                                  const scenario::MissionParams& p, double hold_s) {
  auto j = judged(s, goal_stamp_s, p);
  if (!j || j->outcome != Outcome::kGoalReached) return j;
  const double hit = s.collided_s(), until = s.goal_reached_s() + hold_s;
  if (hit >= 0) {
    return Judged{Outcome::kCollision,
                  "the goal was reached, then the true position came within " +
                      config::format_number(p.collision_distance_m) +
                      " m of a true obstacle while holding it",
                  hit};
  }
  if (s.header().stamp_s() < until) return std::nullopt;
  const double held = s.goal_hold_m();
  const std::string tail = config::format_number(hold_s) + " s after reaching it (goal tolerance " +
                           config::format_number(p.goal_tolerance_m) + " m)";
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", held);
  if (held <= p.goal_tolerance_m) {
    return Judged{Outcome::kGoalReached,
                  std::string("held within ") + b + " m of the goal for " + tail, until};
  }
  return Judged{Outcome::kLeftGoal,
                std::string("strayed up to ") + b + " m from the goal within " + tail, until};
}

scenario::Mission return_leg(const scenario::Mission& m) {
  scenario::Mission r = m;
  std::swap(r.scenario.start, r.scenario.goal);
  r.scenario.start_heading_rad = std::atan2(m.scenario.start.y() - m.scenario.goal.y(),
                                            m.scenario.start.x() - m.scenario.goal.x());
  return r;
}

bool load_mission_or_report(const char* tool, const std::string& path, scenario::Mission& out) {
  try {
    out = scenario::load_mission(util::find_data_file(path));
    return true;
  } catch (const config::ConfigError& e) {
    std::fprintf(stderr, "%s\n", e.what());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", tool, e.what());
  }
  return false;
}

}  // namespace taut::harness
