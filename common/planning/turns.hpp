#pragma once
// Paths the vehicle can fly. A torpedo-type AUV turns on a circle of radius R = u / r_max,
// never on the spot, and a heading controller reaches that rate only after a lag; a path that
// asks for a sharp turn in a tight space (a reversal in a bay, a corner between two walls)
// is flown wide, into the clearance. This picks the speed to fly now so that each turn of
// the path within the look-ahead, started where the path asks for it, stays within
// `margin_m` of the C-obstacles (inside them means closer than d_c to an obstacle), with the
// speed falling as the vehicle coasts (quadratic drag) toward each turn. The turn asked now
// is entered at the present speed, slowing while it turns; if that fits at no speed:
//   - if slowing on the present course first and turning then fits, the course is held while
//     the vehicle slows ("slow, then turn");
//   - else if the long way round fits, the course asked for is a quarter turn that way;
//   - else the turn is flown at the slowest speed, and the note says so.
// Pure: geometry and the velocity triangle.

#include <string>

#include "common/planning/problem.hpp"

namespace taut::planning {

struct TurnLimits {
  double turn_rate_max_radps = 5.0 * 3.14159265358979323846 / 180.0;
  double min_speed_mps = 0.6;    // the slowest asked for (rudder authority, the current)
  double coast_length_m = 19.4;  // coasting, speed falls by e over this (m / X_u|u|)
  double lag_s = 4.0;            // from a new course to the full turn rate
  double margin_m = 0.0;         // how far a turn may reach into CB
  double lookahead_m = 80.0;     // turns of the path this far ahead are looked at
  // The full rudder's own turn radius, below which R = u / r_max never goes [m]. REMUS's
  // steady-turn forces are all of degree 2 in (u, v, r), so it is the same at every speed.
  double full_rudder_radius_m = 0.0;
};

struct TurnCommand {
  double speed_mps = 0;   // through water
  double course_rad = 0;  // course to make good now
  bool holding = false;   // the course is held while the vehicle slows for the turn
  bool long_way = false;  // the turn is made the long way round
  bool fits = true;       // every turn fits at the speed chosen
  std::string note;       // what was decided and why, for Health; empty when flying as planned
};

// `plan` as the planner made it for `pr` (segments from the vehicle); the vehicle's course
// over ground and speed through water now.
TurnCommand fly_turns(const Plan& plan, const Problem& pr, double course_now_rad,
                      double speed_now_mps, const TurnLimits& limits);

// How far q lies inside the C-obstacles (0 outside).
double depth_in(const geometry::MultiPolygon& cb, const geometry::Point& q);

}  // namespace taut::planning
