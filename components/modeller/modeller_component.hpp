#pragma once
// taut-modeller: the obstacle modeller (ModellerNode) behind DDS: SonarImage (it wakes on
// each), VehicleState and MissionGoal in, ObstacleMap out. Known-a-priori obstacles come
// from a scenario file.

#include <memory>

#include "common/dds/reader.hpp"
#include "common/dds/writer.hpp"
#include "common/runtime/component.hpp"
#include "components/modeller/modeller_node.hpp"

namespace taut::components {

class ModellerComponent : public runtime::Component {
 public:
  explicit ModellerComponent(const ModellerComponentParams& p);
  runtime::Schedule schedule() const override { return {0.0, true}; }
  void configure(runtime::Context& ctx) override;
  bool cycle(runtime::Context& ctx, double now_s) override;

 private:
  ModellerNode node_;
  std::unique_ptr<dds::Reader<msg::SonarImage>> images_;
  std::unique_ptr<dds::Reader<msg::VehicleState>> states_;
  std::unique_ptr<dds::Reader<msg::MissionGoal>> goals_;
  std::unique_ptr<dds::Reader<msg::Contact>> contacts_;
  std::unique_ptr<dds::Writer<msg::ObstacleMap>> maps_;
};

}  // namespace taut::components
