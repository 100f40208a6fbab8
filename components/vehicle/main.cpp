// taut-vehicle: REMUS 100 vehicle simulator: actuator commands (and the goal, for the judge's
// hold distance) in, vehicle state out, and with contacts.report the scenario's moving
// obstacles as contacts (a simulated AIS receiver).
#include "common/runtime/main.hpp"
#include "components/vehicle/vehicle_component.hpp"

int main(int argc, char** argv) {
  static const taut::runtime::ComponentInfo info{
      "taut-vehicle",
      "REMUS 100 vehicle simulator: actuator commands in, vehicle state out.",
      {taut::dds::topics::kActuatorCommand, taut::dds::topics::kMissionGoal},
      {taut::dds::topics::kVehicleState, taut::dds::topics::kContacts}};
  return taut::runtime::component_main<taut::components::VehicleParams,
                                       taut::components::VehicleComponent>(argc, argv, info);
}
