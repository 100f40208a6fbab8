#include "components/vehicle/vehicle_component.hpp"

#include "common/dds/topics.hpp"
#include "common/scenario/scenario.hpp"
#include "common/util/data_path.hpp"

namespace taut::components {
namespace {

geometry::MultiPolygon true_obstacles(const std::string& path) {
  if (path.empty()) return {};
  return scenario::load_scenario(util::find_data_file(path)).obstacle_union();
}

}  // namespace

VehicleComponent::VehicleComponent(const VehicleParams& p)
    : node_(p, true_obstacles(p.judge.scenario)) {}

void VehicleComponent::configure(runtime::Context& ctx) {
  typename dds::Reader<msg::ActuatorCommand>::Options wake;
  wake.on_event = [&ctx] { ctx.trigger(); };
  commands_ = std::make_unique<dds::Reader<msg::ActuatorCommand>>(
      ctx.participant(), dds::topics::kActuatorCommand, wake);
  goals_ =
      std::make_unique<dds::Reader<msg::MissionGoal>>(ctx.participant(), dds::topics::kMissionGoal);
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
    msg::MissionGoal goal;
    if (goals_->take_latest(goal, now)) node_.on_goal(goal);
    msg::VehicleState out = node_.step(ctx, now);
    states_->write(out, now, now, now);
  }
  return took;
}

}  // namespace taut::components
