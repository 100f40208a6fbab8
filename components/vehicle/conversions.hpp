#pragma once
// The one place taut-vehicle touches both the IDL types and the model's types.

#include "common/vehicle/current_model.hpp"
#include "common/vehicle/navigation.hpp"
#include "common/vehicle/remus_model.hpp"
#include "taut/msg/vehicle_state.h"

namespace taut::components {

msg::VehicleState to_msg(const vehicle::VehicleState& truth, const vehicle::Current& current,
                         const vehicle::NavFix& nav, double depth_m);

}  // namespace taut::components
