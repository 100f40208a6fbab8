#include "components/planner/planner_component.hpp"

#include "common/dds/topics.hpp"

namespace taut::components {

void PlannerComponent::configure(runtime::Context& ctx) {
  auto& p = ctx.participant();
  maps_ = std::make_unique<dds::Reader<msg::ObstacleMap>>(p, dds::topics::kObstacleMap);
  states_ = std::make_unique<dds::Reader<msg::VehicleState>>(p, dds::topics::kVehicleState);
  goals_ = std::make_unique<dds::Reader<msg::MissionGoal>>(p, dds::topics::kMissionGoal);
  paths_ = std::make_unique<dds::Writer<msg::PlannedPath>>(p, dds::topics::kPlannedPath);
  ctx.set_mode("NO_GOAL");
}

void PlannerComponent::cycle(runtime::Context& ctx, double now) {
  msg::MissionGoal g;
  if (goals_->take_latest(g, now)) node_.on_goal(g);
  msg::VehicleState s;
  if (states_->take_latest(s, now)) node_.on_state(s);
  msg::ObstacleMap m;
  if (maps_->take_latest(m, now)) node_.on_map(m);
  double source = now;
  msg::PlannedPath out = node_.step(ctx, now, source);
  paths_->write(out, now, source);
}

}  // namespace taut::components
