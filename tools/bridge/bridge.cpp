#include "tools/bridge/bridge.hpp"

#include <tuple>

#include "common/dds/cdr.hpp"
#include "common/dds/msg_codec.hpp"
#include "common/dds/reader.hpp"
#include "common/dds/topics.hpp"
#include "common/recording/idl_schemas.hpp"
#include "tools/bridge/scene_stream.hpp"

namespace taut::bridge {

namespace {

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
  for (const auto& c : scene_channels()) {
    out.push_back({c.id, c.topic, "json", c.schema_name, json_schema(c.schema_name), "jsonschema"});
  }
  return out;
}

struct Bridge::State {
  foxglove::Server server;
  SceneStream scene;
  std::tuple<Topic<msg::VehicleState>, Topic<msg::SonarImage>, Topic<msg::ObstacleMap>,
             Topic<msg::PlannedPath>, Topic<msg::ActuatorCommand>, Topic<msg::MissionGoal>,
             Topic<msg::Health>, Topic<msg::Contact>>
      topics;
  std::vector<SceneStream::Message> due;
  const std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  std::uint64_t samples = 0, refused = 0, scene_messages = 0;

  explicit State(const BridgeOptions& o)
      : server(o.server, bridge_channels()), scene(o.datum, o.scene_hz, o.track_points) {}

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
      server.publish(t.channel, static_cast<std::uint64_t>(meta.reception_wall_s * 1e9),
                     std::make_shared<const std::string>(s.cdr.begin(), s.cdr.end()));
      scene.on(decoded);
    });
  }
};

Bridge::Bridge(dds::Participant& p, BridgeOptions o, std::function<void()> on_data)
    : s_(std::make_unique<State>(o)) {
  auto make = [&]<class T>(Topic<T>& t, const dds::TopicSpec& spec) {
    // Streams best effort (a slow bridge never holds a writer back); the goal and Health
    // reliable and durable, so a bridge started mid-mission shows them at once.
    const bool durable =
        spec.name == dds::topics::kMissionGoal.name || spec.name == dds::topics::kHealth.name;
    const auto qos = p.reader_qos(dds::TopicSpec{
        spec.name, spec.type_name, durable ? "taut.monitor.durable" : "taut.monitor", 0.0});
    // The channel ids of bridge_channels(): a topic's place in kAll, from 1.
    for (std::size_t i = 0; i < dds::topics::kAll.size(); ++i) {
      if (dds::topics::kAll[i].name == spec.name) t.channel = static_cast<std::uint32_t>(i + 1);
    }
    t.reader = dds::RawReader::of<T>(p, spec, {on_data, &qos});
  };
  auto& [vs, si, om, pp, ac, mg, he, co] = s_->topics;
  make(vs, dds::topics::kVehicleState);
  make(si, dds::topics::kSonarImage);
  make(om, dds::topics::kObstacleMap);
  make(pp, dds::topics::kPlannedPath);
  make(ac, dds::topics::kActuatorCommand);
  make(mg, dds::topics::kMissionGoal);
  make(he, dds::topics::kHealth);
  make(co, dds::topics::kContacts);
}

Bridge::~Bridge() = default;

void Bridge::poll() {
  State& s = *s_;
  std::apply([&](auto&... t) { (s.take(t), ...); }, s.topics);
  s.due.clear();
  const double now_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - s.start).count();
  const std::uint64_t ns = wall_ns();
  s.scene.take(now_s, ns, s.due);
  for (auto& m : s.due) {
    ++s.scene_messages;
    s.server.publish(m.channel, ns, std::make_shared<const std::string>(std::move(m.json)));
  }
}

void Bridge::finish() {
  State& s = *s_;
  std::apply([&](auto&... t) { (s.take(t), ...); }, s.topics);
  s.due.clear();
  const std::uint64_t ns = wall_ns();
  s.scene.flush(ns, s.due);
  for (auto& m : s.due) {
    ++s.scene_messages;
    s.server.publish(m.channel, ns, std::make_shared<const std::string>(std::move(m.json)));
  }
  s.server.shutdown("the bridge stopped", 1.0);
}

std::uint16_t Bridge::port() const { return s_->server.port(); }

BridgeStats Bridge::stats() const {
  return {s_->server.stats(), s_->samples, s_->refused, s_->scene_messages};
}

}  // namespace taut::bridge
