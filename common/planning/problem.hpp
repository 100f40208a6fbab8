#pragma once
// The planning problem and its answer (OMPL's habit: the problem apart from the algorithm).
// q_init, q_goal, the C-obstacles CB (polygons, grown by d_c) and the obstacles they were
// grown from, the known area, the current (c_v toward psi_c) and the vehicle's speed through
// water c_u; the planner's parameters; the plan it returns.

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "common/geometry/geometry.hpp"
#include "common/planning/moving.hpp"

namespace taut::planning {

struct Problem {
  geometry::Point start, goal;
  geometry::MultiPolygon cb;         // C-obstacles
  geometry::MultiPolygon obstacles;  // what CB was grown from (empty: not known)
  // d_c: every path returned keeps this far from `obstacles` (clearance_guard.hpp); 0: unchecked.
  double clearance_m = 0.0;
  geometry::MultiPolygon known_area;  // pieces (may share borders); empty: all unknown
  double c_u_mps = 1.5;               // vehicle speed through water
  double c_v_mps = 0.0;               // current speed
  double psi_c_rad = 0.0;             // direction the current flows toward, NED
  double goal_tolerance_m = 5.0;      // q(t) this near the goal: reached (the mission's)
  // Obstacles that move (moving.hpp), on the clock of now_s, the time the vehicle is at
  // `start`. Each link is checked against where they will be when it is flown, a link may be
  // flown slower to let one pass, and the plan states each leg's duration. Empty: the static
  // VRBVG, unchanged.
  std::vector<MovingObstacle> moving;
  double now_s = 0.0;
  MovingParams moving_params;
  // The vehicle's course over ground now and its turning radius: a first leg that turns by
  // delta from it sweeps sideways by about R (1 - cos delta) before it is on the leg, so that
  // leg keeps that much more from moving obstacles (a torpedo-type AUV does not turn on the
  // spot beside a vessel). None: the legs are flown as if turned on the spot.
  std::optional<double> course_rad;
  double turn_radius_m = 0.0;
};

struct PlannerParams {
  double tie_tolerance = 1e-3;   // relative cost difference counted as a tie
  double hysteresis = 0.05;      // keep last cycle's side while within this of the best
  double escape_margin_m = 0.5;  // how far outside CB an escape leg ends
  // A vehicle following a path along CB's boundary is as often a hair inside it as outside.
  // q_init inside CB by at most this is on the boundary: planned from its nearest boundary
  // point, with no escape (an escape leg there points across the path, not along it).
  double boundary_tolerance_m = 0.25;
  // psi_d aims at the first node of the path at least this far from q(t): a nearer node
  // counts as reached (a waypoint's capture radius), so the course does not swing as the
  // vehicle passes over a node. One cycle's travel (0.1 m at 1.5 m/s and 15 Hz): passing a
  // node early cuts its corner by at most this x sin(turn).
  double capture_radius_m = 0.1;
  // Wall following (wall_following.hpp): after `wall_trigger_m` travelled without getting
  // `wall_progress_m` closer to the goal, the two sides are searched with doubling leashes.
  // 0 disables it.
  double wall_trigger_m = 150.0;
  double wall_progress_m = 10.0;

  template <class V>
  void describe(V& v) {
    v.number("tie_tolerance", tie_tolerance, 0.0, 0.5, "relative cost difference counted as a tie");
    v.number("hysteresis", hysteresis, 0.0, 1.0,
             "keep last cycle's side while within this of the best");
    v.number("escape_margin_m", escape_margin_m, 0.0, 10.0,
             "inside a C-obstacle: the escape leg ends this far outside [m]");
    v.number(
        "boundary_tolerance_m", boundary_tolerance_m, 0.0, 5.0,
        "inside a C-obstacle by at most this counts as on its boundary: planned from there, no "
        "escape [m]");
    v.number("capture_radius_m", capture_radius_m, 0.0, 5.0,
             "psi_d aims at the first path node at least this far away; a nearer one counts as "
             "reached (its corner is cut by at most this x sin(turn)) [m]");
    v.number("wall_trigger_m", wall_trigger_m, 0.0, 1e5,
             "wall following: travelled this far without progress, search both sides with doubling "
             "leashes (0: never, the paper's plain method) [m]");
    v.number("wall_progress_m", wall_progress_m, 0.1, 1000.0,
             "getting this much closer to the goal counts as progress [m]");
  }
};

enum class Status { kOk, kNoPath, kGoalReached, kEscaping, kWallFollowing };
const char* status_name(Status s);

enum class Side { kStraight, kRight, kLeft };

struct Segment {
  geometry::Point start, end;
  double length_m = 0, travel_time_s = 0;
  bool along_obstacle = false;
  bool in_unknown = false;  // some of it lies outside the known area
  double unknown_length_m = 0;
  // Through-water speed the leg is planned at [m/s]: c_u, or lower where a moving obstacle is
  // let pass (travel_time_s is then that of the slower leg).
  double speed_mps = 0;
};

struct Plan {
  Status status = Status::kNoPath;
  std::string reason;
  std::vector<Segment> segments;
  double cost_s = 0, length_m = 0;
  double along_obstacle_m = 0, unknown_m = 0;
  Side side = Side::kStraight;
  std::size_t graph_nodes = 0, graph_edges = 0;  // nodes, links evaluated
  std::size_t expansions = 0;
  // Set when this cycle's path was refused by the clearance guard (why); the plan is then the
  // last valid path continued from q(t), or NO_PATH.
  std::string refused;
  // An evasion (evade.hpp): no path keeps clear of a moving obstacle, and this leg is the
  // defined manoeuvre; the guard checks it against static obstacles only.
  bool evasion = false;
  double first_heading_rad = 0;  // psi_d: from q(t) toward the first node past the capture radius
  // Flyability: the largest circular arc tangent to both segments at a corner, within half
  // of the shorter one (so neighbouring corners' arcs never overlap), has radius
  // min(L_a, L_b) / (2 tan(turn / 2)); this is the least over
  // the path's corners (+inf for a straight path). Along a C-obstacle grown with round
  // joins it is d_c, so Remark 1's d_c > 2 R_min makes such paths flyable.
  double min_fillet_radius_m = std::numeric_limits<double>::infinity();
};

// A search's answer: the vertex sequence (start ... goal) and its cost; empty with +inf when
// there is none.
struct Search {
  std::vector<geometry::Point> points;
  // Per leg (points[i] to points[i + 1]): its planned duration, with moving obstacles (a leg
  // flown slower than full speed is longer than eq. 6's time); empty without them.
  std::vector<double> leg_s;
  double cost_s = std::numeric_limits<double>::infinity();
  std::size_t nodes = 0, edges = 0, expansions = 0;  // edges: links tested for free space
};

}  // namespace taut::planning
