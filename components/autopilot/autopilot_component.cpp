#include "components/autopilot/autopilot_component.hpp"

#include "common/dds/topics.hpp"

namespace taut::components {

void AutopilotComponent::configure(runtime::Context& ctx) {
  auto& p = ctx.participant();
  paths_ = std::make_unique<dds::Reader<msg::PlannedPath>>(p, dds::topics::kPlannedPath);
  states_ = std::make_unique<dds::Reader<msg::VehicleState>>(p, dds::topics::kVehicleState);
  goals_ = std::make_unique<dds::Reader<msg::MissionGoal>>(p, dds::topics::kMissionGoal);
  commands_ = std::make_unique<dds::Writer<msg::ActuatorCommand>>(p, dds::topics::kActuatorCommand);
  ctx.set_mode(control::mode_name(node_.mode()));
}

void AutopilotComponent::cycle(runtime::Context& ctx, double now) {
  msg::MissionGoal goal;
  if (goals_->take_latest(goal, now)) node_.on_goal(goal);
  std::vector<msg::VehicleState> states;
  states_->take(states, now);
  for (const auto& s : states) node_.on_state(s);
  std::vector<msg::PlannedPath> paths;
  paths_->take(paths, now);
  for (const auto& p : paths) node_.on_path(p, now);
  double source = now;
  msg::ActuatorCommand cmd = node_.step(ctx, now, source);
  commands_->write(cmd, now, source);
}

}  // namespace taut::components
