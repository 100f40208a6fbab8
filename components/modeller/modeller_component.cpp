#include "components/modeller/modeller_component.hpp"

#include "common/dds/topics.hpp"
#include "common/scenario/scenario.hpp"
#include "common/util/data_path.hpp"
#include "components/common/dds_binding.hpp"

namespace taut::components {
namespace {

std::vector<geometry::Polygon> known_obstacles(const std::string& path) {
  if (path.empty()) return {};
  const auto s = scenario::load_scenario(util::find_data_file(path));
  std::vector<geometry::Polygon> out;
  for (const auto& o : s.obstacles) {
    if (o.known) out.push_back(o.shape);
  }
  return out;
}

}  // namespace

ModellerComponent::ModellerComponent(const ModellerComponentParams& p)
    : node_(p, known_obstacles(p.known_obstacles_scenario)) {}

void ModellerComponent::configure(runtime::Context& ctx) {
  auto& p = ctx.participant();
  typename dds::Reader<msg::SonarImage>::Options wake;
  wake.on_event = [&ctx] { ctx.trigger(); };
  images_ = std::make_unique<dds::Reader<msg::SonarImage>>(p, dds::topics::kSonarImage, wake);
  states_ = std::make_unique<dds::Reader<msg::VehicleState>>(p, dds::topics::kVehicleState);
  goals_ = std::make_unique<dds::Reader<msg::MissionGoal>>(p, dds::topics::kMissionGoal);
  contacts_ = std::make_unique<dds::Reader<msg::Contact>>(p, dds::topics::kContacts);
  maps_ = std::make_unique<dds::Writer<msg::ObstacleMap>>(p, dds::topics::kObstacleMap);
  node_.start(ctx);
}

bool ModellerComponent::cycle(runtime::Context& ctx, double now) {
  ModellerNode::Inputs in;
  take_latest(*goals_, in.goal, now);
  states_->take(in.states, now);  // every one, oldest first
  images_->take(in.images, now);  // every one, oldest first
  contacts_->take(in.contacts, now);
  return node_.cycle(ctx, in, write_to(*maps_, ctx));
}

}  // namespace taut::components
