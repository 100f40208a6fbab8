#pragma once
// What a component's logic reports about itself, shown in Health: a mode ("SAFE_HOLD"),
// a degraded flag, errors, named event counters and named latencies. Pure (no DDS), so the same
// logic runs inside a DDS component (runtime::Context is a Status) and inside `taut sim`.

#include <atomic>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "common/status/counters.hpp"
#include "common/util/stats.hpp"

namespace taut::runtime {

// Warnings a component's logic gives once (a config it runs with but doubts): to stderr by
// default; a batch of simulations collects them instead. Thread-safe.
void warn(const std::string& message);
void set_warning_sink(std::function<void(const std::string&)> sink);  // nullptr: stderr

class Status {
 public:
  void set_mode(std::string mode);
  // A mode from a component's own enum of modes, named by the mode_name() beside the enum.
  // What is not a mode (a late map, a current too strong for the course) is a note.
  template <class E>
  requires std::is_enum_v<E>
  void set_mode(E mode) { set_mode(std::string(mode_name(mode))); }
  void set_degraded(bool degraded) { degraded_ = degraded; }
  void report_error(std::string message);
  // A setting the component runs with by design that a reader could take for a fault (Health
  // notes, not the mode): set under a key, replaced by the next text, removed by an empty one.
  void set_note(const std::string& key, std::string text);
  std::vector<std::string> notes() const;  // in the order the keys were first set
  // An event count (created on first use, kept in order).
  void set_counter(Counter counter, std::uint64_t value);

  std::string mode() const;
  bool degraded() const { return degraded_; }
  std::uint64_t errors() const { return errors_; }
  std::string last_error() const;
  std::vector<std::pair<std::string, std::uint64_t>> counters() const;
  std::uint64_t counter(Counter counter) const;  // 0 if never set

  // A latency of what the component publishes, e.g. "reaction" or "hop": compute and
  // transport, which Health reports in wall time. Given in sim time, as every time here.
  void add_latency(const std::string& name, double sim_s) { add(name, sim_s, false); }
  // An age of the data behind what it publishes, e.g. "nav_age": how stale it is against the
  // vehicle's motion, which Health reports in sim time (the fail-safe's limits are sim time).
  void add_age(const std::string& name, double sim_s) { add(name, sim_s, true); }
  struct LatencyStats {
    std::string name;
    bool age = false;             // true: an age (sim time); false: a latency (wall in Health)
    std::uint64_t count = 0;      // since start
    double p50_s = 0, p99_s = 0;  // [s, sim time] over the window (the last 1000)
    double max_s = 0;             // [s, sim time] since start
  };
  std::vector<LatencyStats> latencies() const;

 private:
  std::atomic<bool> degraded_{false};
  std::atomic<std::uint64_t> errors_{0};
  mutable std::mutex mutex_;
  std::string mode_;
  std::string last_error_;
  std::vector<std::pair<std::string, std::uint64_t>> counters_;
  std::vector<std::pair<std::string, std::string>> notes_;  // key, text
  void add(const std::string& name, double sim_s, bool age);
  struct Series {
    std::string name;
    bool age;
    util::Window window;
  };
  std::vector<Series> latencies_;
};

}  // namespace taut::runtime
