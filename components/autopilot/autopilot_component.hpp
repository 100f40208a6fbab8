#pragma once
// taut-autopilot: the autopilot (AutopilotNode) behind DDS: PlannedPath and VehicleState in,
// an ActuatorCommand out on each of them (at least at 20 Hz). The MissionGoal may carry the
// current.

#include <memory>

#include "common/dds/reader.hpp"
#include "common/dds/writer.hpp"
#include "common/runtime/component.hpp"
#include "components/autopilot/autopilot_node.hpp"

namespace taut::components {

class AutopilotComponent : public runtime::Component {
 public:
  explicit AutopilotComponent(const AutopilotComponentParams& p) : node_(p) {}
  runtime::Schedule schedule() const override { return node_.schedule(); }
  void configure(runtime::Context& ctx) override;
  bool cycle(runtime::Context& ctx, double now_s) override;

 private:
  AutopilotNode node_;
  std::unique_ptr<dds::Reader<msg::PlannedPath>> paths_;
  std::unique_ptr<dds::Reader<msg::VehicleState>> states_;
  std::unique_ptr<dds::Reader<msg::MissionGoal>> goals_;
  std::unique_ptr<dds::Writer<msg::ActuatorCommand>> commands_;
};

}  // namespace taut::components
