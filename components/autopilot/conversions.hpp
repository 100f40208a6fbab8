#pragma once
// The one place taut-autopilot touches both the IDL types and control's types.

#include "common/control/autopilot.hpp"
#include "taut/msg/actuator_command.h"
#include "taut/msg/planned_path.h"
#include "taut/msg/vehicle_state.h"

namespace taut::components {

control::PathInput from_msg(const msg::PlannedPath& p);
control::NavInput from_msg(const msg::VehicleState& s);
msg::AutopilotMode to_msg(control::Mode m);
msg::ActuatorCommand to_msg(const control::AutopilotOutput& o);

}  // namespace taut::components
