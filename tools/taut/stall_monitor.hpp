#pragma once
// A host stall monitor, like cyclictest --smp: one thread per CPU, pinned to it, sleeps 2 ms at a
// time and records every wake-up later than a threshold. A CPU held by the kernel or the
// hypervisor (interrupts, softirqs, a descheduled vCPU) holds whatever runs there; a single
// unpinned thread on the other CPU would not see it.
//
// Two thresholds. Stalls (20 ms) are what a person reads in a summary. Holdoffs (1 ms) are what
// a deadline miss is weighed against: on a shared VM the host takes the CPUs in slices of a few
// milliseconds (measured here, with nothing else running: 1-1.5 % of each CPU, wake-ups late by
// over 2 ms about 1.5 times a second, the worst 34 ms), and several slices within one period can
// cost a writer its deadline without any single one reaching 20 ms. See HostTime.

#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace taut::cli {

struct HostStall {
  double start_wall_s = 0;  // Unix seconds when the late sleep was due
  double duration_s = 0;    // how much later than due the thread woke
  int cpus = 1;             // how many CPUs' threads saw it (after merge_stalls)
  int cpu = -1;             // holdoffs: the CPU whose thread saw it (-1: the unpinned fallback)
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
      m.cpus += s.cpus;
    } else {
      merged.push_back(s);
    }
  }
  return merged;
}

class StallMonitor {
 public:
  explicit StallMonitor(double threshold_s = 0.02, double holdoff_threshold_s = 0.001)
      : threshold_s_(threshold_s), holdoff_threshold_s_(std::min(holdoff_threshold_s, threshold_s)) {}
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
    return pinned_ > 0 ? std::to_string(pinned_) + " CPUs pinned, SCHED_FIFO " + std::to_string(priority_)
                 : "1 thread, normal priority (SCHED_FIFO or pinning refused)";
  }
  // Stalls of any CPU in time order, merged (see merge_stalls).
  std::vector<HostStall> stalls() const {
    std::vector<HostStall> over;
    {
      std::lock_guard lock(mutex_);
      for (const auto& h : holdoffs_) {
        if (h.duration_s > threshold_s_) over.push_back(h);
      }
    }
    return merge_stalls(std::move(over));
  }
  // Every wake-up later than the holdoff threshold, per CPU (`cpu` set), in time order.
  std::vector<HostStall> holdoffs() const {
    std::vector<HostStall> all;
    {
      std::lock_guard lock(mutex_);  // held briefly: the watching threads take it too
      all = holdoffs_;
    }
    std::stable_sort(all.begin(), all.end(), [](const HostStall& a, const HostStall& b) {
      return a.start_wall_s < b.start_wall_s;
    });
    return all;
  }
  double holdoff_threshold_s() const { return holdoff_threshold_s_; }
  // The wake-up of CPU `cpu`'s thread due at `due_wall_s` (Unix seconds) came `late_s` late.
  void note_late_wake(double due_wall_s, double late_s, int cpu) {
    std::lock_guard lock(mutex_);
    if (late_s > holdoff_threshold_s_) holdoffs_.push_back({due_wall_s, late_s, 1, cpu});
  }
  // Forgets what ended before `wall_s` (what was already written into a recording).
  void discard_before(double wall_s) {
    std::lock_guard lock(mutex_);
    std::erase_if(holdoffs_, [&](const HostStall& s) { return s.start_wall_s + s.duration_s < wall_s; });
  }

 private:
  void run(int cpu) {
    using namespace std::chrono;
    while (!go_) std::this_thread::sleep_for(milliseconds(1));
    constexpr auto period = milliseconds(2);
    auto due = steady_clock::now() + period;
    while (running_) {
      std::this_thread::sleep_until(due);
      const auto now = steady_clock::now();
      const double late = duration<double>(now - due).count();
      if (late > holdoff_threshold_s_) {
        note_late_wake(duration<double>(system_clock::now().time_since_epoch()).count() - late, late, cpu);
      }
      due = now + period;
    }
  }

  double threshold_s_;
  double holdoff_threshold_s_;
  std::atomic<bool> running_{false};
  std::atomic<bool> go_{false};
  bool fifo_ = false;
  int priority_ = 0;
  std::size_t pinned_ = 0;
  std::vector<std::thread> threads_;
  mutable std::mutex mutex_;
  std::vector<HostStall> holdoffs_;  // stalls are those over threshold_s_
};

}  // namespace taut::cli
