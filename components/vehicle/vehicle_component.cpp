#include "components/vehicle/vehicle_component.hpp"

#include "common/dds/topics.hpp"

namespace taut::components {

void VehicleComponent::configure(runtime::Context& ctx) {
  commands_ = std::make_unique<dds::Reader<msg::ActuatorCommand>>(ctx.participant(),
                                                                  dds::topics::kActuatorCommand);
  states_ = std::make_unique<dds::Writer<msg::VehicleState>>(ctx.participant(),
                                                             dds::topics::kVehicleState);
  ctx.set_mode("UNCOMMANDED");
}

bool VehicleComponent::cycle(runtime::Context& ctx, double now) {
  msg::ActuatorCommand latest;
  if (commands_->take_latest(latest, now)) node_.on_command(latest, ctx, now);
  msg::VehicleState out = node_.step(ctx, now);
  states_->write(out, now, now, now);
  return true;  // periodic: the plant steps whatever came
}

}  // namespace taut::components
