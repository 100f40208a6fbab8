#pragma once
// A* over the VRBVG for one planning cycle: q_init and q_goal joined to the corner graph.
// Links are checked lazily: an open entry carries its link unverified, and the link is tested
// for free space only when the entry reaches the front of the queue (the heuristic is
// consistent, so the first verified entry for a node is its best). Most candidate links, whose
// cost already rules them out, are never tested.

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "common/planning/corner_graph.hpp"
#include "common/planning/problem.hpp"

namespace taut::planning {

// The travelling time of eq. (6) along a-b (+inf where the current makes it impossible).
double edge_time(const Problem& pr, const geometry::Point& a, const geometry::Point& b);

class CycleSearch {
 public:
  // `graph` must have been updated with pr.cb; it outlives this object.
  CycleSearch(CornerGraph& graph, const Problem& pr);
  Search run(Side restrict_to = Side::kStraight,
             double f_limit = std::numeric_limits<double>::infinity());

 private:
  geometry::Point point(std::uint32_t node) const;
  bool link_free(std::uint32_t a, std::uint32_t b);

  CornerGraph& graph_;
  const Problem& pr_;
  bool is_corner(std::uint32_t node) const;
  // The extra distance a first leg from q_init toward `to` keeps (problem.hpp: the turn's sweep).
  double turn_sweep(const geometry::Point& to) const;
  // Corners whose line toward q_init is tangent there (the candidates out of q_init).
  std::vector<std::uint32_t> from_start_;
  // With moving obstacles: waypoints to pass them by (moving.hpp), nodes after the corners,
  // linked to every node (to a corner where the link is tangent there).
  std::vector<geometry::Point> waypoints_;
  std::uint32_t first_waypoint_ = 0;
  // Verdicts on links with an end at q_init or q_goal, shared by the cycle's searches.
  std::unordered_map<std::uint64_t, bool> free_;
};

}  // namespace taut::planning
