#pragma once
// Scenario files (deploy/scenarios/*.yaml): the true world a mission runs in: obstacles as
// polygons (convex or concave, walls, basin sides), the start pose and the goal. The sonar
// emulator senses these obstacles, the evaluation compares the modelled map with them, and
// `taut plan` treats them as fully known.
//
// Loading validates the geometry: degenerate or self-intersecting polygons are refused with
// file, line and obstacle name; a clockwise-listed polygon is reversed, with a note; a start
// or goal inside an obstacle is refused.

#include <array>
#include <string>
#include <vector>

#include "common/geometry/geometry.hpp"

namespace taut::scenario {

// Every coordinate of a scenario lies within +-this [m].
inline constexpr double kBound_m = 1e6;

struct ObstacleParams {
  std::string name = "OB1";
  std::vector<std::array<double, 2>> points_m{{40, -10}, {40, 10}, {60, 10}, {60, -10}};
  bool known = false;
  template <class V>
  void describe(V& v) {
    v.text("name", name, "obstacle name, unique in the scenario");
    v.points("points_m", points_m, 3, 10000, -kBound_m, kBound_m,
             "vertices [north, east] in metres, in order around the outline (either direction)");
    v.flag("known", known, "known a priori (on the prior map, e.g. a basin wall)");
  }
};

struct ScenarioParams {
  std::string name = "example";
  std::string description = "one square obstacle between start and goal";
  std::vector<double> start_m{0.0, 0.0};
  double start_heading_deg = 0.0;
  std::vector<double> goal_m{100.0, 0.0};
  std::vector<ObstacleParams> obstacles{ObstacleParams{}};
  template <class V>
  void describe(V& v) {
    v.text("name", name, "scenario name");
    v.text("description", description, "what the scenario shows");
    v.numbers("start_m", start_m, 2, 2, -kBound_m, kBound_m,
              "start position [north, east] in metres");
    v.number("start_heading_deg", start_heading_deg, -360.0, 360.0,
             "start heading, clockwise from north [deg]");
    v.numbers("goal_m", goal_m, 2, 2, -kBound_m, kBound_m, "goal position [north, east] in metres");
    v.list("obstacles", obstacles, 0, "true obstacles");
  }
};

struct Obstacle {
  std::string name;
  geometry::Polygon shape;  // corrected orientation, closed
  bool known = false;
};

struct Scenario {
  std::string file;
  std::string name, description;
  geometry::Point start;
  double start_heading_rad = 0.0;
  geometry::Point goal;
  std::vector<Obstacle> obstacles;
  std::vector<std::string> notes;  // "file:line: key: note: ...", e.g. orientation corrected

  // All obstacle outlines as one multipolygon (overlapping ones united).
  geometry::MultiPolygon obstacle_union() const;
  // Each obstacle as it is, not united (they may overlap): what growth and clearance checks
  // take, with no union of the obstacles in between to lose one.
  geometry::MultiPolygon obstacle_shapes() const;
};

// Loads and validates; throws config::ConfigError listing every problem.
Scenario load_scenario(const std::string& path);
Scenario load_scenario_text(const std::string& text, const std::string& name = "<string>");

}  // namespace taut::scenario
