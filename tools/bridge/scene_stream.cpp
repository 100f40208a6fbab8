#include "tools/bridge/scene_stream.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "common/dds/cdr.hpp"
#include "common/dds/msg_codec.hpp"
#include "common/dds/topics.hpp"

namespace taut::bridge {

const std::vector<SceneChannel>& scene_channels() {
  static const std::vector<SceneChannel> kChannels = {
      {16, "/scene/obstacles", "foxglove.SceneUpdate"},
      {17, "/scene/c_obstacles", "foxglove.SceneUpdate"},
      {18, "/scene/known_area", "foxglove.SceneUpdate"},
      {19, "/scene/sonar_fan", "foxglove.SceneUpdate"},
      {20, "/scene/path", "foxglove.SceneUpdate"},
      {21, "/scene/goal", "foxglove.SceneUpdate"},
      {22, "/scene/vehicle", "foxglove.SceneUpdate"},
      {23, "/scene/track", "foxglove.SceneUpdate"},
      {24, "/scene/current", "foxglove.SceneUpdate"},
      {25, "/tf", "foxglove.FrameTransform"},
      {26, "/location", "foxglove.LocationFix"},
      {27, "/health", "taut.HealthTable"},
      {28, "/status", "taut.MissionStatus"},
  };
  return kChannels;
}

SceneStream::SceneStream(std::optional<Datum> datum, double max_hz, std::size_t track_points)
    : datum_(datum),
      min_gap_s_(1.0 / max_hz),
      track_points_(std::max<std::size_t>(track_points, 2)) {}

void SceneStream::mark(std::initializer_list<Layer> layers) {
  for (Layer l : layers) dirty_[l] = true;
}

std::optional<Datum> SceneStream::datum() const {
  if (datum_) return datum_;
  if (goal_ && goal_->has_datum()) {
    return Datum{goal_->datum_latitude_deg(), goal_->datum_longitude_deg()};
  }
  return std::nullopt;
}

void SceneStream::on(const msg::VehicleState& s) {
  newest_stamp_s_ = std::max(newest_stamp_s_, s.header().stamp_s());
  vehicle_ = s;
  mark({kVehicle, kCurrent, kTf, kLocation, kStatus});
  // The track: a point each 0.5 m, thinned to every other one beyond track_points.
  if (!track_.empty() &&
      std::hypot(s.truth().x_m() - track_.back().x(), s.truth().y_m() - track_.back().y()) < 0.5) {
    return;
  }
  msg::Vec2 p;
  p.x(s.truth().x_m());
  p.y(s.truth().y_m());
  track_.push_back(p);
  if (track_.size() > track_points_) {
    std::size_t k = 0;
    for (std::size_t i = 0; i < track_.size(); i += 2) track_[k++] = track_[i];
    track_.resize(k);
  }
  mark({kTrack});
}

void SceneStream::on(const msg::SonarImage& s) {
  sonar_ = s;
  mark({kSonarFan});
}

void SceneStream::on(const msg::ObstacleMap& m) {
  const bool changed = !map_ || map_->map_version() != m.map_version();
  map_ = m;
  if (changed) mark({kObstacles, kCObstacles, kKnownArea});
}

void SceneStream::on(const msg::PlannedPath& p) {
  path_ = p;
  mark({kPath, kStatus});
}

void SceneStream::on(const msg::MissionGoal& g) {
  if (!goal_ || goal_->header().stamp_s() != g.header().stamp_s()) track_.clear();  // a new leg
  goal_ = g;
  mark({kGoal, kTrack, kLocation, kStatus});
}

void SceneStream::on(const msg::Health& h) {
  health_[h.host() + "/" + h.component_name()] = h;
  newest_stamp_s_ = std::max(newest_stamp_s_, h.header().stamp_s());
  mark({kHealth});
}

std::string SceneStream::build(Layer l, std::uint64_t ns) const {
  switch (l) {
    case kObstacles:
      return map_ ? obstacles_scene(*map_, ns) : "";
    case kCObstacles:
      return map_ ? c_obstacles_scene(*map_, ns) : "";
    case kKnownArea:
      return map_ ? known_area_scene(*map_, ns) : "";
    case kSonarFan:
      return sonar_ && vehicle_ ? sonar_fan_scene(*sonar_, vehicle_->nav(), ns) : "";
    case kPath:
      return path_ ? path_scene(*path_, ns) : "";
    case kGoal:
      return goal_ ? goal_scene(*goal_, ns) : "";
    case kVehicle:
      return vehicle_ ? vehicle_scene(*vehicle_, ns) : "";
    case kTrack:
      return track_scene(track_, ns);
    case kCurrent:
      return vehicle_ ? current_scene(*vehicle_, ns) : "";
    case kTf:
      return vehicle_ ? vehicle_transform(*vehicle_, ns) : "";
    case kLocation:
      return vehicle_ && datum() ? location_fix(*vehicle_, *datum(), ns) : "";
    case kHealth:
      return health_table(health_, newest_stamp_s_, ns);
    case kStatus: {
      std::optional<double> warp;
      if (clock_pairs_.size() >= 2) {
        const auto& [c0, s0] = clock_pairs_.front();
        const auto& [c1, s1] = clock_pairs_.back();
        if (c1 - c0 > 0.5 && s1 > s0) warp = (s1 - s0) / (c1 - c0);
      }
      return mission_status(vehicle_ ? &*vehicle_ : nullptr, goal_ ? &*goal_ : nullptr,
                            path_ ? &*path_ : nullptr, warp, ns);
    }
    case kEnd:
      break;
  }
  return "";
}

void SceneStream::take(double now_s, std::uint64_t stamp_ns, std::vector<Message>& out) {
  // The warp over the last 5 s: a pair a second (sim time stands still when nothing comes).
  if (!flushing_ && (clock_pairs_.empty() || now_s - clock_pairs_.back().first >= 1.0)) {
    if (!clock_pairs_.empty() && newest_stamp_s_ <= clock_pairs_.back().second)
      clock_pairs_.clear();
    clock_pairs_.emplace_back(now_s, newest_stamp_s_);
    if (clock_pairs_.size() > 6) clock_pairs_.erase(clock_pairs_.begin());
  }
  for (const auto& c : scene_channels()) {
    const auto l = static_cast<Layer>(c.id);
    if (!dirty_[l]) continue;
    const double gap = (l == kTrack || l == kHealth) ? 1.0 : min_gap_s_;
    if (!flushing_ && sent_[l] && now_s - last_s_[l] < gap - 1e-9) continue;  // (clock rounding)
    dirty_[l] = false;
    std::string json = build(l, stamp_ns);
    if (json.empty()) continue;
    sent_[l] = true;
    last_s_[l] = now_s;
    out.push_back({c.id, std::move(json)});
  }
}

void SceneStream::flush(std::uint64_t stamp_ns, std::vector<Message>& out) {
  flushing_ = true;
  take(0.0, stamp_ns, out);
  flushing_ = false;
}

recording::McapDerived mcap_scene(std::optional<Datum> datum, double max_hz) {
  recording::McapDerived d;
  std::map<std::uint32_t, std::size_t> index_of;
  for (const auto& c : scene_channels()) {
    index_of[c.id] = d.channels.size();
    d.channels.push_back(
        {c.topic, "json", c.schema_name, "jsonschema", json_schema(c.schema_name)});
  }
  auto scene = std::make_shared<SceneStream>(datum, max_hz, 20000);
  auto due = std::make_shared<std::vector<SceneStream::Message>>();
  auto last_ns = std::make_shared<std::uint64_t>(0);
  // The scene's messages due now, as (derived channel index, payload) pairs.
  auto hand_out = [due, index_of](std::vector<std::pair<std::size_t, std::string>>& out) {
    for (auto& m : *due) out.emplace_back(index_of.at(m.channel), std::move(m.json));
  };
  d.derive = [scene, due, last_ns, hand_out](
                 const recording::Record& r,
                 std::vector<std::pair<std::size_t, std::string>>& out) {
    const bool decoded = dds::dispatch_type(r.type, [&]<class T>(std::type_identity<T>) {
      T sample;
      if (dds::from_cdr(r.cdr, sample) && dds::validate_sample(sample).empty()) scene->on(sample);
    });
    if (!decoded) return;
    *last_ns = static_cast<std::uint64_t>(std::llround(std::max(0.0, r.reception_s) * 1e9));
    due->clear();
    scene->take(r.reception_s, *last_ns, *due);
    hand_out(out);
  };
  d.finish = [scene, due, last_ns,
              hand_out](std::vector<std::pair<std::size_t, std::string>>& out) {
    due->clear();
    scene->flush(*last_ns, *due);
    hand_out(out);
  };
  return d;
}

}  // namespace taut::bridge
