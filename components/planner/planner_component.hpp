#pragma once
// taut-planner: on each ObstacleMap, plans from the vehicle's newest navigation pose
// (q_init = q(t), Remark 2) to the MissionGoal through the map's C-obstacles and known area,
// with the mission's current, and publishes PlannedPath; without maps it replans at rate_hz
// (15 Hz) through the last one. PlannedPath carries psi_d, u_d, cost, status, planning time and
// graph size. A cycle over its compute budget is counted in Health, never silently.
// The logic is PlannerNode's; this shell moves samples between it and DDS.

#include <memory>

#include "common/dds/reader.hpp"
#include "common/dds/writer.hpp"
#include "common/runtime/component.hpp"
#include "components/planner/planner_node.hpp"

namespace taut::components {

class PlannerComponent : public runtime::Component {
 public:
  explicit PlannerComponent(const PlannerComponentParams& p) : node_(p) {}
  runtime::Schedule schedule() const override { return node_.schedule(); }
  void configure(runtime::Context& ctx) override;
  bool cycle(runtime::Context& ctx, double now_s) override;

 private:
  PlannerNode node_;
  std::unique_ptr<dds::Reader<msg::ObstacleMap>> maps_;
  std::unique_ptr<dds::Reader<msg::VehicleState>> states_;
  std::unique_ptr<dds::Reader<msg::MissionGoal>> goals_;
  std::unique_ptr<dds::Reader<msg::Contact>> contacts_;
  std::unique_ptr<dds::Writer<msg::PlannedPath>> paths_;
};

}  // namespace taut::components
