#pragma once
// A host stall monitor, like cyclictest: a thread that sleeps 2 ms at a time and records every
// wake-up later than the threshold. When a stall it saw overlaps a deadline miss, the host
// (hypervisor, kernel) held every process at once, not the component; run summaries tell the
// two apart.

#include <pthread.h>
#include <sched.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>
#include <vector>

namespace taut::cli {

struct HostStall {
  double start_wall_s = 0;  // Unix seconds when the late sleep was due
  double duration_s = 0;    // how much later than due the thread woke
};

class StallMonitor {
 public:
  explicit StallMonitor(double threshold_s = 0.02) : threshold_s_(threshold_s) {}
  ~StallMonitor() { stop(); }
  StallMonitor(const StallMonitor&) = delete;
  StallMonitor& operator=(const StallMonitor&) = delete;

  // rt_priority 1-99: the thread runs SCHED_FIFO (as cyclictest does), above the processes it
  // watches, so a stall it sees is the host's and not its own wait for a core. false if that
  // was refused (it runs at normal priority then).
  bool start(int rt_priority = 0) {
    running_ = true;
    thread_ = std::thread([this] { run(); });
    if (rt_priority <= 0) return true;
    sched_param sp{};
    sp.sched_priority = rt_priority;
    return ::pthread_setschedparam(thread_.native_handle(), SCHED_FIFO, &sp) == 0;
  }
  void stop() {
    running_ = false;
    if (thread_.joinable()) thread_.join();
  }
  std::vector<HostStall> stalls() const {
    std::lock_guard lock(mutex_);
    return stalls_;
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
  std::thread thread_;
  mutable std::mutex mutex_;
  std::vector<HostStall> stalls_;
};

}  // namespace taut::cli
