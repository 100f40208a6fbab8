#pragma once
// Scenario files (deploy/scenarios/*.yaml): the true world a mission runs in: obstacles as
// polygons (convex or concave, walls, basin sides), the start pose and the goal. The sonar
// emulator senses these obstacles, the evaluation compares the modelled map with them, and
// `taut plan` treats them as fully known.
//
// Loading validates the geometry: degenerate or self-intersecting polygons are refused with
// file, line and obstacle name; a clockwise-listed polygon is reversed, with a note; a start
// or goal inside an obstacle is refused. An obstacle may move (its `motion` key): translated
// from its outline at t = 0 at a constant velocity or along a track.

#include <array>
#include <string>
#include <vector>

#include "common/geometry/geometry.hpp"

namespace taut::scenario {

// Every coordinate of a scenario lies within +-this [m].
inline constexpr double kBound_m = 1e6;
// No obstacle moves faster than this [m/s] (a fast ferry: about 20; a torpedo-type AUV: 2).
inline constexpr double kMaxObstacleSpeed_mps = 30.0;
// Track times lie within [0, this] seconds of sim time.
inline constexpr double kMaxTrackTime_s = 1e6;

// How an obstacle moves: translated (never rotated) from its outline at t = 0, either at a
// constant velocity or along a track of offsets, linear between its points and held before
// the first and after the last; exactly one of the two is given.
struct MotionParams {
  std::vector<double> velocity_mps;          // [north, east], or empty
  std::vector<std::array<double, 3>> track;  // [t_s, north_m, east_m] offsets, or empty
  template <class V>
  void describe(V& v) {
    constexpr const char* kVelocity = "constant velocity [north, east] in m/s (or give track)";
    constexpr const char* kTrack =
        "[[t_s, north_m, east_m], ...]: the outline's offset at sim time t_s, times strictly "
        "increasing, linear between, held outside (or give velocity_mps)";
    if (v.present("velocity_mps", kVelocity)) {
      v.numbers("velocity_mps", velocity_mps, 0, 2, -kMaxObstacleSpeed_mps, kMaxObstacleSpeed_mps,
                kVelocity);
    }
    if (v.present("track", kTrack))
      v.triples("track", track, 0, 10000, -kBound_m, kBound_m, kTrack);
  }
};

struct ObstacleParams {
  std::string name = "OB1";
  std::vector<std::array<double, 2>> points_m{{40, -10}, {40, 10}, {60, 10}, {60, -10}};
  bool known = false;
  bool has_motion = false;  // the motion key was given
  MotionParams motion;
  template <class V>
  void describe(V& v) {
    v.text("name", name, "obstacle name, unique in the scenario");
    v.points("points_m", points_m, 3, 10000, -kBound_m, kBound_m,
             "vertices [north, east] in metres, in order around the outline (either direction); "
             "of a moving obstacle: its outline at t = 0");
    v.flag("known", known, "known a priori (on the prior map, e.g. a basin wall)");
    constexpr const char* kMotion =
        "how it moves, a mapping with velocity_mps or track (absent: it stands still)";
    has_motion = v.present("motion", kMotion);
    if (has_motion) v.section("motion", motion, kMotion);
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

// A validated motion: an offset of the outline as a function of sim time.
struct Motion {
  std::array<double, 2> velocity_mps{0, 0};
  std::vector<std::array<double, 3>> track;  // [t_s, north, east], times strictly increasing
  bool moving = false;
  // The offset [north, east] of the outline at sim time t_s.
  std::array<double, 2> offset_at(double t_s) const;
  // The velocity [north, east] at sim time t_s (a track's segment's; 0 outside it).
  std::array<double, 2> velocity_at(double t_s) const;
};

struct Obstacle {
  std::string name;
  geometry::Polygon shape;  // corrected orientation, closed; of a moving one: at t = 0
  bool known = false;
  Motion motion;
  bool moving() const { return motion.moving; }
  // The outline where it is at sim time t_s (the shape itself if it stands still).
  geometry::Polygon shape_at(double t_s) const;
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
  // take, with no union of the obstacles in between to lose one. Moving ones at t = 0.
  geometry::MultiPolygon obstacle_shapes() const;
  bool has_moving() const;
  // The obstacles that stand still (their shapes), and those that move.
  std::vector<geometry::Polygon> still_shapes() const;
  std::vector<Obstacle> moving_obstacles() const;
  // Each obstacle where it is at sim time t_s, not united.
  std::vector<geometry::Polygon> shapes_at(double t_s) const;
};

// Loads and validates; throws config::ConfigError listing every problem.
Scenario load_scenario(const std::string& path);
Scenario load_scenario_text(const std::string& text, const std::string& name = "<string>");

}  // namespace taut::scenario
