#include "common/scenario/scenario.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <set>

#include <yaml-cpp/yaml.h>

#include "common/config/config.hpp"

namespace taut::scenario {
namespace {

constexpr double kMinArea = 1e-6;

Scenario build(const ScenarioParams& p, const config::Source& src) {
  Scenario s;
  s.file = src.file;
  s.name = p.name;
  s.description = p.description;
  s.start = {p.start_m[0], p.start_m[1]};
  s.start_heading_rad = p.start_heading_deg * std::numbers::pi / 180.0;
  s.goal = {p.goal_m[0], p.goal_m[1]};
  std::vector<std::string> problems;
  auto at = [&](const std::string& path) {
    return src.file + ":" + std::to_string(src.line_of(path)) + ": " + path + ": ";
  };
  std::set<std::string> names;
  for (std::size_t i = 0; i < p.obstacles.size(); ++i) {
    const auto& o = p.obstacles[i];
    const std::string key = "obstacles[" + std::to_string(i) + "]";
    const std::string pts_key = key + ".points_m";
    if (!names.insert(o.name).second) {
      problems.push_back(at(key + ".name") + "duplicate obstacle name '" + o.name + "'");
    }
    const double area = geometry::signed_area(o.points_m);
    geometry::Crossing x;
    if (geometry::first_crossing(o.points_m, x)) {
      char where[160];
      std::snprintf(where, sizeof where, "edges %zu and %zu meet at (%g, %g)", x.edge_a, x.edge_b,
                    x.at.x(), x.at.y());
      problems.push_back(at(pts_key) + "obstacle '" + o.name + "' crosses itself: " + where);
      continue;
    }
    if (std::abs(area) < kMinArea) {
      problems.push_back(at(pts_key) + "obstacle '" + o.name + "' is degenerate (zero area)");
      continue;
    }
    geometry::Polygon poly = geometry::make_polygon(o.points_m);
    if (const auto why = geometry::validity_problem(poly); !why.empty()) {
      problems.push_back(at(pts_key) + "obstacle '" + o.name + "' is not a valid polygon (" + why +
                         ")");
      continue;
    }
    if (area < 0.0) {
      s.notes.push_back(at(pts_key) + "note: obstacle '" + o.name +
                        "' is listed clockwise in (north, east); its vertex order was reversed");
    }
    s.obstacles.push_back({o.name, std::move(poly), o.known});
  }
  for (const auto& o : s.obstacles) {
    if (!boost::geometry::disjoint(s.start, o.shape)) {
      problems.push_back(at("start_m") + "the start lies inside obstacle '" + o.name + "'");
    }
    if (!boost::geometry::disjoint(s.goal, o.shape)) {
      problems.push_back(at("goal_m") + "the goal lies inside obstacle '" + o.name + "'");
    }
  }
  if (!problems.empty()) throw config::ConfigError(std::move(problems));
  return s;
}

}  // namespace

geometry::MultiPolygon Scenario::obstacle_union() const {
  std::vector<geometry::Polygon> shapes;
  for (const auto& o : obstacles) shapes.push_back(o.shape);
  return geometry::unite(shapes);
}

geometry::MultiPolygon Scenario::obstacle_shapes() const {
  geometry::MultiPolygon out;
  for (const auto& o : obstacles) out.push_back(o.shape);
  return out;
}

Scenario load_scenario(const std::string& path) {
  config::Source src;
  try {
    const auto p = config::load_file<ScenarioParams>(path, &src);
    return build(p, src);
  } catch (const config::ConfigError& e) {
    // A mission file names its scenario (and has no obstacles of its own): say so first.
    bool mission = false;
    try {  // through the same checks: a FIFO or device is never opened
      const YAML::Node n = config::parse_yaml_file(path);
      mission = n.IsMap() && n["scenario"] && n["scenario"].IsScalar() && !n["obstacles"];
    } catch (const config::ConfigError&) {
    } catch (const YAML::Exception&) {
    }
    if (!mission) throw;
    std::vector<std::string> problems{
        path +
        ": this looks like a mission file (its 'scenario' key names the scenario); give "
        "that scenario file here, or fly the mission with taut run or taut sim"};
    problems.insert(problems.end(), e.problems().begin(), e.problems().end());
    throw config::ConfigError(std::move(problems));
  }
}

Scenario load_scenario_text(const std::string& text, const std::string& name) {
  config::Source src;
  const auto p = config::load_node<ScenarioParams>(config::parse_yaml(text, name), name, &src);
  return build(p, src);
}

}  // namespace taut::scenario
