#include "common/dds/checked_type.hpp"
#include "common/dds/reader.hpp"
#include "common/dds/writer.hpp"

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
