#pragma once
// The virtual rubber-band visibility graph planner (paper, section III) as a pure library.
//
// Problem (OMPL's habit: the problem apart from the algorithm): q_init, q_goal, the
// C-obstacles CB (polygons, grown by d_c), the known area, the current (c_v toward psi_c)
// and the vehicle's speed through water c_u. Assumption 1: the unknown area holds no
// obstacle, so CB is all there is.
//
// The graph (section III-B): nodes are q_init, q_goal and the vertices where a taut rubber
// band can leave CB: the vertices at which the free space is locally non-convex (CB's
// convex corners). Links are the segments between nodes that lie in free space and are
// tangent to CB at both ends (a band through a node must wrap around it, so a segment that
// would cut into the corner's wedge is no link: C2D3 and B2C3 of Fig. 3), the pieces of CB
// boundary between adjoining nodes, and q_init-q_goal when it meets no CB.
//
// Cost: the travelling time of eq. (6) per link; a direction the current makes impossible
// costs +inf, never NaN. A* with the straight-line travel time as heuristic: in a uniform
// current the set of ground velocities is a disc, so the straight line is the fastest way
// in free space, and the heuristic is admissible and consistent. Links are evaluated lazily,
// only out of expanded nodes.
//
// Ties (section III-D-1): among the best path on each side of the line q_init-q_goal and
// the overall best, those within `tie_tolerance` of the best cost are ranked by less length
// along obstacles, then less length in the unknown area, then the right-hand path. The side
// chosen last cycle is kept while its cost stays within `hysteresis` of the best.

#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "common/geometry/geometry.hpp"

namespace taut::planning {

struct Problem {
  geometry::Point start, goal;
  geometry::MultiPolygon cb;          // C-obstacles
  geometry::MultiPolygon known_area;  // empty: everything counts as unknown
  double c_u_mps = 1.5;               // vehicle speed through water
  double c_v_mps = 0.0;               // current speed
  double psi_c_rad = 0.0;             // direction the current flows toward, NED
};

struct PlannerParams {
  double goal_tolerance_m = 5.0;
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
  // Wall following (Fig. 5; the paper admits the plain method may follow a wall forever):
  // after travelling `wall_trigger_m` without getting `wall_progress_m` closer to the goal,
  // the planner searches the two sides in turn with doubling leashes measured across the
  // line from where progress stopped to the goal: side A out to D, side B out to 2D, side
  // A out to 4D... (the doubling strategy of the linear search problem, 9-competitive in
  // distance). It ends once the vehicle is `wall_progress_m` closer than where it began.
  // 0 disables it.
  double wall_trigger_m = 150.0;
  double wall_progress_m = 10.0;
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
  double first_heading_rad = 0;  // psi_d: from q(t) toward the first node past the capture radius
  // Flyability: the largest circular arc tangent to both segments at a corner, within half
  // of the shorter one (so neighbouring corners' arcs never overlap), has radius
  // min(L_a, L_b) / (2 tan(turn / 2)); this is the least over
  // the path's corners (+inf for a straight path). Along a C-obstacle grown with round
  // joins it is d_c, so Remark 1's d_c > 2 R_min makes such paths flyable.
  double min_fillet_radius_m = std::numeric_limits<double>::infinity();
};

class Planner {
 public:
  explicit Planner(PlannerParams p = {}) : p_(p) {}
  // Plans one cycle; remembers the chosen side (hysteresis) and the progress made toward
  // the goal (wall following) from one cycle to the next.
  Plan plan(const Problem& problem);
  void reset();
  const PlannerParams& params() const { return p_; }
  bool wall_following() const { return wf_active_; }

 private:
  void track_progress(const Problem& pr);
  Side search_side(const Problem& pr);

  PlannerParams p_;
  Side last_side_ = Side::kStraight;
  // Progress toward the goal.
  bool have_last_ = false;
  geometry::Point last_pos_, goal_, best_pos_;
  double best_dist_ = 0, stalled_m_ = 0;
  // The doubling search.
  bool wf_active_ = false;
  geometry::Point wf_origin_;
  double wf_origin_dist_ = 0, wf_leash_m_ = 0;
  Side wf_side_ = Side::kRight;
};

// The search alone, for tests and baselines: A* over the lazily built graph, optionally
// restricted to one side of the line start-goal (kStraight: no restriction). Returns the
// vertex sequence (start ... goal) and its cost; empty with +inf when there is none.
struct Search {
  std::vector<geometry::Point> points;
  double cost_s = std::numeric_limits<double>::infinity();
  std::size_t nodes = 0, edges = 0, expansions = 0;
};
// `f_limit`: give up (no path) once every open path's f = g + h exceeds it.
Search astar(const Problem& problem, Side restrict_to = Side::kStraight,
             double f_limit = std::numeric_limits<double>::infinity());
// Textbook baseline: the full visibility graph (every pair of obstacle vertices, start and
// goal, tested against every edge), then Dijkstra.
Search naive_dijkstra(const Problem& problem);

// The virtual RB visibility graph of section III-B, built in full (A* evaluates the same links
// lazily), for inspection and tests. Nodes: q_init (0), q_goal (1), then the CB corners a band
// can wrap (convex corners; a concave one, where C-obstacles join, is never touched by a taut
// band). Links: node pairs whose open segment lies in free space and is tangent to CB at each
// corner end; CB boundary edges between adjoining corners are links of this kind, boundary
// pieces through a concave corner are not; q_init-q_goal when it meets no CB.
struct Graph {
  std::vector<geometry::Point> nodes;
  std::vector<std::pair<std::size_t, std::size_t>> links;  // first < second
  bool linked(std::size_t a, std::size_t b) const;
  // The node at `p` (within 1e-9 m), or nodes.size() if none.
  std::size_t node_at(const geometry::Point& p) const;
};
Graph rb_visibility_graph(const Problem& problem);

// True when segment a-b enters the interior of CB (touching its boundary is allowed).
bool enters(const geometry::MultiPolygon& cb, const geometry::Point& a, const geometry::Point& b);

// The travelling time (eq. 6) along `plan` until it first comes within `radius` of `goal`: the
// end condition a flight is judged by (the goal disc), not the goal point. Along a straight
// segment under a uniform current the ground speed is constant, so the time is the segment's
// share by length. The whole cost if the path never comes that close; 0 if it starts inside.
double time_to_disc(const Plan& plan, const geometry::Point& goal, double radius);

}  // namespace taut::planning
