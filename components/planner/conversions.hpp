#pragma once
// The one place taut-planner touches both the IDL types and the planning types.
#include "common/planning/planner.hpp"
#include "components/common/polygon_msgs.hpp"
#include "taut/msg/obstacle_map.h"
#include "taut/msg/planned_path.h"

namespace taut::components {
// CB (the C-obstacles, already united by the modeller) and the known area of a map.
void from_msg(const msg::ObstacleMap& m, geometry::MultiPolygon& cb, geometry::MultiPolygon& known);
// Why a map's C-obstacles or known area cannot be planned on (the first invalid shape named),
// or empty: the planner's reader refuses and counts such a map.
std::string invalid_shapes(const msg::ObstacleMap& m);
msg::PathStatus to_msg(planning::Status s);
// Fills status, reason, segments, cost, length, heading and graph size.
void fill(msg::PlannedPath& out, const planning::Plan& p);
}  // namespace taut::components
