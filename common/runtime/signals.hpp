#pragma once
// SIGINT and SIGTERM as a stop request. install() blocks both signals in the calling thread
// (call it first in main, before any DDS thread exists, so every thread inherits the mask)
// and starts a thread that waits for them; waiters are woken at once.

#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>

namespace taut::runtime {

class StopSignal {
 public:
  static void install();
  static bool requested();
  static void request();  // as if a signal came (tests, fatal errors)
  // The signal that stopped us, or 0.
  static int signal_number();
  // Waits until `deadline`, a stop request, or `wake` returning true (checked on notify()).
  static void wait_until(std::chrono::system_clock::time_point deadline,
                         const std::function<bool()>& wake);
  static void notify();  // wake waiters to re-check `wake`
};

}  // namespace taut::runtime
