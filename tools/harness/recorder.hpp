#pragma once
// Records every Taut topic into a RunDb: one reliable pass-through reader per topic
// ("taut.recorder" profile). Each sample is stored as the bytes that came off the wire, with
// the stamps read from its header and the writer's GUID: nothing is decoded or re-encoded.
// The owner's thread calls drain() (it polls; the readers hold what arrives between polls);
// the observer gets the samples of the types it takes, decoded (and validated) for it alone.
// switch_to() moves recording to another RunDb (one per soak leg) without a sample lost.

#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <type_traits>

#include "common/dds/cdr.hpp"
#include "common/dds/reader.hpp"
#include "common/dds/topics.hpp"
#include "common/recording/run_db.hpp"

namespace taut::harness {

inline std::string handle_text(const dds::fdds::InstanceHandle_t& h) {
  std::string out;
  char b[3];
  for (std::size_t i = 0; i < 16; ++i) {
    std::snprintf(b, sizeof b, "%02x", static_cast<unsigned>(h.value[i]));
    out += b;
  }
  return out;
}

class Recorder {
 public:
  Recorder(dds::Participant& p, recording::RunDb& db)
      : db_(&db),
        readers_(make<msg::VehicleState>(p, dds::topics::kVehicleState),
                 make<msg::SonarImage>(p, dds::topics::kSonarImage),
                 make<msg::ObstacleMap>(p, dds::topics::kObstacleMap),
                 make<msg::PlannedPath>(p, dds::topics::kPlannedPath),
                 make<msg::ActuatorCommand>(p, dds::topics::kActuatorCommand),
                 make<msg::MissionGoal>(p, dds::topics::kMissionGoal),
                 make<msg::Health>(p, dds::topics::kHealth),
                 make<msg::Contact>(p, dds::topics::kContacts)) {}

  // Records every waiting sample; hands observer(sample) each one of a type it takes.
  // Returns how many were recorded.
  template <class Observer>
  std::size_t drain(double now_s, Observer&& observer) {
    std::size_t n = 0;
    std::apply([&](auto&... r) { ((n += drain_one(r, now_s, observer)), ...); }, readers_);
    return n;
  }

  // Samples our readers lost (a writer no longer held them), over all topics.
  std::uint64_t lost() const {
    std::uint64_t n = 0;
    std::apply([&](const auto&... r) { ((n += r.reader->counters().lost), ...); }, readers_);
    return n;
  }
  std::uint64_t recorded() const { return recorded_; }
  // MissionGoal writers the recorder's goal reader has matched now.
  std::uint32_t goal_writers_matched() const {
    return std::get<Topic<msg::MissionGoal>>(readers_).reader->counters().matched.load();
  }

  // Records into `db` from now on, starting with the latest Health of every component seen
  // (its counts from process start are the new recording's baseline).
  void switch_to(recording::RunDb& db) {
    db_ = &db;
    for (const auto& [writer, rec] : last_health_) db_->insert(rec);
  }

 private:
  template <class T>
  struct Topic {
    std::unique_ptr<dds::RawReader> reader;
  };

  template <class T>
  static Topic<T> make(dds::Participant& p, const dds::TopicSpec& spec) {
    dds::TopicSpec rec = spec;
    // The goal durable: one sent before the recorder matched its writer still comes.
    rec.qos_profile =
        spec.name == dds::topics::kMissionGoal.name ? "taut.recorder.durable" : "taut.recorder";
    const auto qos = p.reader_qos(rec);
    return {dds::RawReader::of<T>(p, spec, {nullptr, &qos})};
  }

  template <class T, class Observer>
  std::size_t drain_one(Topic<T>& topic, double now_s, Observer& observer) {
    dds::RawReader& r = *topic.reader;
    return r.take(now_s, [&](dds::RawSample& s, const dds::SampleMeta& meta) {
      recording::Record& rec = record_;
      rec.topic = std::string(r.spec().name);
      rec.type = std::string(dds::MsgTraits<T>::name);
      rec.reception_s = meta.reception_wall_s;
      rec.stamp_s = s.header.stamp_s;
      rec.source_stamp_s = s.header.source_stamp_s;
      rec.seq = s.header.seq;
      rec.writer = handle_text(meta.publication);
      // Swapped, not copied: record_ and the readers' buffers trade places and keep their
      // capacity, so recording allocates nothing once each has held a sonar image.
      rec.cdr.swap(s.cdr);
      db_->insert(rec);
      ++recorded_;
      constexpr bool observed = std::is_invocable_v<Observer&, const T&>;
      if constexpr (observed || std::is_same_v<T, msg::Health>) {
        T decoded;
        const std::string why = dds::from_cdr(rec.cdr, decoded)
                                    ? dds::validate_sample(decoded)
                                    : "malformed payload (CDR deserialization failed)";
        if (!why.empty()) {
          r.refused(why + " (recorded as received)");  // taken, so also counted as a sample
          return;
        }
        if constexpr (std::is_same_v<T, msg::Health>) {
          last_health_[decoded.host() + "/" + decoded.component_name()] = rec;
        }
        if constexpr (observed) observer(decoded);
      }
    });
  }

  recording::RunDb* db_;
  std::tuple<Topic<msg::VehicleState>, Topic<msg::SonarImage>, Topic<msg::ObstacleMap>,
             Topic<msg::PlannedPath>, Topic<msg::ActuatorCommand>, Topic<msg::MissionGoal>,
             Topic<msg::Health>, Topic<msg::Contact>>
      readers_;
  recording::Record record_;                              // reused: its buffer keeps its capacity
  std::map<std::string, recording::Record> last_health_;  // per host/component: its newest process
  std::uint64_t recorded_ = 0;
};

}  // namespace taut::harness
