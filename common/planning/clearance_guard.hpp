#pragma once
// The last word on every path the planner returns: its clearance, measured segment by segment
// from the obstacles CB was grown from (not from CB, whose construction it checks). A path
// that comes nearer an obstacle than d_c minus the tolerance is never returned as a path to
// fly (planner.hpp says what is returned instead).

#include <cstddef>
#include <limits>
#include <string>

#include "common/geometry/geometry.hpp"
#include "common/planning/problem.hpp"

namespace taut::planning {

// The tolerance of the check: growth's numerical tolerance (1 um per metre of d_c, at least
// 1 um; geometry::growth_tolerance).
double clearance_tolerance(double d_c);

struct ClearanceVerdict {
  bool ok = true;
  std::size_t segment = 0;                                      // the first segment that failed
  double distance_m = std::numeric_limits<double>::infinity();  // its distance
  double required_m = 0;
  std::string why() const;  // empty when ok
};

// Every segment keeps at least d_c - tolerance from every obstacle. The first segment may start
// nearer (the vehicle is already there: inside CB, leaving it): it must then come no nearer than
// its start is.
ClearanceVerdict check_clearance(const Plan& plan, const geometry::MultiPolygon& obstacles,
                                 double d_c);

// The same against the moving obstacles, each segment flown in its travel_time_s from now_s on:
// every one keeps the required distance (moving.hpp) throughout, less the tolerance, as far
// as predictions are used (MovingParams::horizon_s from now_s). A first
// segment that starts nearer (the vehicle is already there) must come no nearer than it starts.
ClearanceVerdict check_moving_clearance(const Plan& plan, const std::vector<MovingObstacle>& moving,
                                        double d_c, double now_s, const MovingParams& p);

// Both checks on the problem's obstacles and moving obstacles.
ClearanceVerdict check_clearance(const Plan& plan, const Problem& pr);

}  // namespace taut::planning
