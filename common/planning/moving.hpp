#pragma once
// Moving obstacles in planning (issue 36, part 3): a link is free when the vehicle, flying it
// from the time it reaches the link's start, stays at least the required distance from every
// moving obstacle where that obstacle is predicted to be at each instant.
//
// Prediction: constant velocity from the outline's stamp. The required distance is d_c grown
// by the prediction's uncertainty, k (sigma_p + sigma_v dt) with dt from the stamp; over a leg
// the largest (at its end) is required throughout, which is conservative.
//
// The check is exact for constant velocities: in the obstacle's own frame the vehicle flying a
// leg at constant ground velocity moves along a straight segment, from a - o(t0) to
// b - o(t1) (o(t): the obstacle's offset since its stamp), so the closest approach over the
// leg is the distance from that segment to the outline as stamped. Pure (geometry only).

#include <array>
#include <limits>
#include <optional>
#include <vector>

#include "common/geometry/geometry.hpp"

namespace taut::planning {

struct MovingObstacle {
  geometry::Polygon shape;               // outline at stamp_s (not grown by d_c)
  double stamp_s = 0;                    // the time the outline refers to (sim time)
  std::array<double, 2> velocity_mps{};  // [north, east]
  double position_sigma_m = 0;           // 1-sigma of the outline's position at stamp_s
  double velocity_sigma_mps = 0;         // 1-sigma of each velocity component
};

struct MovingParams {
  // The prediction's uncertainty counts k sigmas (2: about 95 % per axis).
  double uncertainty_k = 2.0;
  // A leg may be flown slower than c_u to let an obstacle pass: its through-water speed no
  // lower than this [m/s] (a torpedo-type AUV needs way on to steer).
  double min_speed_mps = 0.5;
  // Slower legs tried, as durations 1 + i x this of the fastest (i = 1, 2, ...), while the
  // through-water speed stays at or above min_speed_mps.
  double slow_step = 0.1;
  // The search keeps this much more than the required distance [m], so that a vehicle off its
  // path by a speed change or a late turn still keeps what is required.
  double plan_margin_m = 2.0;
  // Predictions are used this far ahead of now [s]: a leg is checked against the moving
  // obstacles over its part within the horizon only (+inf: all of it). A finite horizon bounds
  // the cost of a field of vessels, but the search may then put off a conflict past it: at
  // 120 s it ran head-on encounters alongside the vessel away from the goal until the timeout
  // (13 of 72), so it is off by default.
  double horizon_s = std::numeric_limits<double>::infinity();
  // When no path keeps clear (evade.hpp): straight legs this long [s] on headings this far
  // apart [deg] are weighed, margins within evade_tie_m [m] of the best count as equal, and
  // those that have the vehicle outside every required distance evade_out_s [s] on come first.
  double evade_horizon_s = 30.0;
  double evade_out_s = 10.0;
  double evade_step_deg = 5.0;
  double evade_tie_m = 0.5;
};

// The distance required from `o` at time t: d_c + k (sigma_p + sigma_v |t - stamp|).
double required_distance(const MovingObstacle& o, double d_c, double t_s, const MovingParams& p);

// The closest approach [m] between the vehicle flying a -> b from t0 to t1 at constant ground
// velocity and `o` predicted over the same interval (0 if they meet).
double closest_approach(const MovingObstacle& o, const geometry::Point& a, const geometry::Point& b,
                        double t0_s, double t1_s);

// Whether the leg a -> b flown from t0 to t1 keeps the required distance from every moving
// obstacle throughout; `first_conflict` (if given) gets the index of the first that it does not,
// and if it holds an index on entry, that obstacle is checked first.
// Only the part of the leg flown before `until_s` is checked (none if t0 is past it).
bool leg_clear(const std::vector<MovingObstacle>& moving, const geometry::Point& a,
               const geometry::Point& b, double t0_s, double t1_s, double d_c,
               const MovingParams& p, std::size_t* first_conflict = nullptr,
               double until_s = std::numeric_limits<double>::infinity());

// The through-water speed [m/s] that flies a -> b in `duration_s` over ground under the current
// (c_v toward psi_c); +inf for a leg of zero length or a duration of zero.
double water_speed_for(const geometry::Point& a, const geometry::Point& b, double duration_s,
                       double c_v_mps, double psi_c_rad);

// The shortest duration, from `fastest_s` (the leg at full speed) up through slower legs
// (MovingParams::slow_step), at which a -> b from t0 keeps clear of every moving obstacle with
// a through-water speed within [min_speed_mps, c_u]; none if no such duration. `until_s` as
// for leg_clear.
std::optional<double> clear_duration(const std::vector<MovingObstacle>& moving,
                                     const geometry::Point& a, const geometry::Point& b,
                                     double t0_s, double fastest_s, double d_c, double c_u_mps,
                                     double c_v_mps, double psi_c_rad, const MovingParams& p,
                                     double until_s = std::numeric_limits<double>::infinity());

// Waypoints to pass a moving obstacle by, for the search: the vertices of its outline grown by
// the required distance (and `margin_m`), placed where it is predicted to be when the vehicle,
// flying straight from `start` to `goal` at `ground_speed_mps` from now_s, comes closest to
// it; and where it is a quarter of that time earlier and later, within the prediction
// horizon. Ahead of its bow or astern of its stern, the search picks.
std::vector<geometry::Point> pass_waypoints(const std::vector<MovingObstacle>& moving,
                                            const geometry::Point& start,
                                            const geometry::Point& goal, double now_s,
                                            double ground_speed_mps, double d_c,
                                            const MovingParams& p, double margin_m = 1.0);

}  // namespace taut::planning
