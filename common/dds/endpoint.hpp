#pragma once
// Communication counters of one reader or writer, filled by DDS listener threads and read
// by the Health reporter. Plain atomics, no DDS types, so they can be read anywhere.

#include <atomic>
#include <cstdint>
#include <mutex>
#include <string>

namespace taut::dds {

struct EndpointCounters {
  EndpointCounters(std::string topic_name, bool writer)
      : topic(std::move(topic_name)), is_writer(writer) {}

  const std::string topic;
  const bool is_writer;
  std::atomic<std::uint32_t> matched{0};
  std::atomic<std::uint32_t> alive_writers{0};         // readers only
  std::atomic<std::uint64_t> samples{0};               // written, or received and accepted
  std::atomic<std::uint64_t> deadline_misses{0};       // offered or requested
  std::atomic<std::uint64_t> liveliness_changes{0};    // readers: writers lost; writers: lost
  std::atomic<std::uint64_t> lost{0};                  // readers only
  std::atomic<std::uint64_t> rejected{0};              // readers only: malformed or invalid
  std::atomic<double> last_sample_s{-1.0};             // sim time of the last sample, -1: none

  void set_last_rejection(std::string why) {
    std::lock_guard lock(mutex_);
    last_rejection_ = std::move(why);
  }
  std::string last_rejection() const {
    std::lock_guard lock(mutex_);
    return last_rejection_;
  }

 private:
  mutable std::mutex mutex_;
  std::string last_rejection_;
};

}  // namespace taut::dds
