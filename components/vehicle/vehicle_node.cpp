#include "components/vehicle/vehicle_node.hpp"

#include <cmath>
#include <numbers>
#include <utility>

#include "components/vehicle/conversions.hpp"

namespace taut::components {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
// Longest gap integrated in one cycle; a longer stall (a stopped process, a debugger) is
// skipped rather than replayed, and counted.
constexpr double kMaxCatchUpS = 2.0;

vehicle::CurrentParams current_params(const VehicleParams::Current& c) {
  vehicle::CurrentParams p;
  p.speed_mps = c.speed_mps;
  p.direction_rad = c.direction_deg * kDegToRad;
  p.gauss_markov = c.model == "gauss_markov";
  p.speed_sigma_mps = c.speed_sigma_mps;
  p.direction_sigma_rad = c.direction_sigma_deg * kDegToRad;
  p.time_constant_s = c.time_constant_s;
  p.seed = static_cast<unsigned>(c.seed);
  return p;
}

}  // namespace

VehicleNode::VehicleNode(const VehicleParams& p)
    : params_(p), current_(current_params(p.current)), nav_(p.navigation) {
  vehicle::VehicleState s;
  s.x_m = p.start.x_m;
  s.y_m = p.start.y_m;
  s.psi_rad = p.start.heading_deg * kDegToRad;
  s.u_mps = p.start.speed_mps;
  model_.set_state(s);
}

void VehicleNode::start(runtime::Status& st, double now) {
  sim_s_ = now;
  st.set_mode("UNCOMMANDED");
  st.set_counter("stale_commands", 0);
  st.set_counter("catch_up_clamps", 0);
}

void VehicleNode::on_command(const msg::ActuatorCommand& c, runtime::Status& ctx, double now) {
  advance(ctx, now);  // the previous command acted until this one arrived
  command_ = c;
  command_received_s_ = now;
  if (stale_) {
    stale_ = false;
    ctx.set_degraded(false);
  }
  ctx.set_mode("COMMANDED");
}

msg::VehicleState VehicleNode::step(runtime::Status& ctx, double now) {
  advance(ctx, now);
  const vehicle::Current c = current_.value();
  const vehicle::Current g = model_.ground_velocity(c);
  const auto& s = model_.state();
  const vehicle::NavFix fix = nav_.fix(std::exchange(integrated_s_, 0.0), s.x_m, s.y_m, g.north_mps, g.east_mps);
  return to_msg(s, c, fix, params_.depth_m);
}

void VehicleNode::advance(runtime::Status& ctx, double now) {
  if (command_ && !stale_ && now - command_received_s_ > params_.command_timeout_s) {
    stale_ = true;
    ++stale_events_;
    ctx.set_counter("stale_commands", stale_events_);
    ctx.set_degraded(true);
    ctx.set_mode("STALE_COMMAND");
  }
  const bool commanded = command_ && !stale_;
  const double thrust = commanded ? command_->thrust_n() : 0.0;
  const double rudder = commanded ? command_->rudder_rad() : 0.0;

  // Fixed steps up to now, independent of the publishing rate.
  double gap = now - sim_s_;
  if (gap > kMaxCatchUpS) {
    ++catch_up_clamps_;
    ctx.set_counter("catch_up_clamps", catch_up_clamps_);
    gap = kMaxCatchUpS;
  }
  sim_s_ = now;
  pending_s_ += std::max(0.0, gap);
  while (pending_s_ >= params_.step_s) {
    const vehicle::Current c = current_.step(params_.step_s);
    model_.step(params_.step_s, thrust, rudder, c);
    pending_s_ -= params_.step_s;
    integrated_s_ += params_.step_s;
  }
}

}  // namespace taut::components
