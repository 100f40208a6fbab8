#include "tools/bridge/bridge.hpp"

#include <cmath>
#include <tuple>

#include "common/dds/cdr.hpp"
#include "common/dds/msg_codec.hpp"
#include "common/dds/reader.hpp"
#include "common/dds/topics.hpp"
#include "common/recording/idl_schemas.hpp"

namespace taut::bridge {

namespace {

using steady = std::chrono::steady_clock;

// Scene channels, after the Taut topics' (1 .. kAll.size()).
enum Layer : std::uint32_t {
  kObstacles = 16,
  kCObstacles,
  kKnownArea,
  kSonarFan,
  kPath,
  kGoal,
  kVehicle,
  kTrack,
  kCurrent,
  kTf,
  kLocation,
  kHealth,
  kLayerEnd
};

struct LayerSpec {
  Layer id;
  const char* topic;
  const char* schema;
};
constexpr LayerSpec kLayers[] = {
    {kObstacles, "/scene/obstacles", "foxglove.SceneUpdate"},
    {kCObstacles, "/scene/c_obstacles", "foxglove.SceneUpdate"},
    {kKnownArea, "/scene/known_area", "foxglove.SceneUpdate"},
    {kSonarFan, "/scene/sonar_fan", "foxglove.SceneUpdate"},
    {kPath, "/scene/path", "foxglove.SceneUpdate"},
    {kGoal, "/scene/goal", "foxglove.SceneUpdate"},
    {kVehicle, "/scene/vehicle", "foxglove.SceneUpdate"},
    {kTrack, "/scene/track", "foxglove.SceneUpdate"},
    {kCurrent, "/scene/current", "foxglove.SceneUpdate"},
    {kTf, "/tf", "foxglove.FrameTransform"},
    {kLocation, "/location", "foxglove.LocationFix"},
    {kHealth, "/health", "taut.HealthTable"},
};

std::uint64_t wall_ns() {
  return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                        std::chrono::system_clock::now().time_since_epoch())
                                        .count());
}

template <class T>
struct Topic {
  std::uint32_t channel = 0;
  std::unique_ptr<dds::RawReader> reader;
};

}  // namespace

std::vector<foxglove::Channel> bridge_channels() {
  std::vector<foxglove::Channel> out;
  std::uint32_t id = 1;
  for (const auto& t : dds::topics::kAll) {
    out.push_back({id++, std::string(t.name), "cdr", std::string(t.type_name),
                   recording::omgidl_schema(t.type_name), "omgidl"});
  }
  for (const auto& l : kLayers) {
    out.push_back({l.id, l.topic, "json", l.schema, json_schema(l.schema), "jsonschema"});
  }
  return out;
}

struct Bridge::State {
  BridgeOptions o;
  foxglove::Server server;
  std::tuple<Topic<msg::VehicleState>, Topic<msg::SonarImage>, Topic<msg::ObstacleMap>,
             Topic<msg::PlannedPath>, Topic<msg::ActuatorCommand>, Topic<msg::MissionGoal>,
             Topic<msg::Health>>
      topics;
  // The newest of each input, and what changed since its layers were published.
  std::optional<msg::VehicleState> vehicle;
  std::optional<msg::SonarImage> sonar;
  std::optional<msg::ObstacleMap> map;
  std::optional<msg::PlannedPath> path;
  std::optional<msg::MissionGoal> goal;
  std::map<std::string, msg::Health> health;
  std::vector<msg::Vec2> track;
  double newest_stamp_s = 0;
  bool dirty[kLayerEnd] = {};
  steady::time_point last[kLayerEnd] = {};
  std::uint64_t samples = 0, refused = 0, scene_messages = 0;

  State(BridgeOptions opts) : o(std::move(opts)), server(o.server, bridge_channels()) {}

  void mark(std::initializer_list<Layer> layers) {
    for (Layer l : layers) dirty[l] = true;
  }

  // --datum, else the mission's.
  std::optional<Datum> datum() const {
    if (o.datum) return o.datum;
    if (goal && goal->has_datum())
      return Datum{goal->datum_latitude_deg(), goal->datum_longitude_deg()};
    return std::nullopt;
  }

  void on(const msg::VehicleState& s) {
    if (!track.empty()) {
      const auto& b = track.back();
      if (std::hypot(s.truth().x_m() - b.x(), s.truth().y_m() - b.y()) < 0.5) {
        vehicle = s;
        mark({kVehicle, kCurrent, kTf, kLocation});
        return;
      }
    }
    msg::Vec2 p;
    p.x(s.truth().x_m());
    p.y(s.truth().y_m());
    track.push_back(p);
    if (track.size() > o.track_points) {
      std::size_t k = 0;
      for (std::size_t i = 0; i < track.size(); i += 2) track[k++] = track[i];
      track.resize(k);
    }
    vehicle = s;
    mark({kVehicle, kCurrent, kTf, kLocation, kTrack});
  }
  void on(const msg::SonarImage& s) {
    sonar = s;
    mark({kSonarFan});
  }
  void on(const msg::ObstacleMap& m) {
    const bool changed = !map || map->map_version() != m.map_version();
    map = m;
    if (changed) mark({kObstacles, kCObstacles, kKnownArea});
  }
  void on(const msg::PlannedPath& p) {
    path = p;
    mark({kPath});
  }
  void on(const msg::ActuatorCommand&) {}
  void on(const msg::MissionGoal& g) {
    if (!goal || goal->header().stamp_s() != g.header().stamp_s()) track.clear();  // a new leg
    goal = g;
    mark({kGoal, kTrack, kLocation});
  }
  void on(const msg::Health& h) {
    health[h.host() + "/" + h.component_name()] = h;
    mark({kHealth});
  }

