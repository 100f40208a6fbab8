#include "components/vehicle/vehicle_component.hpp"

#include "common/dds/topics.hpp"
#include "common/scenario/scenario.hpp"
#include "common/util/data_path.hpp"
#include "components/common/dds_binding.hpp"
#include "components/vehicle/checkpoint.hpp"

#include <chrono>
#include <cstdio>

namespace taut::components {
namespace {

scenario::TrueObstacles true_obstacles(const std::string& path) {
  if (path.empty()) return {};
  return scenario::TrueObstacles::of(scenario::load_scenario(util::find_data_file(path)));
}

}  // namespace

VehicleComponent::VehicleComponent(const VehicleParams& p)
    : checkpoint_(p.checkpoint),
      contacts_report_(p.contacts.report),
      node_(p, true_obstacles(p.judge.scenario)) {}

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
    char b[160];
    if (age >= 0 && age <= checkpoint_.max_age_s) {
      node_.resume(*c);
      std::snprintf(b, sizeof b, ": the state at t %.2f s, %.2f s ago", c->sim_s, age);
      note = "resumed from " + checkpoint_.file + b;
    } else {
      std::snprintf(b, sizeof b,
                    " is from t %.2f s, not within %g s before now (%.2f s): started at start",
                    c->sim_s, checkpoint_.max_age_s, now);
      note = checkpoint_.file + b;
    }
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
  if (contacts_report_)
    contacts_ =
        std::make_unique<dds::Writer<msg::Contact>>(ctx.participant(), dds::topics::kContacts);
  ctx.set_mode(VehicleMode::kUncommanded);  // until activate() starts the plant
}

bool VehicleComponent::cycle(runtime::Context& ctx, double now) {
  VehicleNode::Inputs in;
  take_latest(*commands_, in.command, now);
  const bool plant_step = ctx.wake() == runtime::Wake::kRate;
  if (plant_step) take_latest(*goals_, in.goal, now);  // else it waits in the reader
  const bool took = node_.cycle(
      ctx, now, ctx.wake(), std::move(in), [&](msg::VehicleState& s, const Provenance&) {
        states_->write(s, now, now, now);  // stamped at the plant's time, `now`
        return now;
      });
  if (plant_step && contacts_) {
    for (auto& c : node_.contacts_due(now)) contacts_->write(c, now, now, now);
  }
  // At most 4 times a second of wall time: a save (write and rename) took 120 us median
  // but up to 10-12 ms on this VM's ext4, too much for every 12.5 ms step at warp 4.
  const auto wall = std::chrono::steady_clock::now();
  if (plant_step && !checkpoint_.file.empty() &&
      wall - last_save_ >= std::chrono::milliseconds(250)) {
    save_checkpoint(checkpoint_.file, node_.checkpoint());
    last_save_ = wall;
  }
  return took;
}

}  // namespace taut::components
