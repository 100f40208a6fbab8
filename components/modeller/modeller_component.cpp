#include "components/modeller/modeller_component.hpp"

#include "common/dds/topics.hpp"
#include "common/scenario/scenario.hpp"
#include "common/util/data_path.hpp"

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
  maps_ = std::make_unique<dds::Writer<msg::ObstacleMap>>(p, dds::topics::kObstacleMap);
  ctx.set_mode("WAITING_FOR_SONAR");
}

bool ModellerComponent::cycle(runtime::Context& ctx, double now) {
  msg::MissionGoal goal;
  if (goals_->take_latest(goal, now)) node_.on_goal(goal);
  std::vector<msg::VehicleState> states;
  states_->take(states, now);
  for (const auto& s : states) node_.on_state(s);
  std::vector<msg::SonarImage> images;
  images_->take(images, now);
  msg::ObstacleMap out;
  for (const auto& img : images) {
    if (!node_.on_image(ctx, img, out)) continue;
    const double t = ctx.now();
    maps_->write(out, t, img.ping_stamp_s(), img.ping_stamp_s());
    ctx.add_latency("hop", t - img.header().stamp_s());  // image written to map written
  }
  return !images.empty();
}

}  // namespace taut::components
