#pragma once
// A host stall monitor, like cyclictest --smp: one thread per CPU, pinned to it, sleeps 2 ms at a
// time and records every wake-up later than the threshold. A CPU held by the kernel or the
// hypervisor (interrupts, softirqs, a descheduled vCPU) holds whatever runs there; a single
// unpinned thread on the other CPU would not see it. When a stall overlaps a deadline miss, the
// host held the component, not the other way round; run summaries tell the two apart.

#include <pthread.h>
#include <sched.h>

#include <atomic>
#include <chrono>
#include <algorithm>
#include <mutex>
#include <thread>
#include <vector>

namespace taut::cli {

struct HostStall {
  double start_wall_s = 0;  // Unix seconds when the late sleep was due
  double duration_s = 0;    // how much later than due the thread woke
};

// In time order, overlapping stalls (the whole host held, seen by every CPU's thread) merged
// into one that spans them.
inline std::vector<HostStall> merge_stalls(std::vector<HostStall> all) {
  std::sort(all.begin(), all.end(),
            [](const HostStall& a, const HostStall& b) { return a.start_wall_s < b.start_wall_s; });
  std::vector<HostStall> merged;
  for (const auto& s : all) {
    if (!merged.empty() && s.start_wall_s <= merged.back().start_wall_s + merged.back().duration_s) {
      auto& m = merged.back();
      m.duration_s = std::max(m.duration_s, s.start_wall_s + s.duration_s - m.start_wall_s);
    } else {
      merged.push_back(s);
    }
  }
  return merged;
}

class StallMonitor {
 public:
  explicit StallMonitor(double threshold_s = 0.02) : threshold_s_(threshold_s) {}
  ~StallMonitor() { stop(); }
  StallMonitor(const StallMonitor&) = delete;
  StallMonitor& operator=(const StallMonitor&) = delete;

  // rt_priority 1-99: the threads run SCHED_FIFO (as cyclictest does), above the processes they
  // watch, so a stall they see is the host's and not their own wait for a core. false if that
  // was refused (they run at normal priority then).
  bool start(int rt_priority = 0) {
    running_ = true;
    std::vector<int> cpus;  // -1: one thread, unpinned, where the affinity is unknown
    cpu_set_t allowed;
    CPU_ZERO(&allowed);
    if (::sched_getaffinity(0, sizeof allowed, &allowed) == 0) {
      for (int cpu = 0; cpu < CPU_SETSIZE; ++cpu) {
        if (CPU_ISSET(cpu, &allowed)) cpus.push_back(cpu);
      }
    }
    if (cpus.empty()) cpus.push_back(-1);
    bool fifo = true;
    for (const int cpu : cpus) {
      threads_.emplace_back([this] { run(); });
      const auto handle = threads_.back().native_handle();
      if (cpu >= 0) {
        cpu_set_t one;
        CPU_ZERO(&one);
        CPU_SET(cpu, &one);
        ::pthread_setaffinity_np(handle, sizeof one, &one);
      }
      if (rt_priority > 0) {
        sched_param sp{};
        sp.sched_priority = rt_priority;
        fifo = ::pthread_setschedparam(handle, SCHED_FIFO, &sp) == 0 && fifo;
      }
    }
    return fifo;
  }
  void stop() {
    running_ = false;
    for (auto& t : threads_) {
      if (t.joinable()) t.join();
    }
    threads_.clear();
  }
  std::size_t threads() const { return threads_.size(); }
  // Stalls of any CPU in time order, merged (see merge_stalls).
  std::vector<HostStall> stalls() const {
    std::lock_guard lock(mutex_);
    return merge_stalls(stalls_);
  }

 private:
  void run() {
    using namespace std::chrono;
    constexpr auto period = milliseconds(2);
    auto due = steady_clock::now() + period;
    while (running_) {
      std::this_thread::sleep_until(due);
      const auto now = steady_clock::now();
      const double late = duration<double>(now - due).count();
      if (late > threshold_s_) {
        const double wall = duration<double>(system_clock::now().time_since_epoch()).count();
        std::lock_guard lock(mutex_);
        stalls_.push_back({wall - late, late});
      }
      due = now + period;
    }
  }

  double threshold_s_;
  std::atomic<bool> running_{false};
  std::vector<std::thread> threads_;
  mutable std::mutex mutex_;
  std::vector<HostStall> stalls_;
};

}  // namespace taut::cli
