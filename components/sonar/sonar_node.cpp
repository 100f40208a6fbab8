#include "components/sonar/sonar_node.hpp"

#include <cmath>
#include <cstdio>

#include "components/sonar/conversions.hpp"

namespace taut::components {

SonarNode::SonarNode(const SonarComponentParams& p, const std::vector<geometry::Polygon>& world,
                     std::vector<scenario::Obstacle> moving)
    : params_(p),
      emulator_(p.sonar),
      world_(world),
      still_(moving.empty() ? sonar::World() : world_),
      moving_(std::move(moving)),
      ping_rate_hz_(p.rate_hz) {
  const double limit = emulator_.max_ping_rate_hz();
  if (p.rate_hz > limit) {
    char b[320];
    if (p.rate_limit == RateLimit::kEnforce) {
      ping_rate_hz_ = limit;
      std::snprintf(b, sizeof b,
                    "taut-sonar: rate_hz %g is above the single-ping limit c/(2R) = %.2f Hz; "
                    "pinging at %.2f Hz (rate_limit: enforce)",
                    p.rate_hz, limit, limit);
    } else {
      std::snprintf(b, sizeof b,
                    "taut-sonar: warning: rate_hz %g is above the single-ping limit c/(2R) = "
                    "%.2f Hz at range_max_m %g; pinging at %g Hz anyway (rate_limit: warn)",
                    p.rate_hz, limit, p.sonar.range_max_m, p.rate_hz);
    }
    runtime::warn(b);
  }
}

void SonarNode::start(runtime::Status& st) {
  st.set_mode(SonarMode::kWaitingForState);
  st.set_counter(runtime::Counter::kStalePoseSkips, 0);
  if (const double limit = emulator_.max_ping_rate_hz(); ping_rate_hz_ > limit) {
    char b[160];
    std::snprintf(b, sizeof b, "pinging at %g Hz, above the single-ping limit %.2f Hz",
                  ping_rate_hz_, limit);
    st.set_note("ping_rate", b);
  }
}

bool SonarNode::cycle(runtime::Status& st, double now, Inputs in,
                      const Emit<msg::SonarImage>& emit) {
  if (in.state) on_state(*in.state);
  msg::SonarImage img;
  if (step(st, now, img)) emit(img, {now, state_stamp_s()});
  return true;
}

bool SonarNode::step(runtime::Status& ctx, double now, msg::SonarImage& out) {
  if (!have_state_) return false;
  const double age = now - state_.header().stamp_s();
  if (age > params_.max_state_age_s) {
    ctx.set_counter(runtime::Counter::kStalePoseSkips, ++stale_pose_skips_);
    ctx.set_mode(SonarMode::kStaleState);
    ctx.set_degraded(true);
    return false;
  }
  ctx.set_degraded(false);
  ctx.set_mode(SonarMode::kPinging);
  // The true pose at the ping: the newest state dead-reckoned over its age.
  const double dt = std::max(0.0, age);
  const sonar::Pose pose{state_.truth().x_m() + (state_.ground_velocity_mps().x()) * dt,
                         state_.truth().y_m() + (state_.ground_velocity_mps().y()) * dt,
                         state_.truth().psi_rad() + state_.r_radps() * dt};
  if (!moving_.empty()) {
    // Every obstacle where it is at the ping: the still ones' edges, and the moving ones'.
    world_ = still_;
    for (const auto& o : moving_) world_.add(o.shape_at(now));
  }
  const sonar::Frame f = emulator_.ping(pose, now, world_);
  out = to_msg(f, params_.sonar);
  return true;
}

}  // namespace taut::components
