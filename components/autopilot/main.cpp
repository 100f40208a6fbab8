// taut-autopilot: current-compensating autopilot: planned path and vehicle state in, actuator
// commands out.
#include "common/runtime/main.hpp"
#include "components/autopilot/autopilot_component.hpp"

int main(int argc, char** argv) {
  static const taut::runtime::ComponentInfo info{
      "taut-autopilot",
      "Current-compensating autopilot: planned path and vehicle state in, actuator commands out.",
      {taut::dds::topics::kPlannedPath, taut::dds::topics::kVehicleState,
       taut::dds::topics::kMissionGoal},
      {taut::dds::topics::kActuatorCommand}};
  return taut::runtime::component_main<taut::components::AutopilotComponentParams,
                                       taut::components::AutopilotComponent>(argc, argv, info);
}
