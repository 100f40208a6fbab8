#pragma once
// The defined manoeuvre when no path keeps clear of a moving obstacle (issue 36, part 3).
//
// The search finds no path when every way to the goal passes too near a vessel where it will
// be, or when the vehicle is already within a vessel's required distance (every leg from
// there starts too near). NO_PATH stops the vehicle, and a stopped vehicle drifts with the
// current: safe from a wall, not from a vessel coming at it. So when the drift would bring a
// moving obstacle within its required distance and the planning margin (moving.hpp: what the
// search keeps; every distance below counts it too) over the horizon, the planner evades:
//
// - Candidates: full speed through water on each heading (every `evade_step_deg`), flown
//   straight for `evade_horizon_s` over ground under the current, and the drift (stop).
// - A candidate's margin: the least, over the moving obstacles, of its closest approach to
//   the obstacle's predicted outline (moving.hpp) less the distance required there. A
//   candidate that would come nearer a static obstacle than d_c (clearance_guard.hpp, as
//   every path) is out.
// - Chosen: the candidates that keep every required distance over the horizon (margin at
//   least 0), or, when none does, those within `evade_tie_m` of the best margin; of these, the
//   ones that are outside every required distance `evade_out_s` from now (a vehicle already
//   too near gets out, rather than running alongside), or if none is, the one farthest out
//   then; and of these, the one whose course over ground is nearest the reference course: last
//   cycle's evasion course while evading (no swinging between two equal sides), else the
//   bearing to the goal.
//
// The plan is one segment, start to the candidate's end, status ESCAPING (or NO_PATH when the
// drift is chosen), with the reason naming the obstacle and the approach. Pure (geometry).

#include <optional>

#include "common/planning/free_space.hpp"
#include "common/planning/problem.hpp"

namespace taut::planning {

// The least margin [m] over `pr.moving` of the leg start -> end flown from now_s for
// duration_s: closest approach (over the leg, or at its end only) less the distance required at
// the leg's end (+inf without moving obstacles). `worst` (if given) gets the index of the
// obstacle that sets it.
double moving_margin(const Problem& pr, const geometry::Point& end, double duration_s,
                     std::size_t* worst = nullptr, bool at_end_only = false);

// The evasion plan for `pr`, or nothing when drifting keeps clear of every moving obstacle
// over the horizon (NO_PATH and the stop stand). `reference_rad` (if given) is last cycle's
// evasion course over ground.
std::optional<Plan> evade(const Problem& pr, const FreeSpace& space,
                          std::optional<double> reference_rad = std::nullopt);

}  // namespace taut::planning
