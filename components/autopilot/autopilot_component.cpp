#include "components/autopilot/autopilot_component.hpp"

#include "common/dds/topics.hpp"
#include "components/common/dds_binding.hpp"

namespace taut::components {

void AutopilotComponent::configure(runtime::Context& ctx) {
  auto& p = ctx.participant();
  typename dds::Reader<msg::PlannedPath>::Options wake_on_path;
  wake_on_path.on_event = [&ctx] { ctx.trigger(); };
  typename dds::Reader<msg::VehicleState>::Options wake_on_state;
  wake_on_state.on_event = [&ctx] { ctx.trigger(); };
  paths_ =
      std::make_unique<dds::Reader<msg::PlannedPath>>(p, dds::topics::kPlannedPath, wake_on_path);
  states_ = std::make_unique<dds::Reader<msg::VehicleState>>(p, dds::topics::kVehicleState,
                                                             wake_on_state);
  goals_ = std::make_unique<dds::Reader<msg::MissionGoal>>(p, dds::topics::kMissionGoal);
  commands_ = std::make_unique<dds::Writer<msg::ActuatorCommand>>(p, dds::topics::kActuatorCommand);
  node_.start(ctx);
}

bool AutopilotComponent::cycle(runtime::Context& ctx, double now) {
  AutopilotNode::Inputs in;
  take_latest(*goals_, in.goal, now);
  states_->take(in.states, now);  // every one, oldest first
  paths_->take(in.paths, now);    // every one, oldest first
  return node_.cycle(ctx, now, ctx.wake(), in, write_to(*commands_, ctx));
}

}  // namespace taut::components
