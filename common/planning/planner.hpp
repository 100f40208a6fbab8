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
// in free space, and the heuristic is admissible and consistent. A link is tested for free
// space only when its entry reaches the front of the queue (search.hpp), and the links among
// corners are kept from one cycle to the next while the map changes little (corner_graph.hpp).
//
// The parts: free_space (CB's queries), corner_graph, search, shaping (the Plan), escape
// (q(t) inside CB), wall_following (Fig. 5), and this file, which ties them into a cycle.
//
// Ties (section III-D-1): among the best path on each side of the line q_init-q_goal and
// the overall best, those within `tie_tolerance` of the best cost are ranked by less length
// along obstacles, then less length in the unknown area, then the right-hand path. The side
// chosen last cycle is kept while its cost stays within `hysteresis` of the best.

#include <cstdint>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

#include "common/planning/corner_graph.hpp"
#include "common/planning/problem.hpp"
#include "common/planning/wall_following.hpp"

namespace taut::planning {

class CycleSearch;
struct Exit;

class Planner {
 public:
  explicit Planner(PlannerParams p = {}) : p_(p), wall_(p.wall_trigger_m, p.wall_progress_m) {}
  // Plans one cycle; remembers the chosen side (hysteresis) and the progress made toward
  // the goal (wall following) from one cycle to the next. Every path is checked against
  // `problem.obstacles` at `problem.clearance_m` (clearance_guard.hpp) before it is returned;
  // one that fails is refused (Plan::refused says why, refusals() counts them) and replaced
  // by the last valid path continued from q(t) if that still passes the check, else by
  // NO_PATH, on which the autopilot stops (SAFE_STOP). When there is no path and stopping
  // would not keep clear of a moving obstacle, the plan is the evasion of evade.hpp instead.
  Plan plan(const Problem& problem);
  void reset();
  std::uint64_t refusals() const { return refusals_; }
  const PlannerParams& params() const { return p_; }
  bool wall_following() const { return wall_.active(); }
  const CornerGraph& graph() const { return graph_; }

 private:
  std::optional<Plan> plan_wall_following(const Problem& pr, CycleSearch& search, const Exit& exit,
                                          const geometry::Point& vehicle);
  Plan plan_best(const Problem& pr, CycleSearch& search, const geometry::Point& vehicle);
  Plan plan_unchecked(const Problem& problem);
  Plan guard(const Problem& problem, Plan p);

  PlannerParams p_;
  Side last_side_ = Side::kStraight;
  WallFollower wall_;
  // The corner graph, reused while the map changes little from one cycle to the next.
  CornerGraph graph_;
  std::optional<Plan> last_valid_;          // the last path that passed the clearance guard
  std::optional<double> last_evasion_rad_;  // last cycle's evasion course (evade.hpp)
  std::uint64_t refusals_ = 0;
};

// The search alone, for tests and baselines: A* over the graph built afresh, optionally
// restricted to one side of the line start-goal (kStraight: no restriction).
Search astar(const Problem& problem, Side restrict_to = Side::kStraight,
             double f_limit = std::numeric_limits<double>::infinity());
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
