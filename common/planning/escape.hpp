#pragma once
// Remark 2: q_init = q(t), and q(t) may lie inside CB (the vehicle drifted into the
// clearance). A hair inside (tracking a path along the boundary) is on the boundary: the plan
// starts from the nearest boundary point. Deeper inside: the shortest way out first.

#include <string>

#include "common/planning/free_space.hpp"
#include "common/planning/problem.hpp"

namespace taut::planning {

struct Exit {
  enum class Kind { kFree, kOnBoundary, kLeg, kTrapped };
  Kind kind = Kind::kFree;
  geometry::Point from;  // where the plan starts: q(t), the boundary point or the leg's end
  Segment leg;           // kLeg: from q(t) out of CB
  double depth_m = 0;    // kOnBoundary: how far inside q(t) is
};

// The way out for a vehicle at `q`. The nearest boundary points first; the way out of each
// goes along its edge's outward normal (right of the edge: outer rings run counter-clockwise,
// holes clockwise), and the first that ends in free water wins.
Exit find_exit(const FreeSpace& space, const Problem& pr, const PlannerParams& p);

}  // namespace taut::planning
