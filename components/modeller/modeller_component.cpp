#include "components/modeller/modeller_component.hpp"

#include <cstdio>

#include "common/dds/topics.hpp"
#include "common/runtime/data_path.hpp"
#include "common/scenario/scenario.hpp"
#include "components/modeller/conversions.hpp"

namespace taut::components {
namespace {

std::vector<geometry::Polygon> known_obstacles(const std::string& path) {
  if (path.empty()) return {};
  const auto s = scenario::load_scenario(runtime::find_data_file(path));
  std::vector<geometry::Polygon> out;
  for (const auto& o : s.obstacles) {
    if (o.known) out.push_back(o.shape);
  }
  return out;
}

}  // namespace

ModellerComponent::ModellerComponent(const ModellerComponentParams& p)
    : params_(p), modeller_(p.modeller, known_obstacles(p.known_obstacles_scenario)) {}

ModellerComponent::~ModellerComponent() = default;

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

void ModellerComponent::activate(runtime::Context& ctx) {
  ctx.set_counter("frames", 0);
  ctx.set_counter("no_pose_for_ping", 0);
  ctx.set_counter("frames_overwritten", 0);
}

void ModellerComponent::cycle(runtime::Context& ctx, double now) {
  msg::MissionGoal goal;
  if (goals_->take_latest(goal, now) && goal.clearance_m() > 0.0) modeller_.set_clearance(goal.clearance_m());
  std::vector<msg::VehicleState> states;
  states_->take(states, now);
  for (const auto& s : states) {
    poses_.add(s.header().stamp_s(), {s.nav().x_m(), s.nav().y_m(), s.nav().psi_rad()});
  }
  std::vector<msg::SonarImage> images;
  images_->take(images, now);
  for (const auto& img : images) {
    // The reader keeps the newest frames (KEEP_LAST): a frame it overwrote before this cycle
    // took it shows as a gap in the sonar's sequence numbers, and is counted.
    const auto seq = img.header().seq();
    if (last_seq_ != 0 && seq > last_seq_ + 1) {
      overwritten_ += seq - last_seq_ - 1;
      ctx.set_counter("frames_overwritten", overwritten_);
    }
    last_seq_ = seq;
    mapping::Pose pose;
    if (!poses_.at(img.ping_stamp_s(), pose, params_.max_pose_gap_s)) {
      ctx.set_counter("no_pose_for_ping", ++no_pose_);
      ctx.set_mode("NO_POSE");
      continue;
    }
    modeller_.update(scan_of(img), pose, img.ping_stamp_s());
    msg::ObstacleMap out = to_msg(modeller_.map());
    maps_->write(out, now, img.ping_stamp_s());
    ctx.set_counter("frames", ++frames_);
    ctx.set_mode("MODELLING");
  }
}

}  // namespace taut::components
