#pragma once
// From a search's vertex sequence to the Plan the planner publishes: segments with their
// travel times, the lengths along obstacles and in the unknown area (the tie-breaking rules'
// measures), the side of the line q_init-q_goal, psi_d, and how tight the corners are.

#include "common/planning/free_space.hpp"
#include "common/planning/problem.hpp"

namespace taut::planning {

// `vehicle`: where psi_d is aimed from, q(t) itself (pr.start is the nearest boundary point
// when q(t) is a hair inside CB, so a vehicle there is steered back out).
Plan to_plan(const Problem& pr, const Search& s, const FreeSpace& space, double capture_radius_m,
             const geometry::Point& vehicle);

// Puts a leg (the escape out of CB) in front of a plan made from its end.
void prepend(Plan& p, const Segment& leg);

}  // namespace taut::planning
