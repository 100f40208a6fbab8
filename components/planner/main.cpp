// taut-planner: VRBVG path planner: obstacle map, vehicle state and goal in, planned path out.
#include "common/runtime/main.hpp"
#include "components/planner/planner_component.hpp"

int main(int argc, char** argv) {
  static const taut::runtime::ComponentInfo info{
      "taut-planner",
      "VRBVG path planner: obstacle map, vehicle state and goal in, planned path out.",
      {taut::dds::topics::kObstacleMap, taut::dds::topics::kVehicleState,
       taut::dds::topics::kMissionGoal, taut::dds::topics::kContacts},
      {taut::dds::topics::kPlannedPath}};
  return taut::runtime::component_main<taut::components::PlannerComponentParams,
                                       taut::components::PlannerComponent>(argc, argv, info);
}
