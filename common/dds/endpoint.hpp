#pragma once
// Communication counters of one reader or writer, filled by DDS listener threads and the
// owner's thread, read by the Health reporter. No DDS types, so they can be read anywhere.

#include <atomic>
#include <cstdint>
#include <mutex>
#include <string>
#include <utility>

namespace taut::dds {

struct EndpointCounters {
  EndpointCounters(std::string topic_name, bool writer)
      : topic(std::move(topic_name)), is_writer(writer) {}

  const std::string topic;
  const bool is_writer;
  std::atomic<std::uint32_t> matched{0};
  std::atomic<std::uint32_t> alive_writers{0};       // readers only
  std::atomic<std::uint64_t> samples{0};             // written, or received and accepted
  std::atomic<std::uint64_t> deadline_misses{0};     // offered or requested
  std::atomic<std::uint64_t> liveliness_changes{0};  // readers: writers lost; writers: lost
  std::atomic<std::uint64_t> lost{0};                // readers only
  std::atomic<std::uint64_t> rejected{0};            // readers only: malformed or invalid
  std::atomic<double> last_sample_s{-1.0};           // sim time of the last sample, -1: none

  // The endpoint's deadline [s, wall]; 0: none. Set once, when the endpoint is made.
  std::atomic<double> deadline_s{0.0};
  // The longest time between two writes (writer) or two receptions (reader) [s, wall]: what a
  // deadline miss looks like from here. Out-of-order times (two writers) are not gaps.
  std::atomic<double> max_gap_s{0.0};
  // A write or reception at `unix_s` [s, Unix wall]; called by the owner's thread only.
  void note_event(double unix_s) {
    if (last_event_s_ > 0 && unix_s - last_event_s_ > max_gap_s) max_gap_s = unix_s - last_event_s_;
    if (unix_s > last_event_s_) last_event_s_ = unix_s;
  }

  void set_last_rejection(std::string why) {
    std::lock_guard lock(mutex_);
    last_rejection_ = std::move(why);
  }
  std::string last_rejection() const {
    std::lock_guard lock(mutex_);
    return last_rejection_;
  }

 private:
  mutable std::mutex mutex_;  // the rejection text only
  std::string last_rejection_;
  double last_event_s_ = 0;
};

}  // namespace taut::dds
