#include "components/planner/planner_component.hpp"

#include "common/dds/topics.hpp"
#include "components/planner/conversions.hpp"

namespace taut::components {

void PlannerComponent::configure(runtime::Context& ctx) {
  auto& p = ctx.participant();
  typename dds::Reader<msg::ObstacleMap>::Options wake;
  wake.on_event = [&ctx] { ctx.trigger(); };
  maps_ = std::make_unique<dds::Reader<msg::ObstacleMap>>(p, dds::topics::kObstacleMap, wake);
  states_ = std::make_unique<dds::Reader<msg::VehicleState>>(p, dds::topics::kVehicleState);
  goals_ = std::make_unique<dds::Reader<msg::MissionGoal>>(p, dds::topics::kMissionGoal);
  paths_ = std::make_unique<dds::Writer<msg::PlannedPath>>(p, dds::topics::kPlannedPath);
  ctx.set_mode("NO_GOAL");
}

bool PlannerComponent::cycle(runtime::Context& ctx, double now) {
  msg::MissionGoal g;
  if (goals_->take_latest(g, now)) node_.on_goal(g);
  msg::VehicleState s;
  if (states_->take_latest(s, now)) node_.on_state(s);
  msg::ObstacleMap m;
  const bool fresh = maps_->take_latest(m, now);
  if (fresh) {
    // Reported, not refused: the modeller's own unions are now and then invalid in Boost's
    // strict sense (2 maps in a 12-mission batch), and the planner flies on them as it always
    // has; a map from another publisher with a bow tie is counted and named in Health.
    if (std::string why = invalid_shapes(m); !why.empty()) {
      ctx.set_counter(runtime::Counter::kInvalidMapShapes, ++invalid_map_shapes_);
      ctx.set_note("invalid_map_shape", "map " + std::to_string(m.map_version()) + ": " + why);
    }
    node_.on_map(m);
  }
  // One path per map; the rate is the watchdog for when maps stop coming. A wake that
  // brought no map (a match event, or a map an earlier cycle already took) plans nothing.
  if (!fresh && ctx.wake() == runtime::Wake::kInput) return false;
  Provenance from;
  msg::PlannedPath out = node_.step(ctx, now, from);
  const double t = ctx.now();
  paths_->write(out, t, from.ping_or(t), from.nav_or(t));
  if (fresh) ctx.add_latency("hop", t - m.header().stamp_s());  // map written to path written
  return fresh;
}

}  // namespace taut::components
