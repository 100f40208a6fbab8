#pragma once
// Records every Taut topic into a RunDb: one reliable reader per topic ("taut.recorder"
// profile), each taken sample serialized back to CDR and inserted with its stamps and writer.
// The owner's thread calls drain(); it also hands each decoded sample to an observer.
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

namespace taut::cli {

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
  Recorder(dds::Participant& p, recording::RunDb& db, std::function<void()> wake)
      : db_(&db),
        readers_(make<msg::VehicleState>(p, dds::topics::kVehicleState, wake),
                 make<msg::SonarImage>(p, dds::topics::kSonarImage, wake),
                 make<msg::ObstacleMap>(p, dds::topics::kObstacleMap, wake),
                 make<msg::PlannedPath>(p, dds::topics::kPlannedPath, wake),
                 make<msg::ActuatorCommand>(p, dds::topics::kActuatorCommand, wake),
                 make<msg::MissionGoal>(p, dds::topics::kMissionGoal, wake),
                 make<msg::Health>(p, dds::topics::kHealth, wake)) {}

  // Records every waiting sample; calls observer(sample) for each. Returns how many.
  template <class Observer>
  std::size_t drain(double now_s, Observer&& observer) {
    std::size_t n = 0;
    std::apply([&](auto&... r) { ((n += drain_one(*r, now_s, observer)), ...); }, readers_);
    return n;
  }

  // Samples lost or refused by our readers, over all topics.
  std::uint64_t lost() const {
    std::uint64_t n = 0;
    std::apply([&](const auto&... r) { ((n += r->counters().lost), ...); }, readers_);
    return n;
  }
  std::uint64_t recorded() const { return recorded_; }

  // Records into `db` from now on, starting with the latest Health of every component seen
  // (its counts from process start are the new recording's baseline).
  void switch_to(recording::RunDb& db) {
    db_ = &db;
    for (const auto& [writer, rec] : last_health_) db_->insert(rec);
  }

 private:
  template <class T>
  static std::unique_ptr<dds::Reader<T>> make(dds::Participant& p, const dds::TopicSpec& spec,
                                              const std::function<void()>& wake) {
    dds::TopicSpec rec = spec;
    rec.qos_profile = "taut.recorder";
    const auto qos = p.reader_qos(rec);
    typename dds::Reader<T>::Options o;
    o.on_event = wake;
    o.qos = &qos;
    return std::make_unique<dds::Reader<T>>(p, spec, o);
  }

  template <class T, class Observer>
  std::size_t drain_one(dds::Reader<T>& r, double now_s, Observer& observer) {
    std::vector<T> samples;
    meta_.clear();
    r.take(samples, now_s, &meta_);
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const T& s = samples[i];
      recording::Record rec;
      rec.topic = std::string(r.spec().name);
      rec.type = std::string(dds::MsgTraits<T>::name);
      rec.reception_s = meta_[i].reception_wall_s;
      rec.stamp_s = s.header().stamp_s();
      rec.source_stamp_s = s.header().source_stamp_s();
      rec.seq = s.header().seq();
      rec.writer = handle_text(meta_[i].publication);
      rec.cdr = dds::to_cdr(s);
      db_->insert(rec);
      if constexpr (std::is_same_v<T, msg::Health>) last_health_[s.host() + "/" + s.component_name()] = rec;
      ++recorded_;
      observer(s);
    }
    return samples.size();
  }

  recording::RunDb* db_;
  std::tuple<std::unique_ptr<dds::Reader<msg::VehicleState>>,
             std::unique_ptr<dds::Reader<msg::SonarImage>>,
             std::unique_ptr<dds::Reader<msg::ObstacleMap>>,
             std::unique_ptr<dds::Reader<msg::PlannedPath>>,
             std::unique_ptr<dds::Reader<msg::ActuatorCommand>>,
             std::unique_ptr<dds::Reader<msg::MissionGoal>>,
             std::unique_ptr<dds::Reader<msg::Health>>>
      readers_;
  std::vector<dds::SampleMeta> meta_;
  std::map<std::string, recording::Record> last_health_;  // per host/component: its newest process
  std::uint64_t recorded_ = 0;
};

}  // namespace taut::cli
