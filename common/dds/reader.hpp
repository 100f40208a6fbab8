#pragma once
// A typed DDS reader that counts what Health reports (matched writers, requested deadline
// misses, writers that lost liveliness, lost and rejected samples) and refuses malformed or
// invalid samples instead of passing them on. Samples are taken by the owner's thread;
// the optional event callback (from a DDS thread) only wakes that thread.

#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "common/dds/checked_type.hpp"
#include "common/dds/msg_codec.hpp"
#include "common/dds/participant.hpp"

namespace taut::dds {

class ReaderListener : public fdds::DataReaderListener {
 public:
  ReaderListener(std::shared_ptr<EndpointCounters> c, std::function<void()> on_event)
      : counters_(std::move(c)), on_event_(std::move(on_event)) {}
  void on_data_available(fdds::DataReader*) override;
  void on_subscription_matched(fdds::DataReader*, const fdds::SubscriptionMatchedStatus&) override;
  void on_requested_deadline_missed(fdds::DataReader*,
                                    const fdds::RequestedDeadlineMissedStatus&) override;
  void on_liveliness_changed(fdds::DataReader*, const fdds::LivelinessChangedStatus&) override;
  void on_sample_lost(fdds::DataReader*, const fdds::SampleLostStatus&) override;
  void on_sample_rejected(fdds::DataReader*, const fdds::SampleRejectedStatus&) override;

 private:
  void notify();
  std::shared_ptr<EndpointCounters> counters_;
  std::function<void()> on_event_;
};

// Where a taken sample came from.
struct SampleMeta {
  fdds::InstanceHandle_t publication;  // the writer
  double reception_wall_s = 0.0;       // when DDS received it, Unix seconds (wall clock)
};

template <Message T>
class Reader {
 public:
  struct Options {
    std::function<void()> on_event;                   // data, match or liveliness change
    std::function<std::string(const T&)> validator;   // extra checks; non-empty = reject
    const fdds::DataReaderQos* qos = nullptr;         // override of the topic profile
  };

  Reader(Participant& p, const TopicSpec& spec, Options options = {})
      : participant_(p), spec_(spec), options_(std::move(options)),
        counters_(p.add_endpoint(spec, false)),
        listener_(counters_, options_.on_event) {
    fdds::Topic* topic = p.topic(spec, checked_type_support<T>());
    const fdds::DataReaderQos qos = options_.qos ? *options_.qos : p.reader_qos(spec);
    reader_ = p.subscriber()->create_datareader(topic, qos, &listener_,
                                                fdds::StatusMask::all());
    if (!reader_) throw DdsError("could not create a reader for " + std::string(spec.name));
    counters_->deadline_s = seconds_or_zero(reader_->get_qos().deadline().period);
  }
  ~Reader() {
    reader_->set_listener(nullptr);
    participant_.subscriber()->delete_datareader(reader_);
  }
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;

  // Appends every available valid sample to `out`; returns how many were appended.
  // `now_s` is the sim time, recorded as the time of the last sample.
  std::size_t take(std::vector<T>& out, double now_s, std::vector<SampleMeta>* meta = nullptr) {
    std::size_t n = 0;
    while (true) {
      T sample;
      fdds::SampleInfo info;
      const std::uint64_t failures_before = detail::thread_deserialize_failures();
      const auto rc = reader_->take_next_sample(&sample, &info);
      const std::uint64_t failed = detail::thread_deserialize_failures() - failures_before;
      if (failed) {
        counters_->rejected += failed;
        counters_->set_last_rejection("malformed payload (CDR deserialization failed)");
      }
      if (rc == ReturnCode::RETCODE_NO_DATA) break;
      if (rc != ReturnCode::RETCODE_OK) {
        if (failed) continue;  // the malformed sample is gone; look at the next one
        break;
      }
      if (!info.valid_data) continue;
      const double received = static_cast<double>(info.reception_timestamp.seconds()) +
                              static_cast<double>(info.reception_timestamp.nanosec()) * 1e-9;
      // The requested deadline counts invalid samples too. Not noted: a sample that did not
      // decode (no reception time), or one a KEEP_LAST history replaced before it was taken.
      counters_->note_event(received);
      std::string why = validate_sample(sample);
      if (why.empty() && options_.validator) why = options_.validator(sample);
      if (!why.empty()) {
        ++counters_->rejected;
        counters_->set_last_rejection(why);
        continue;
      }
      ++counters_->samples;
      counters_->last_sample_s = now_s;
      if (meta) meta->push_back({info.publication_handle, received});
      out.push_back(std::move(sample));
      ++n;
    }
    return n;
  }

  // The newest valid sample, if any arrived since the last call; older ones are dropped.
  bool take_latest(T& out, double now_s) {
    std::vector<T> all;
    if (take(all, now_s) == 0) return false;
    out = std::move(all.back());
    return true;
  }

  const EndpointCounters& counters() const { return *counters_; }
  const TopicSpec& spec() const { return spec_; }
  fdds::DataReader* raw() const { return reader_; }

 private:
  using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;
  Participant& participant_;
  TopicSpec spec_;
  Options options_;
  std::shared_ptr<EndpointCounters> counters_;
  ReaderListener listener_;
  fdds::DataReader* reader_ = nullptr;
};

}  // namespace taut::dds
