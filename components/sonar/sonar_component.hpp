#pragma once
// taut-sonar: the sonar emulator (SonarNode) behind DDS: VehicleState in, SonarImage out at
// the ping rate, stamped with the ping time. The true obstacles come from a scenario file.

#include <memory>

#include "common/dds/reader.hpp"
#include "common/dds/writer.hpp"
#include "common/runtime/component.hpp"
#include "common/scenario/scenario.hpp"
#include "components/sonar/sonar_node.hpp"

namespace taut::components {

class SonarComponent : public runtime::Component {
 public:
  explicit SonarComponent(const SonarComponentParams& p);
  // With the true obstacles given (`p.scenario` is not read).
  SonarComponent(const SonarComponentParams& p, const scenario::Scenario& world);
  runtime::Schedule schedule() const override { return {node_.ping_rate_hz(), false}; }
  void configure(runtime::Context& ctx) override;
  bool cycle(runtime::Context& ctx, double now_s) override;

 private:
  SonarNode node_;
  std::unique_ptr<dds::Reader<msg::VehicleState>> states_;
  std::unique_ptr<dds::Writer<msg::SonarImage>> images_;
};

}  // namespace taut::components
