#include "components/vehicle/vehicle_component.hpp"

#include "common/dds/topics.hpp"
#include "common/scenario/scenario.hpp"
#include "common/util/data_path.hpp"
#include "components/vehicle/checkpoint.hpp"

#include <cstdio>

namespace taut::components {
namespace {

geometry::MultiPolygon true_obstacles(const std::string& path) {
  if (path.empty()) return {};
  return scenario::load_scenario(util::find_data_file(path)).obstacle_union();
}

}  // namespace

VehicleComponent::VehicleComponent(const VehicleParams& p)
    : checkpoint_(p.checkpoint), node_(p, true_obstacles(p.judge.scenario)) {}

void VehicleComponent::activate(runtime::Context& ctx) {
  const double now = ctx.now();
  node_.start(ctx, now);
  if (checkpoint_.file.empty()) return;
  // A checkpoint left by this simulator's predecessor in the same run: continue from it. One
  // that cannot be read is reported and the flight starts at `start`; it is overwritten.
  std::string note;
  try {
    const auto c = load_checkpoint(checkpoint_.file);
    if (!c) return;
    const double age = now - c->sim_s;
    char b[256];
    if (age >= 0 && age <= checkpoint_.max_age_s) {
      node_.resume(*c);
      std::snprintf(b, sizeof b, "resumed from %s: the state at t %.2f s, %.2f s ago",
                    checkpoint_.file.c_str(), c->sim_s, age);
    } else {
      std::snprintf(b, sizeof b,
                    "%s is from t %.2f s, not within %g s before now (%.2f s): started at start",
                    checkpoint_.file.c_str(), c->sim_s, checkpoint_.max_age_s, now);
    }
    note = b;
  } catch (const std::exception& e) {
    note = std::string(e.what()) + ": started at start";
  }
  std::fprintf(stderr, "taut-vehicle: %s\n", note.c_str());
  ctx.set_note("checkpoint", note);
}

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
    if (!checkpoint_.file.empty()) save_checkpoint(checkpoint_.file, node_.checkpoint());
  }
  return took;
}

}  // namespace taut::components
