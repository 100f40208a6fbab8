#include "components/modeller/modeller_node.hpp"

#include <algorithm>
#include <cmath>

#include "components/modeller/conversions.hpp"

namespace taut::components {

ModellerNode::ModellerNode(const ModellerComponentParams& p, std::vector<geometry::Polygon> known)
    : params_(p), modeller_(p.modeller, std::move(known)) {}

void ModellerNode::start(runtime::Status& st) {
  st.set_mode(ModellerMode::kWaitingForSonar);
  st.set_counter(runtime::Counter::kFrames, 0);
  st.set_counter(runtime::Counter::kNoPoseForPing, 0);
  st.set_counter(runtime::Counter::kFramesOverwritten, 0);
  st.set_counter(runtime::Counter::kRepairedShapes, 0);
}

void ModellerNode::on_goal(const msg::MissionGoal& g) {
  // d_c is the mission's, and the MissionGoal is its one route: its value replaces the
  // config's (which holds only until a goal comes), 0 included (no growth).
  if (g.clearance_m() >= 0.0) modeller_.set_clearance(g.clearance_m());
}

void ModellerNode::on_state(const msg::VehicleState& s) {
  poses_.add(s.header().stamp_s(), {s.nav().x_m(), s.nav().y_m(), s.nav().psi_rad()});
}

std::vector<geometry::Polygon> ModellerNode::contact_masks(double t) const {
  std::vector<geometry::Polygon> out;
  for (const auto& [id, c] : contacts_.contacts()) {
    const double dt = t - c.header().stamp_s();
    const geometry::Polygon shape = contact_shape_at(c, t);
    const double grow =
        kContactMaskMargin_m + 2.0 * (c.position_sigma_m() + c.velocity_sigma_mps() * std::abs(dt));
    for (auto& g : geometry::grow(shape, grow)) out.push_back(std::move(g));
  }
  return out;
}

bool ModellerNode::cycle(runtime::Status& st, const Inputs& in,
                         const Emit<msg::ObstacleMap>& emit) {
  for (const auto& c : in.contacts) {
    if (std::string why = contacts_.take(c); !why.empty()) {
      st.set_counter(runtime::Counter::kContactsRejected, ++contacts_rejected_);
      st.set_note("contact_rejected", "contact '" + c.id().substr(0, 64) + "': " + why);
    }
  }
  if (in.goal) on_goal(*in.goal);
  for (const auto& s : in.states) on_state(s);
  msg::ObstacleMap out;
  for (const auto& img : in.images) {
    if (!on_image(st, img, out)) continue;
    const double sent = emit(out, {img.ping_stamp_s(), img.ping_stamp_s()});
    st.add_latency("hop", sent - img.header().stamp_s());  // frame to map
  }
  return !in.images.empty();
}

bool ModellerNode::on_image(runtime::Status& ctx, const msg::SonarImage& img,
                            msg::ObstacleMap& out) {
  // The reader keeps the newest frames (KEEP_LAST): a frame it overwrote before this cycle
  // took it shows as a gap in the sonar's sequence numbers, and is counted.
  const auto seq = img.header().seq();
  if (last_seq_ != 0 && seq > last_seq_ + 1) {
    overwritten_ += seq - last_seq_ - 1;
    ctx.set_counter(runtime::Counter::kFramesOverwritten, overwritten_);
  }
  last_seq_ = seq;
  mapping::Pose pose;
  if (!poses_.at(img.ping_stamp_s(), pose, params_.max_pose_gap_s)) {
    ctx.set_counter(runtime::Counter::kNoPoseForPing, ++no_pose_);
    ctx.set_mode(ModellerMode::kNoPose);
    return false;
  }
  contacts_.expire(img.ping_stamp_s());
  const auto st = modeller_.update(
      scan_of(img), pose, img.ping_stamp_s(),
      contacts_.empty() ? std::vector<geometry::Polygon>{} : contact_masks(img.ping_stamp_s()));
  masked_echoes_ += st.masked;
  if (!contacts_.empty() || masked_echoes_ > 0) {
    ctx.set_note("contacts", std::to_string(contacts_.contacts().size()) + " contacts; " +
                                 std::to_string(masked_echoes_) +
                                 " echoes taken as theirs, not as obstacles");
  }
  // The tracker's tracks now (a gauge, so a note): how many, how many confirmed moving.
  const auto& tracks = modeller_.tracker().tracks();
  if (!tracks.empty() || tracks_noted_) {
    tracks_noted_ = true;
    const auto moving = std::count_if(tracks.begin(), tracks.end(),
                                      [](const mapping::Track& t) { return t.moving; });
    ctx.set_note("tracks", std::to_string(tracks.size()) + " sonar tracks, " +
                               std::to_string(moving) + " moving");
  }
  out = to_msg(modeller_.map());
  ctx.set_counter(runtime::Counter::kFrames, ++frames_);
  ctx.set_counter(runtime::Counter::kRepairedShapes, modeller_.repaired_shapes());
  ctx.set_mode(ModellerMode::kModelling);
  return true;
}

}  // namespace taut::components
