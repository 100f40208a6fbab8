#include "components/vehicle/vehicle_component.hpp"

#include "common/dds/topics.hpp"

namespace taut::components {

void VehicleComponent::configure(runtime::Context& ctx) {
  typename dds::Reader<msg::ActuatorCommand>::Options wake;
  wake.on_event = [&ctx] { ctx.trigger(); };
  commands_ = std::make_unique<dds::Reader<msg::ActuatorCommand>>(ctx.participant(),
                                                                  dds::topics::kActuatorCommand, wake);
  states_ = std::make_unique<dds::Writer<msg::VehicleState>>(ctx.participant(),
                                                             dds::topics::kVehicleState);
  ctx.set_mode("UNCOMMANDED");
}

bool VehicleComponent::cycle(runtime::Context& ctx, double now) {
  // A command acts the moment it arrives; the state goes out at the plant's rate.
  msg::ActuatorCommand latest;
  const bool took = commands_->take_latest(latest, now);
  if (took) node_.on_command(latest, ctx, now);
  if (ctx.wake() == runtime::Wake::kRate) {
    msg::VehicleState out = node_.step(ctx, now);
    states_->write(out, now, now, now);
  }
  return took;
}

}  // namespace taut::components
