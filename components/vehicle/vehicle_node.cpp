#include "components/vehicle/vehicle_node.hpp"

#include <cmath>
#include <numbers>
#include <utility>

#include "components/common/polygon_msgs.hpp"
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
  p.kind = c.model;
  p.speed_sigma_mps = c.speed_sigma_mps;
  p.direction_sigma_rad = c.direction_sigma_deg * kDegToRad;
  p.time_constant_s = c.time_constant_s;
  p.seed = static_cast<unsigned>(c.seed);
  return p;
}

}  // namespace

VehicleNode::VehicleNode(const VehicleParams& p, scenario::TrueObstacles true_obstacles)
    : params_(p),
      current_(current_params(p.current)),
      nav_(p.navigation),
      judge_(true_obstacles, p.judge.collision_distance_m),
      moving_(p.contacts.report ? std::move(true_obstacles.moving)
                                : std::vector<scenario::Obstacle>{}) {
  vehicle::VehicleState s;
  s.x_m = p.start.x_m;
  s.y_m = p.start.y_m;
  s.psi_rad = p.start.heading_deg * kDegToRad;
  s.u_mps = p.start.speed_mps;
  model_.set_state(s);
}

void VehicleNode::start(runtime::Status& st, double now) {
  sim_s_ = now;
  st.set_mode(VehicleMode::kUncommanded);
  st.set_counter(runtime::Counter::kStaleCommands, 0);
  st.set_counter(runtime::Counter::kCatchUpClamps, 0);
}

void VehicleNode::on_command(const msg::ActuatorCommand& c, runtime::Status& ctx, double now) {
  advance(ctx, now);  // the previous command acted until this one arrived
  command_ = c;
  command_received_s_ = now;
  if (stale_) {
    stale_ = false;
    ctx.set_degraded(false);
  }
  ctx.set_mode(VehicleMode::kCommanded);
}

bool VehicleNode::cycle(runtime::Status& st, double now, runtime::Wake why, Inputs in,
                        const Emit<msg::VehicleState>& emit) {
  if (in.command) on_command(*in.command, st, now);
  if (why != runtime::Wake::kRate) return in.command.has_value();
  if (in.goal) on_goal(*in.goal);
  msg::VehicleState out = step(st, now);
  emit(out, {now, now});
  return in.command.has_value();
}

void VehicleNode::on_goal(const msg::MissionGoal& g) {
  if (g.header().stamp_s() == goal_stamp_s_) return;  // the same goal again (a late joiner's copy)
  goal_stamp_s_ = g.header().stamp_s();
  judge_.set_goal({g.goal_m().x(), g.goal_m().y()}, g.goal_tolerance_m());
  const auto& s = model_.state();
  judge_.check(s.x_m, s.y_m, sim_s_);
}

VehicleCheckpoint VehicleNode::checkpoint() const {
  VehicleCheckpoint c;
  c.sim_s = sim_s_;
  c.truth = model_.state();
  c.drift_x_m = nav_.drift_x_m();
  c.drift_y_m = nav_.drift_y_m();
  c.goal_stamp_s = goal_stamp_s_;
  c.judge = judge_.record();
  return c;
}

void VehicleNode::resume(const VehicleCheckpoint& c) {
  model_.set_state(c.truth);
  nav_.set_drift(c.drift_x_m, c.drift_y_m);
  goal_stamp_s_ = c.goal_stamp_s;
  judge_.restore(c.judge);
  sim_s_ = c.sim_s;
  pending_s_ = integrated_s_ = 0.0;
}

msg::VehicleState VehicleNode::step(runtime::Status& ctx, double now) {
  advance(ctx, now);
  const vehicle::Current c = current_.value();
  const vehicle::Current g = model_.ground_velocity(c);
  const auto& s = model_.state();
  const vehicle::NavFix fix =
      nav_.fix(std::exchange(integrated_s_, 0.0), s.x_m, s.y_m, g.north_mps, g.east_mps);
  msg::VehicleState out = to_msg(s, c, fix, params_.depth_m);
  out.goal_stamp_s(goal_stamp_s_);
  out.goal_reached_s(judge_.reached_s().value_or(-1.0));
  out.collided_s(judge_.collided_s().value_or(-1.0));
  out.min_clearance_m(judge_.min_clearance_m().value_or(-1.0));
  out.goal_hold_m(judge_.hold_m().value_or(-1.0));
  return out;
}

void VehicleNode::advance(runtime::Status& ctx, double now) {
  if (command_ && !stale_ && now - command_received_s_ > params_.command_timeout_s) {
    stale_ = true;
    ++stale_events_;
    ctx.set_counter(runtime::Counter::kStaleCommands, stale_events_);
    ctx.set_degraded(true);
    ctx.set_mode(VehicleMode::kStaleCommand);
  }
  const bool commanded = command_ && !stale_;
  const double thrust = commanded ? command_->thrust_n() : 0.0;
  const double rudder = commanded ? command_->rudder_rad() : 0.0;

  // Fixed steps up to now, independent of the publishing rate.
  double gap = now - sim_s_;
  if (gap > kMaxCatchUpS) {
    ++catch_up_clamps_;
    ctx.set_counter(runtime::Counter::kCatchUpClamps, catch_up_clamps_);
    gap = kMaxCatchUpS;
  }
  sim_s_ = now;
  pending_s_ += std::max(0.0, gap);
  while (pending_s_ >= params_.step_s) {
    const vehicle::Current c = current_.step(params_.step_s);
    model_.step(params_.step_s, thrust, rudder, c);
    pending_s_ -= params_.step_s;
    integrated_s_ += params_.step_s;
    judge_.check(model_.state().x_m, model_.state().y_m, now - pending_s_);
  }
}

std::vector<msg::Contact> VehicleNode::contacts_due(double now) {
  std::vector<msg::Contact> out;
  if (moving_.empty() || now < next_contacts_s_) return out;
  next_contacts_s_ = now + params_.contacts.period_s;
  for (const auto& o : moving_) {
    msg::Contact c;
    c.id(o.name);
    const geometry::Polygon shape = o.shape_at(now);
    geometry::Point centre;
    geometry::bg::centroid(shape, centre);
    c.position_m().x(centre.x());
    c.position_m().y(centre.y());
    const auto v = o.motion.velocity_at(now);
    c.velocity_mps().x(v[0]);
    c.velocity_mps().y(v[1]);
    c.outline(to_msg(shape).outer());
    c.timeout_s(10.0 * params_.contacts.period_s);
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace taut::components
