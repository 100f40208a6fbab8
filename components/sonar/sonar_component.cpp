#include "components/sonar/sonar_component.hpp"

#include <cmath>
#include <cstdio>

#include "common/dds/topics.hpp"
#include "common/runtime/data_path.hpp"
#include "common/scenario/scenario.hpp"
#include "components/sonar/conversions.hpp"

namespace taut::components {
namespace {

std::vector<geometry::Polygon> true_obstacles(const std::string& path) {
  const auto s = scenario::load_scenario(runtime::find_data_file(path));
  for (const auto& n : s.notes) std::fprintf(stderr, "%s\n", n.c_str());
  std::vector<geometry::Polygon> out;
  for (const auto& o : s.obstacles) out.push_back(o.shape);
  return out;
}

}  // namespace

SonarComponent::SonarComponent(const SonarComponentParams& p)
    : params_(p), emulator_(p.sonar), world_(true_obstacles(p.scenario)), ping_rate_hz_(p.rate_hz) {
  const double limit = emulator_.max_ping_rate_hz();
  if (p.rate_hz > limit) {
    if (p.rate_limit == "enforce") {
      ping_rate_hz_ = limit;
      std::fprintf(stderr, "taut-sonar: rate_hz %g is above the single-ping limit c/(2R) = %.2f Hz; "
                           "pinging at %.2f Hz (rate_limit: enforce)\n", p.rate_hz, limit, limit);
    } else {
      std::fprintf(stderr, "taut-sonar: warning: rate_hz %g is above the single-ping limit c/(2R) = "
                           "%.2f Hz at range_max_m %g; pinging at %g Hz anyway (rate_limit: warn)\n",
                   p.rate_hz, limit, p.sonar.range_max_m, p.rate_hz);
    }
  }
}

SonarComponent::~SonarComponent() = default;

void SonarComponent::configure(runtime::Context& ctx) {
  states_ = std::make_unique<dds::Reader<msg::VehicleState>>(ctx.participant(), dds::topics::kVehicleState);
  images_ = std::make_unique<dds::Writer<msg::SonarImage>>(ctx.participant(), dds::topics::kSonarImage);
  ctx.set_mode("WAITING_FOR_STATE");
}

void SonarComponent::activate(runtime::Context& ctx) { ctx.set_counter("stale_pose_skips", 0); }

void SonarComponent::cycle(runtime::Context& ctx, double now) {
  msg::VehicleState s;
  if (states_->take_latest(s, now)) {
    state_ = s;
    have_state_ = true;
  }
  if (!have_state_) return;
  const double age = now - state_.header().stamp_s();
  if (age > params_.max_state_age_s) {
    ctx.set_counter("stale_pose_skips", ++stale_pose_skips_);
    ctx.set_mode("STALE_STATE");
    ctx.set_degraded(true);
    return;
  }
  ctx.set_degraded(false);
  ctx.set_mode(ping_rate_hz_ > emulator_.max_ping_rate_hz() ? "PINGING_ABOVE_PING_LIMIT" : "PINGING");
  // The true pose at the ping: the newest state dead-reckoned over its age.
  const double dt = std::max(0.0, age);
  const sonar::Pose pose{state_.truth().x_m() + (state_.ground_velocity_mps().x()) * dt,
                         state_.truth().y_m() + (state_.ground_velocity_mps().y()) * dt,
                         state_.truth().psi_rad() + state_.r_radps() * dt};
  const sonar::Frame f = emulator_.ping(pose, now, world_);
  msg::SonarImage img = to_msg(f, params_.sonar);
  images_->write(img, now, now);
}

}  // namespace taut::components
