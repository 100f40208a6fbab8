#include "components/autopilot/autopilot_component.hpp"

#include "common/dds/topics.hpp"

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
  ctx.set_mode(control::mode_name(node_.mode()));
}

bool AutopilotComponent::cycle(runtime::Context& ctx, double now) {
  msg::MissionGoal goal;
  if (goals_->take_latest(goal, now)) node_.on_goal(goal);
  std::vector<msg::VehicleState> states;
  states_->take(states, now);
  for (const auto& s : states) node_.on_state(s);
  std::vector<msg::PlannedPath> paths;
  paths_->take(paths, now);
  for (const auto& p : paths) node_.on_path(p, now);
  // A command per state and per path; the rate keeps the fail-safe's clock when both stop.
  const bool took_input = !states.empty() || !paths.empty();
  if (!took_input && ctx.wake() == runtime::Wake::kInput) return false;
  Provenance from;
  msg::ActuatorCommand cmd = node_.step(ctx, now, from);
  const double t = ctx.now();
  commands_->write(cmd, t, from.ping_or(t), from.nav_or(t));
  node_.published(ctx, t, from, paths.empty() ? -1.0 : paths.back().header().stamp_s());
  return took_input;
}

}  // namespace taut::components