  template <class T>
  void take(Topic<T>& t) {
    T decoded;
    t.reader->take(0.0, [&](dds::RawSample& s, const dds::SampleMeta& meta) {
      ++samples;
      const std::string why = dds::from_cdr(s.cdr, decoded)
                                  ? dds::validate_sample(decoded)
                                  : "malformed payload (CDR deserialization failed)";
      if (!why.empty()) {  // a sample no reader of ours would take is not shown either
        ++refused;
        t.reader->refused(why);
        return;
      }
      newest_stamp_s = std::max(newest_stamp_s, s.header.stamp_s);
      server.publish(t.channel, static_cast<std::uint64_t>(meta.reception_wall_s * 1e9),
                     std::make_shared<const std::string>(s.cdr.begin(), s.cdr.end()));
      on(decoded);
    });
  }

  std::string build(Layer l, std::uint64_t ns) {
    switch (l) {
      case kObstacles:
        return map ? obstacles_scene(*map, ns) : "";
      case kCObstacles:
        return map ? c_obstacles_scene(*map, ns) : "";
      case kKnownArea:
        return map ? known_area_scene(*map, ns) : "";
      case kSonarFan:
        return sonar && vehicle ? sonar_fan_scene(*sonar, vehicle->nav(), ns) : "";
      case kPath:
        return path ? path_scene(*path, ns) : "";
      case kGoal:
        return goal ? goal_scene(*goal, ns) : "";
      case kVehicle:
        return vehicle ? vehicle_scene(*vehicle, ns) : "";
      case kTrack:
        return track_scene(track, ns);
      case kCurrent:
        return vehicle ? current_scene(*vehicle, ns) : "";
      case kTf:
        return vehicle ? vehicle_transform(*vehicle, ns) : "";
      case kLocation:
        return vehicle && datum() ? location_fix(*vehicle, *datum(), ns) : "";
      case kHealth:
        return health_table(health, newest_stamp_s, ns);
      case kLayerEnd:
        break;
    }
    return "";
  }

  void publish_scene() {
    const auto now = steady::now();
    const auto period = std::chrono::duration_cast<steady::duration>(
        std::chrono::duration<double>(1.0 / o.scene_hz));
    const std::uint64_t ns = wall_ns();
    for (const auto& spec : kLayers) {
      const Layer l = spec.id;
      if (!dirty[l]) continue;
      const auto min_gap = (l == kTrack || l == kHealth) ? std::chrono::seconds(1) : period;
      if (now - last[l] < min_gap) continue;
      dirty[l] = false;
      last[l] = now;
      std::string text = build(l, ns);
      if (text.empty()) continue;
      ++scene_messages;
      server.publish(l, ns, std::make_shared<const std::string>(std::move(text)));
    }
  }
};

Bridge::Bridge(dds::Participant& p, BridgeOptions o, std::function<void()> on_data)
    : s_(std::make_unique<State>(std::move(o))) {
  std::uint32_t id = 1;
  auto make = [&]<class T>(Topic<T>& t, const dds::TopicSpec& spec) {
    // Streams best effort (a slow bridge never holds a writer back); the goal and Health
    // reliable and durable, so a bridge started mid-mission shows them at once.
    const bool durable =
        spec.name == dds::topics::kMissionGoal.name || spec.name == dds::topics::kHealth.name;
    const auto qos = p.reader_qos(dds::TopicSpec{
        spec.name, spec.type_name, durable ? "taut.monitor.durable" : "taut.monitor", 0.0});
    t.channel = id++;
    t.reader = dds::RawReader::of<T>(p, spec, {on_data, &qos});
  };
  auto& [vs, si, om, pp, ac, mg, he] = s_->topics;
  make(vs, dds::topics::kVehicleState);
  make(si, dds::topics::kSonarImage);
  make(om, dds::topics::kObstacleMap);
  make(pp, dds::topics::kPlannedPath);
  make(ac, dds::topics::kActuatorCommand);
  make(mg, dds::topics::kMissionGoal);
  make(he, dds::topics::kHealth);
}

Bridge::~Bridge() = default;

void Bridge::poll() {
  std::apply([&](auto&... t) { (s_->take(t), ...); }, s_->topics);
  s_->publish_scene();
}

std::uint16_t Bridge::port() const { return s_->server.port(); }

BridgeStats Bridge::stats() const {
  return {s_->server.stats(), s_->samples, s_->refused, s_->scene_messages};
}

}  // namespace taut::bridge
