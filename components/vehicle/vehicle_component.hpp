#pragma once
// taut-vehicle: the REMUS 100 simulator (VehicleNode) behind DDS: ActuatorCommand and
// MissionGoal in, VehicleState out at its rate; each command acts the moment it arrives, and
// the mission is judged from the truth at every step (VehicleState.goal_reached_s, ...).

#include <chrono>
#include <memory>

#include "common/dds/reader.hpp"
#include "common/dds/writer.hpp"
#include "common/runtime/component.hpp"
#include "components/vehicle/vehicle_node.hpp"

namespace taut::components {

class VehicleComponent : public runtime::Component {
 public:
  explicit VehicleComponent(const VehicleParams& p);
  runtime::Schedule schedule() const override { return node_.schedule(); }
  void configure(runtime::Context& ctx) override;
  // Starts the plant, from the checkpoint when its predecessor left a fresh one.
  void activate(runtime::Context& ctx) override;
  bool cycle(runtime::Context& ctx, double now_s) override;

 private:
  VehicleParams::Checkpoint checkpoint_;
  bool contacts_report_;
  std::chrono::steady_clock::time_point last_save_{};
  VehicleNode node_;
  std::unique_ptr<dds::Reader<msg::ActuatorCommand>> commands_;
  std::unique_ptr<dds::Reader<msg::MissionGoal>> goals_;
  std::unique_ptr<dds::Writer<msg::VehicleState>> states_;
  std::unique_ptr<dds::Writer<msg::Contact>> contacts_;  // contacts.report only
};

}  // namespace taut::components
