#include "components/sonar/sonar_component.hpp"

#include <cstdio>

#include "common/dds/topics.hpp"
#include "common/scenario/scenario.hpp"
#include "common/util/data_path.hpp"
#include "components/common/dds_binding.hpp"

namespace taut::components {
namespace {

scenario::Scenario true_world(const std::string& path) {
  auto s = scenario::load_scenario(util::find_data_file(path));
  for (const auto& n : s.notes) std::fprintf(stderr, "%s\n", n.c_str());
  return s;
}

}  // namespace

SonarComponent::SonarComponent(const SonarComponentParams& p)
    : SonarComponent(p, true_world(p.scenario)) {}

SonarComponent::SonarComponent(const SonarComponentParams& p, const scenario::Scenario& world)
    : node_(p, world.still_shapes(), world.moving_obstacles()) {}

void SonarComponent::configure(runtime::Context& ctx) {
  states_ = std::make_unique<dds::Reader<msg::VehicleState>>(ctx.participant(),
                                                             dds::topics::kVehicleState);
  images_ =
      std::make_unique<dds::Writer<msg::SonarImage>>(ctx.participant(), dds::topics::kSonarImage);
  node_.start(ctx);
}

bool SonarComponent::cycle(runtime::Context& ctx, double now) {
  SonarNode::Inputs in;
  take_latest(*states_, in.state, now);
  // Stamped at the ping, `now`, not at the moment of writing.
  return node_.cycle(ctx, now, std::move(in), [&](msg::SonarImage& img, const Provenance& from) {
    images_->write(img, now, from.ping_or(now), from.nav_or(now));
    return now;
  });
}

}  // namespace taut::components
