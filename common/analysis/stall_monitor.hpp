#pragma once
// A host stall monitor, like cyclictest --smp: one thread per CPU, pinned to it, sleeps 5 ms at
// a time and notes how late each wake-up was. Each wake-up costs this VM about 0.1 ms of CPU:
// 2 ms sleeps cost the two threads 2 % of a core, 5 ms about 1 %. A stall longer than the
// period is always seen, up to one period short. A CPU held by the kernel or the hypervisor
// (interrupts, softirqs, a descheduled vCPU) holds whatever runs there; a single unpinned
// thread on the other CPU would not see it. What it reports is a diagnostic beside the raw
// deadline misses, never subtracted from them: per CPU a histogram of late wake-ups (as
// cyclictest prints), and every stall over 20 ms with its time.

#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "common/util/text.hpp"

namespace taut::analysis {

inline constexpr double kStallMonitorPeriodS = 0.005;  // [s] each monitor thread's sleep

struct HostStall {
  double start_wall_s = 0;  // Unix seconds when the late sleep was due
  double duration_s = 0;    // how much later than due the thread woke
  int cpus = 1;             // how many CPUs' threads saw it (after merge_stalls)
  int cpu = -1;             // the CPU whose thread saw it (-1: the unpinned fallback)
};

// In time order, overlapping stalls (the whole host held, seen by every CPU's thread) merged
// into one that spans them.
inline std::vector<HostStall> merge_stalls(std::vector<HostStall> all) {
  std::sort(all.begin(), all.end(),
            [](const HostStall& a, const HostStall& b) { return a.start_wall_s < b.start_wall_s; });
  std::vector<HostStall> merged;
  for (const auto& s : all) {
    if (!merged.empty() &&
        s.start_wall_s <= merged.back().start_wall_s + merged.back().duration_s) {
      auto& m = merged.back();
      m.duration_s = std::max(m.duration_s, s.start_wall_s + s.duration_s - m.start_wall_s);
      m.cpus += s.cpus;
    } else {
      merged.push_back(s);
    }
  }
  return merged;
}

// Late wake-ups of one CPU's thread, by how late [ms]: (1, 2], (2, 5], (5, 10], (10, 20],
// (20, 50], over 50.
struct WakeupHistogram {
  static constexpr std::array<double, 5> kUpperMs{2, 5, 10, 20, 50};
  int cpu = -1;               // -1: the unpinned fallback thread
  std::uint64_t wakeups = 0;  // all of them, on time or not
  std::array<std::uint64_t, 6> late{};
  double worst_s = 0;
  void add(double late_s) {
    ++wakeups;
    worst_s = std::max(worst_s, late_s);
    if (late_s <= 0.001) return;
    std::size_t i = 0;
    while (i < kUpperMs.size() && late_s * 1e3 > kUpperMs[i]) ++i;
    ++late[i];
  }
};

// The recording's text of what the monitor saw (recording meta "host_stalls" and
// "host_wakeups"): stalls as "start,duration,cpus;..." and histograms as
// "cpu:wakeups:l0,l1,l2,l3,l4,l5:worst;...". Parsing skips what it cannot read.
inline std::string stalls_text(const std::vector<HostStall>& stalls) {
  std::string out;
  for (const auto& h : stalls) {
    char b[64];
    std::snprintf(b, sizeof b, "%s%.6f,%.6f,%d", out.empty() ? "" : ";", h.start_wall_s,
                  h.duration_s, h.cpus);
    out += b;
  }
  return out;
}
inline std::vector<HostStall> parse_stalls(const std::string& text) {
  std::vector<HostStall> out;
  for (const auto& item : util::split(text, ';')) {
    const auto f = util::split(item, ',');
    if (f.size() != 3) continue;
    try {
      out.push_back({std::stod(f[0]), std::stod(f[1]), std::stoi(f[2])});
    } catch (const std::exception&) {
    }
  }
  return out;
}
inline std::string histograms_text(const std::vector<WakeupHistogram>& hs) {
  std::string out;
  for (const auto& h : hs) {
    if (!out.empty()) out += ";";
    out += std::to_string(h.cpu) + ":" + std::to_string(h.wakeups) + ":";
    for (std::size_t i = 0; i < h.late.size(); ++i)
      out += (i ? "," : "") + std::to_string(h.late[i]);
    char b[32];
    std::snprintf(b, sizeof b, ":%.6f", h.worst_s);
    out += b;
  }
  return out;
}
inline std::vector<WakeupHistogram> parse_histograms(const std::string& text) {
  std::vector<WakeupHistogram> out;
  for (const auto& item : util::split(text, ';')) {
    const auto f = util::split(item, ':');
    if (f.size() != 4) continue;
    const auto late = util::split(f[2], ',');
    WakeupHistogram h;
    if (late.size() != h.late.size()) continue;
    try {
      h.cpu = std::stoi(f[0]);
      h.wakeups = std::stoull(f[1]);
      for (std::size_t i = 0; i < late.size(); ++i) h.late[i] = std::stoull(late[i]);
      h.worst_s = std::stod(f[3]);
    } catch (const std::exception&) {
      continue;
    }
    out.push_back(h);
  }
  return out;
}

class StallMonitor {
 public:
  explicit StallMonitor(double threshold_s = 0.02) : threshold_s_(threshold_s) {}
  ~StallMonitor() { stop(); }
  StallMonitor(const StallMonitor&) = delete;
  StallMonitor& operator=(const StallMonitor&) = delete;

