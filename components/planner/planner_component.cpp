#include "components/planner/planner_component.hpp"

#include "common/dds/topics.hpp"
#include "components/common/dds_binding.hpp"

namespace taut::components {

void PlannerComponent::configure(runtime::Context& ctx) {
  auto& p = ctx.participant();
  typename dds::Reader<msg::ObstacleMap>::Options wake;
  wake.on_event = [&ctx] { ctx.trigger(); };
  maps_ = std::make_unique<dds::Reader<msg::ObstacleMap>>(p, dds::topics::kObstacleMap, wake);
  states_ = std::make_unique<dds::Reader<msg::VehicleState>>(p, dds::topics::kVehicleState);
  goals_ = std::make_unique<dds::Reader<msg::MissionGoal>>(p, dds::topics::kMissionGoal);
  contacts_ = std::make_unique<dds::Reader<msg::Contact>>(p, dds::topics::kContacts);
  paths_ = std::make_unique<dds::Writer<msg::PlannedPath>>(p, dds::topics::kPlannedPath);
  node_.start(ctx);
}

bool PlannerComponent::cycle(runtime::Context& ctx, double now) {
  PlannerNode::Inputs in;
  take_latest(*goals_, in.goal, now);
  take_latest(*states_, in.state, now);
  take_latest(*maps_, in.map, now);
  contacts_->take(in.contacts, now);  // every report, oldest first
  return node_.cycle(ctx, now, ctx.wake(), std::move(in), write_to(*paths_, ctx));
}

}  // namespace taut::components
