#pragma once
// The one place taut-planner touches both the IDL types and the planning types.
#include "common/planning/planner.hpp"
#include "components/common/contacts.hpp"
#include "components/common/polygon_msgs.hpp"
#include "taut/msg/obstacle_map.h"
#include "taut/msg/planned_path.h"

namespace taut::components {
// A map's part of the planning problem: CB (the C-obstacles, already united by the modeller),
// the obstacles it was grown from and the known area.
// The moving obstacles (the modeller's tracks) go to `moving`, not to the obstacles; one
// moving_problem() refuses is left out.
void from_msg(const msg::ObstacleMap& m, planning::Problem& pr,
              std::vector<planning::MovingObstacle>& moving);
// Why a moving obstacle of a map cannot be planned against ("" when it can).
std::string moving_problem(const msg::Obstacle& o);
// The first of a map's C-obstacles that is not a valid polygon (fewer than 3 points, a ring
// that crosses itself like a bow tie, ...), named, or empty. taut-planner counts and reports
// such maps in Health.
std::string invalid_shapes(const msg::ObstacleMap& m);
msg::PathStatus to_msg(planning::Status s);
// Fills status, reason, segments, cost, length, heading and graph size.
void fill(msg::PlannedPath& out, const planning::Plan& p);
}  // namespace taut::components
