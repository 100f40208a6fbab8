#include "common/dds/checked_type.hpp"
#include "common/dds/reader.hpp"
#include "common/dds/writer.hpp"

#include <cstring>

namespace taut::dds {

namespace detail {
std::uint64_t& thread_deserialize_failures() {
  thread_local std::uint64_t failures = 0;
  return failures;
}
}  // namespace detail

namespace {
std::uint32_t non_negative(std::int32_t v) { return v < 0 ? 0u : static_cast<std::uint32_t>(v); }
}  // namespace

void ReaderListener::on_subscription_matched(fdds::DataReader*,
                                             const fdds::SubscriptionMatchedStatus& s) {
  counters_->matched = non_negative(s.current_count);
  notify();
}

void ReaderListener::on_requested_deadline_missed(fdds::DataReader*,
                                                  const fdds::RequestedDeadlineMissedStatus& s) {
  counters_->deadline_misses += s.total_count_change;
}

void ReaderListener::on_liveliness_changed(fdds::DataReader*,
                                           const fdds::LivelinessChangedStatus& s) {
  counters_->alive_writers = non_negative(s.alive_count);
  if (s.not_alive_count_change > 0) {
    counters_->liveliness_changes += static_cast<std::uint64_t>(s.not_alive_count_change);
  }
  notify();
}

void ReaderListener::on_sample_lost(fdds::DataReader*, const fdds::SampleLostStatus& s) {
  if (s.total_count_change > 0) counters_->lost += static_cast<std::uint64_t>(s.total_count_change);
}

void ReaderListener::on_sample_rejected(fdds::DataReader*, const fdds::SampleRejectedStatus& s) {
  if (s.total_count_change > 0) {
    counters_->rejected += static_cast<std::uint64_t>(s.total_count_change);
    counters_->set_last_rejection("rejected by the reader's resource limits");
  }
}

void ReaderListener::on_data_available(fdds::DataReader*) { notify(); }

void ReaderListener::notify() {
  if (on_event_) on_event_();
}

ReaderEndpoint::ReaderEndpoint(Participant& p, const TopicSpec& spec, fdds::TypeSupport type,
                               const fdds::DataReaderQos* qos, std::function<void()> on_event)
    : participant_(p),
      spec_(spec),
      counters_(p.add_endpoint(spec, false)),
      listener_(counters_, std::move(on_event)) {
  fdds::Topic* topic = p.topic(spec, std::move(type));
  reader_ = p.subscriber()->create_datareader(topic, qos ? *qos : p.reader_qos(spec), &listener_,
                                              fdds::StatusMask::all());
  if (!reader_) {
    throw DdsError("could not create a reader for " + std::string(spec.name) + p.refusal_hint());
  }
  counters_->deadline_s = seconds_or_zero(reader_->get_qos().deadline().period);
}

ReaderEndpoint::~ReaderEndpoint() {
  reader_->set_listener(nullptr);
  participant_.subscriber()->delete_datareader(reader_);
}

RawType::RawType(std::string_view name, std::uint32_t max_size) {
  setName(std::string(name).c_str());
  m_typeSize = max_size;  // the typed support's estimate: the readers' first allocation
  m_isGetKeyDefined = false;
}

bool RawType::serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) {
  const auto& cdr = static_cast<RawSample*>(data)->cdr;
  if (cdr.size() < 4 || cdr.size() > payload->max_size) return false;
  std::memcpy(payload->data, cdr.data(), cdr.size());
  payload->length = static_cast<std::uint32_t>(cdr.size());
  payload->encapsulation = cdr[1] == 0 ? CDR_BE : CDR_LE;
  return true;
}

bool RawType::deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) {
  static_cast<RawSample*>(data)->cdr.assign(payload->data, payload->data + payload->length);
  return true;
}

std::function<std::uint32_t()> RawType::getSerializedSizeProvider(void* data) {
  return [data] { return static_cast<std::uint32_t>(static_cast<RawSample*>(data)->cdr.size()); };
}

void* RawType::createData() { return new RawSample(); }
void RawType::deleteData(void* data) { delete static_cast<RawSample*>(data); }

RawReader::RawReader(Participant& p, const TopicSpec& spec, std::string_view type_name,
                     std::uint32_t max_size, Options o)
    : endpoint_(p, spec, fdds::TypeSupport(new RawType(type_name, max_size)), o.qos,
                std::move(o.on_event)) {}

void WriterListener::on_publication_matched(fdds::DataWriter*,
                                            const fdds::PublicationMatchedStatus& s) {
  counters_->matched = non_negative(s.current_count);
}

void WriterListener::on_offered_deadline_missed(fdds::DataWriter*,
                                                const fdds::OfferedDeadlineMissedStatus& s) {
  counters_->deadline_misses += s.total_count_change;
}

void WriterListener::on_liveliness_lost(fdds::DataWriter*, const fdds::LivelinessLostStatus& s) {
  if (s.total_count_change > 0) {
    counters_->liveliness_changes += static_cast<std::uint64_t>(s.total_count_change);
  }
}

}  // namespace taut::dds
