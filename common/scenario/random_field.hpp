#pragma once
// Random obstacle fields for missions and batch evaluation: convex polygons of random size and
// shape scattered between the start (0, 0) and the goal (length_m, 0), none overlapping and
// none near the start or goal. Deterministic for a seed (one build: std::mt19937 with the
// library's distributions).

#include <cstdint>
#include <string>

#include "common/scenario/scenario.hpp"

namespace taut::scenario {

struct RandomFieldParams {
  std::uint32_t seed = 1;
  int obstacles = 8;
  double length_m = 400;   // start to goal, northward
  double width_m = 200;    // the field spans east -width/2 .. +width/2
  double size_min_m = 10;  // obstacle diameter range
  double size_max_m = 40;
  int vertices_min = 4;
  int vertices_max = 8;
  double keep_clear_m = 40;  // no obstacle within this of the start or the goal
  double min_gap_m = 15;     // between obstacles' circumscribed circles
  // The last `moving` of the obstacles move at constant velocities: speed uniform in
  // [speed_min, speed_max], direction uniform, from their own generator (seed + 1), so the
  // outlines are those of the same seed without moving ones.
  int moving = 0;
  double moving_speed_min_mps = 0.3;
  double moving_speed_max_mps = 1.5;
};

// Throws std::runtime_error if the obstacles cannot be placed (field too crowded) or `moving`
// is more than `obstacles`.
Scenario random_field(const RandomFieldParams& p);

// A scenario as a scenario file (loads back with load_scenario).
std::string scenario_yaml(const Scenario& s);

}  // namespace taut::scenario
