#pragma once
// DDS readers that count what Health reports (matched writers, requested deadline misses,
// writers that lost liveliness, lost and refused samples) and refuse malformed or invalid
// samples instead of passing them on. Samples are taken by the owner's thread; the optional
// event callback (from a DDS thread) only wakes that thread.
//   Reader<T>:  decoded samples of an IDL type.
//   RawReader:  the serialized bytes as they came off the wire, no decode (the recorder).

#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "common/cdr/cdr_header.hpp"
#include "common/dds/cdr.hpp"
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

// What both readers share: the DDS reader of one topic, its listener and its counters.
class ReaderEndpoint {
 public:
  ReaderEndpoint(Participant& p, const TopicSpec& spec, fdds::TypeSupport type,
                 const fdds::DataReaderQos* qos, std::function<void()> on_event);
  ~ReaderEndpoint();
  ReaderEndpoint(const ReaderEndpoint&) = delete;
  ReaderEndpoint& operator=(const ReaderEndpoint&) = delete;

  // Takes every available sample into `sample` (of the type support's data type, reused: a
  // buffer keeps its capacity from one sample to the next). refuse(sample) returns why it is
  // refused (counted, dropped) or "" to keep it, and may complete what it checked (the raw
  // reader's parsed header); kept samples go to keep(sample, meta), which may move from it. Returns
  // how many were kept. `now_s`: sim time of the last sample.
  template <class S, class Refuse, class Keep>
  std::size_t take(double now_s, S& sample, Refuse&& refuse, Keep&& keep) {
    std::size_t n = 0;
    while (true) {
      fdds::SampleInfo info;
      const std::uint64_t failures_before = detail::thread_deserialize_failures();
      const auto rc = reader_->take_next_sample(&sample, &info);
      const std::uint64_t failed = detail::thread_deserialize_failures() - failures_before;
      if (failed) refused(failed, "malformed payload (CDR deserialization failed)");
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
      if (const std::string why = refuse(sample); !why.empty()) {
        refused(1, why);
        continue;
      }
      ++counters_->samples;
      counters_->last_sample_s = now_s;
      keep(sample, SampleMeta{info.publication_handle, received});
      ++n;
    }
    return n;
  }

  // Counts `n` samples refused after they were taken, and why.
  void refused(std::uint64_t n, const std::string& why) {
    counters_->rejected += n;
    counters_->set_last_rejection(why);
  }

  const EndpointCounters& counters() const { return *counters_; }
  const TopicSpec& spec() const { return spec_; }
  fdds::DataReader* raw() const { return reader_; }

 private:
  using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;
  Participant& participant_;
  TopicSpec spec_;
  std::shared_ptr<EndpointCounters> counters_;
  ReaderListener listener_;
  fdds::DataReader* reader_ = nullptr;
};

template <Message T>
class Reader {
 public:
  struct Options {
    std::function<void()> on_event;                  // data, match or liveliness change
    std::function<std::string(const T&)> validator;  // extra checks; non-empty = reject
    const fdds::DataReaderQos* qos = nullptr;        // override of the topic profile
  };

  Reader(Participant& p, const TopicSpec& spec, Options options = {})
      : validator_(std::move(options.validator)),
        endpoint_(p, spec, checked_type_support<T>(), options.qos, std::move(options.on_event)) {}

  // Appends every available valid sample to `out`; returns how many were appended.
  // `now_s` is the sim time, recorded as the time of the last sample.
  std::size_t take(std::vector<T>& out, double now_s, std::vector<SampleMeta>* meta = nullptr) {
    T sample;
    return endpoint_.take(
        now_s, sample,
        [&](const T& s) {
          std::string why = validate_sample(s);
          if (why.empty() && validator_) why = validator_(s);
          return why;
        },
        [&](T& s, const SampleMeta& m) {
          if (meta) meta->push_back(m);
          out.push_back(std::move(s));
        });
  }

  // The newest valid sample, if any arrived since the last call; older ones are dropped.
  bool take_latest(T& out, double now_s) {
    std::vector<T> all;
    if (take(all, now_s) == 0) return false;
    out = std::move(all.back());
    return true;
  }

  const EndpointCounters& counters() const { return endpoint_.counters(); }
  const TopicSpec& spec() const { return endpoint_.spec(); }
  fdds::DataReader* raw() const { return endpoint_.raw(); }

 private:
  std::function<std::string(const T&)> validator_;
  ReaderEndpoint endpoint_;
};

// A sample as it came off the wire: its serialized bytes (CDR with the encapsulation header)
// and the common header read from them.
struct RawSample {
  std::vector<std::uint8_t> cdr;
  cdr::CdrHeader header;
};

// A type support registered under T's name whose samples are RawSample: it matches T's writers
// (every Taut type is unkeyed) and copies each payload out unchanged.
class RawType : public fdds::TopicDataType {
 public:
  RawType(std::string_view name, std::uint32_t max_size);
  bool serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) override;
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override;
  std::function<std::uint32_t()> getSerializedSizeProvider(void* data) override;
  void* createData() override;
  void deleteData(void* data) override;
  bool getKey(void*, eprosima::fastrtps::rtps::InstanceHandle_t*, bool) override { return false; }
};

// Reads one topic's samples without decoding them. A payload that does not start with a Taut
// sample header (cdr_header.hpp) is refused and counted.
class RawReader {
 public:
  struct Options {
    std::function<void()> on_event;            // data, match or liveliness change
    const fdds::DataReaderQos* qos = nullptr;  // override of the topic profile
  };

  template <Message T>
  static std::unique_ptr<RawReader> of(Participant& p, const TopicSpec& spec, Options o) {
    return std::make_unique<RawReader>(p, spec, MsgTraits<T>::name, type_support<T>().m_typeSize,
                                       std::move(o));
  }
  // (An overload, not a default argument: the nested struct's initializers are not usable
  // in a default argument inside its own class, and clang says so.)
  template <Message T>
  static std::unique_ptr<RawReader> of(Participant& p, const TopicSpec& spec) {
    return of<T>(p, spec, Options{});
  }
  RawReader(Participant& p, const TopicSpec& spec, std::string_view type_name,
            std::uint32_t max_size, Options o);

  // Calls f(sample, meta) for every available sample, in arrival order; the sample's buffer is
  // reused for the next one (f may swap it for another buffer). Returns how many.
  template <class F>
  std::size_t take(double now_s, F&& f) {
    return endpoint_.take(
        now_s, scratch_,
        [](RawSample& s) {
          const auto h = cdr::cdr_header(s.cdr);
          if (!h) return cdr::cdr_header_problem(s.cdr);
          s.header = *h;
          return std::string();
        },
        f);
  }
  // The same, appended to `out` and `meta` (tests, tools).
  std::size_t take(std::vector<RawSample>& out, double now_s, std::vector<SampleMeta>& meta) {
    return take(now_s, [&](RawSample& s, const SampleMeta& m) {
      out.push_back(s);
      meta.push_back(m);
    });
  }

  // Counts a sample refused by the owner after the take (e.g. one that does not decode).
  void refused(const std::string& why) { endpoint_.refused(1, why); }

  const EndpointCounters& counters() const { return endpoint_.counters(); }
  const TopicSpec& spec() const { return endpoint_.spec(); }

 private:
  ReaderEndpoint endpoint_;
  RawSample scratch_;
};

}  // namespace taut::dds
