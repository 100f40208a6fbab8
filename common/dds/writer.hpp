#pragma once
// A typed DDS writer that fills the common header (sequence number, stamps) and counts what
// Health reports: matched readers, samples, offered deadline misses and the late gaps between
// writes behind them, liveliness lost.

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>

#include <chrono>
#include <memory>
#include <string>

#include "common/dds/checked_type.hpp"
#include "common/dds/participant.hpp"

namespace taut::dds {

class WriterListener : public fdds::DataWriterListener {
 public:
  explicit WriterListener(std::shared_ptr<EndpointCounters> c) : counters_(std::move(c)) {}
  void on_publication_matched(fdds::DataWriter*, const fdds::PublicationMatchedStatus&) override;
  void on_offered_deadline_missed(fdds::DataWriter*,
                                  const fdds::OfferedDeadlineMissedStatus&) override;
  void on_liveliness_lost(fdds::DataWriter*, const fdds::LivelinessLostStatus&) override;

 private:
  std::shared_ptr<EndpointCounters> counters_;
};

template <Message T>
class Writer {
 public:
  Writer(Participant& p, const TopicSpec& spec, const fdds::DataWriterQos* qos = nullptr)
      : participant_(p), spec_(spec), counters_(p.add_endpoint(spec, true)), listener_(counters_) {
    fdds::Topic* topic = p.topic(spec, checked_type_support<T>());
    writer_ = p.publisher()->create_datawriter(topic, qos ? *qos : p.writer_qos(spec), &listener_,
                                               fdds::StatusMask::all());
    if (!writer_) {
      throw DdsError("could not create a writer for " + std::string(spec.name) + p.refusal_hint());
    }
    counters_->deadline_s = seconds_or_zero(writer_->get_qos().deadline().period);
  }
  ~Writer() {
    writer_->set_listener(nullptr);
    participant_.publisher()->delete_datawriter(writer_);
  }
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  // Stamps the header (next sequence number, stamp_s, the ping it derives from and the
  // navigation it used, both sim time; idl/common.idl) and writes.
  // Returns false if DDS refused the sample (counted as an error by the caller).
  bool write(T& sample, double stamp_s, double source_stamp_s, double nav_stamp_s) {
    auto& h = sample.header();
    h.seq(++seq_);
    h.stamp_s(stamp_s);
    h.source_stamp_s(source_stamp_s);
    h.nav_stamp_s(nav_stamp_s);
    return write_as_is(sample, stamp_s);
  }
  // Writes without touching the header (replay, tests).
  bool write_as_is(T& sample, double now_s) {
    if (!writer_->write(&sample)) return false;
    // The offered deadline timer restarted inside write(): for the longest gap Health reports.
    counters_->note_event(
        std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count());
    ++counters_->samples;
    counters_->last_sample_s = now_s;
    return true;
  }

  // Waits up to `timeout_s` (wall) until every matched reliable reader acknowledged what
  // was written; true when they all did. A last sample written just before the writer is
  // deleted is otherwise not guaranteed to leave the process.
  bool flush(double timeout_s) {
    const auto ns = static_cast<std::int64_t>(timeout_s * 1e9);
    return writer_->wait_for_acknowledgments(
               eprosima::fastrtps::Duration_t(static_cast<std::int32_t>(ns / 1000000000),
                                              static_cast<std::uint32_t>(ns % 1000000000))) ==
           eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK;
  }

  const EndpointCounters& counters() const { return *counters_; }
  fdds::DataWriter* raw() const { return writer_; }
  std::uint64_t last_seq() const { return seq_; }

 private:
  Participant& participant_;
  TopicSpec spec_;
  std::shared_ptr<EndpointCounters> counters_;
  WriterListener listener_;
  fdds::DataWriter* writer_ = nullptr;
  std::uint64_t seq_ = 0;
};

}  // namespace taut::dds
