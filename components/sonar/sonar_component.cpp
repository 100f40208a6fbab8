#include "components/sonar/sonar_component.hpp"

#include <cstdio>

#include "common/dds/topics.hpp"
#include "common/scenario/scenario.hpp"
#include "common/util/data_path.hpp"

namespace taut::components {
namespace {

std::vector<geometry::Polygon> true_obstacles(const std::string& path) {
  const auto s = scenario::load_scenario(util::find_data_file(path));
  for (const auto& n : s.notes) std::fprintf(stderr, "%s\n", n.c_str());
  std::vector<geometry::Polygon> out;
  for (const auto& o : s.obstacles) out.push_back(o.shape);
  return out;
}

}  // namespace

SonarComponent::SonarComponent(const SonarComponentParams& p)
    : node_(p, true_obstacles(p.scenario)) {}

void SonarComponent::configure(runtime::Context& ctx) {
  states_ = std::make_unique<dds::Reader<msg::VehicleState>>(ctx.participant(),
                                                             dds::topics::kVehicleState);
  images_ =
      std::make_unique<dds::Writer<msg::SonarImage>>(ctx.participant(), dds::topics::kSonarImage);
  ctx.set_mode("WAITING_FOR_STATE");
}

bool SonarComponent::cycle(runtime::Context& ctx, double now) {
  msg::VehicleState s;
  if (states_->take_latest(s, now)) node_.on_state(s);
  msg::SonarImage img;
  if (node_.step(ctx, now, img)) images_->write(img, now, now, node_.state_stamp_s());
  return true;  // periodic: the ping is its own input
}

}  // namespace taut::components
