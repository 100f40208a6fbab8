#pragma once
// Communication counters of one reader or writer, filled by DDS listener threads and the
// owner's thread, read by the Health reporter. No DDS types, so they can be read anywhere.

#include <atomic>
#include <cstdint>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

namespace taut::dds {

// A stretch between two writes or two receptions longer than the deadline (see health.idl).
struct LateGapRecord {
  double end_unix_s = 0;  // [s, Unix wall]
  double gap_s = 0;       // [s, wall]
};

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

  // The endpoint's deadline [s, wall]; 0 (the default) or less: none, no gap is late.
  void set_deadline(double wall_s) {
    std::lock_guard lock(mutex_);
    deadline_s_ = wall_s;
  }
  // A write or reception at `unix_s`: the gap since the previous one is late when it exceeds the
  // deadline less a millisecond, as Fast DDS's truncated timer counts it. Out-of-order times
  // (two writers) are not gaps.
  void note_event(double unix_s) {
    std::lock_guard lock(mutex_);
    if (last_event_s_ > 0 && deadline_s_ > 0 && unix_s - last_event_s_ > late_after(deadline_s_)) {
      ++late_gaps_;
      if (recent_.size() < kRecentLateGaps) recent_.push_back({unix_s, unix_s - last_event_s_});
    }
    if (unix_s > last_event_s_) last_event_s_ = unix_s;
  }
  double deadline_s() const {
    std::lock_guard lock(mutex_);
    return deadline_s_;
  }
  std::uint64_t late_gaps() const {
    std::lock_guard lock(mutex_);
    return late_gaps_;
  }
  // The late gaps since the previous call (at most kRecentLateGaps; late_gaps() counts them all).
  std::vector<LateGapRecord> take_recent_late_gaps() {
    std::lock_guard lock(mutex_);
    return std::exchange(recent_, {});
  }
  static constexpr std::size_t kRecentLateGaps = 8;
  // The gap beyond which Fast DDS 2.9's whole-millisecond deadline timer reports a miss.
  static constexpr double late_after(double deadline_s) { return deadline_s - 0.001; }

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
  double deadline_s_ = 0;
  double last_event_s_ = 0;
  std::uint64_t late_gaps_ = 0;
  std::vector<LateGapRecord> recent_;
};

}  // namespace taut::dds