  // rt_priority 1-99: one thread per allowed CPU, pinned, SCHED_FIFO (as cyclictest does) above
  // the processes they watch, so a stall they see is the host's and not their own wait for a
  // core. Where pinning or SCHED_FIFO is refused, a pinned thread at normal priority would wait
  // behind the components on its CPU and call that a stall: it then falls back to one unpinned
  // thread at normal priority and returns false (fifo() tells which).
  bool start(int rt_priority) {
    stop();
    std::vector<int> cpus;
    cpu_set_t allowed;
    CPU_ZERO(&allowed);
    if (rt_priority > 0 && ::sched_getaffinity(0, sizeof allowed, &allowed) == 0) {
      for (int cpu = 0; cpu < CPU_SETSIZE; ++cpu) {
        if (CPU_ISSET(cpu, &allowed)) cpus.push_back(cpu);
      }
    }
    fifo_ = !cpus.empty();
    priority_ = rt_priority;
    running_ = true;
    for (const int cpu : cpus) {
      threads_.emplace_back([this, cpu] { run(cpu); });
      const auto handle = threads_.back().native_handle();
      cpu_set_t one;
      CPU_ZERO(&one);
      CPU_SET(cpu, &one);
      sched_param sp{};
      sp.sched_priority = rt_priority;
      if (::pthread_setaffinity_np(handle, sizeof one, &one) != 0 ||
          ::pthread_setschedparam(handle, SCHED_FIFO, &sp) != 0) {
        fifo_ = false;
        break;
      }
    }
    if (!fifo_) {
      stop();
      running_ = true;
      threads_.emplace_back([this] { run(-1); });
    }
    pinned_ = fifo_ ? threads_.size() : 0;
    go_ = true;  // the threads start measuring only now, pinned and at their priority
    return fifo_;
  }
  void stop() {
    running_ = false;
    go_ = true;
    for (auto& t : threads_) {
      if (t.joinable()) t.join();
    }
    threads_.clear();
    go_ = false;
  }
  std::size_t threads() const { return threads_.size(); }
  bool fifo() const { return fifo_; }
  // CPUs watched by a pinned SCHED_FIFO thread each, by the last start() (0 after the fallback);
  // still known after stop().
  std::size_t cpus_pinned() const { return pinned_; }
  // How it ran, for people: "2 CPUs pinned, SCHED_FIFO 31" or the fallback.
  std::string describe() const {
    const std::string sleeps =
        ", " + std::to_string(static_cast<int>(kStallMonitorPeriodS * 1e3 + 0.5)) + " ms sleeps";
    return (pinned_ > 0
                ? std::to_string(pinned_) + " CPUs pinned, SCHED_FIFO " + std::to_string(priority_)
                : "1 thread, normal priority (SCHED_FIFO or pinning refused)") +
           sleeps;
  }
  // Stalls of any CPU since the last reset, in time order, merged (see merge_stalls).
  std::vector<HostStall> stalls() const {
    std::lock_guard lock(mutex_);
    return merge_stalls(stalls_);
  }
  // Per CPU, its late wake-ups since the last reset, by CPU.
  std::vector<WakeupHistogram> histograms() const {
    std::lock_guard lock(mutex_);
    std::vector<WakeupHistogram> out;
    for (const auto& [cpu, h] : histograms_) out.push_back(h);
    return out;
  }
  // Starts counting afresh (a soak's next leg).
  void reset() {
    std::lock_guard lock(mutex_);
    stalls_.clear();
    histograms_.clear();
  }
  // The wake-up of CPU `cpu`'s thread due at `due_wall_s` (Unix seconds) came `late_s` late.
  void note_wake(double due_wall_s, double late_s, int cpu) {
    std::lock_guard lock(mutex_);  // held briefly: readers take it too
    auto& h = histograms_[cpu];
    h.cpu = cpu;
    h.add(late_s);
    if (late_s > threshold_s_) stalls_.push_back({due_wall_s, late_s, 1, cpu});
  }

 private:
  void run(int cpu) {
    using namespace std::chrono;
    while (!go_) std::this_thread::sleep_for(milliseconds(1));
    constexpr auto period = duration_cast<nanoseconds>(duration<double>(kStallMonitorPeriodS));
    auto due = steady_clock::now() + period;
    while (running_) {
      std::this_thread::sleep_until(due);
      const auto now = steady_clock::now();
      const double late = duration<double>(now - due).count();
      note_wake(duration<double>(system_clock::now().time_since_epoch()).count() - late, late, cpu);
      due = now + period;
    }
  }

  double threshold_s_;
  std::atomic<bool> running_{false};
  std::atomic<bool> go_{false};
  bool fifo_ = false;
  int priority_ = 0;
  std::size_t pinned_ = 0;
  std::vector<std::thread> threads_;
  mutable std::mutex mutex_;
  std::vector<HostStall> stalls_;
  std::map<int, WakeupHistogram> histograms_;
};

}  // namespace taut::analysis
