#include "components/sonar/sonar_component.hpp"

#include <cstdio>

#include "common/dds/topics.hpp"
#include "common/scenario/scenario.hpp"
#include "common/util/data_path.hpp"
#include "components/common/dds_binding.hpp"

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
