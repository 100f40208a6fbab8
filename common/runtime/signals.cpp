#include "common/runtime/signals.hpp"

#include <pthread.h>
#include <signal.h>

#include <atomic>
#include <cstdint>
#include <thread>

namespace taut::runtime {

namespace {
std::mutex g_mutex;
std::condition_variable g_cv;
std::atomic<bool> g_stop{false};
std::atomic<int> g_signal{0};
std::uint64_t g_generation = 0;  // guarded by g_mutex; bumped by notify()
std::once_flag g_once;
}  // namespace

void StopSignal::install() {
  std::call_once(g_once, [] {
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGINT);
    sigaddset(&set, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &set, nullptr);
    signal(SIGPIPE, SIG_IGN);
    std::thread([set] {
      while (true) {
        int sig = 0;
        if (sigwait(&set, &sig) == 0) {
          g_signal = sig;
          request();
        }
      }
    }).detach();
  });
}

bool StopSignal::requested() { return g_stop.load(); }
int StopSignal::signal_number() { return g_signal.load(); }

void StopSignal::request() {
  {
    std::lock_guard lock(g_mutex);
    g_stop = true;
  }
  g_cv.notify_all();
}

void StopSignal::notify() {
  {
    std::lock_guard lock(g_mutex);
    ++g_generation;
  }
  g_cv.notify_all();
}

void StopSignal::wait_until(std::chrono::system_clock::time_point deadline,
                            const std::function<bool()>& wake) {
  // `wake` runs without g_mutex held, so it may take the caller's own locks, and a caller
  // may call notify() while holding them. A notify() between the check and the wait bumps
  // the generation, so it is never lost.
  while (true) {
    std::uint64_t seen = 0;
    {
      std::lock_guard lock(g_mutex);
      seen = g_generation;
    }
    if (g_stop.load() || (wake && wake())) return;
    std::unique_lock lock(g_mutex);
    if (!g_cv.wait_until(lock, deadline, [&] { return g_stop.load() || g_generation != seen; })) {
      return;  // deadline
    }
  }
}

}  // namespace taut::runtime
