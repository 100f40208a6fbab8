#pragma once
// Test support: child processes (spawn, signal, wait with a timeout) and condition waits.
#include <chrono>
#include <functional>
#include <string>
#include <vector>

namespace taut::test {

// Where the build put the binaries (build/bin).
std::string bin(const std::string& name);
// A DDS domain id private to this test process (and `offset`), in [40, 230) but not 80-89
// (kept for scripts that name a domain). Tests run side by side (ctest -j), so each domain is
// held, for the life of the process, by an advisory lock on /tmp/taut-test-domain-N.lock:
// no two live test processes get the same one. Tests that judge a domain's traffic need this.
int private_domain(int offset = 0);

class Process {
 public:
  // Starts argv[0] with arguments; stdout and stderr go to files read by out()/err().
  explicit Process(std::vector<std::string> argv);
  ~Process();  // SIGKILLs a child still running
  Process(const Process&) = delete;
  Process& operator=(const Process&) = delete;

  int pid() const { return pid_; }
  void signal(int sig);
  // Waits for exit up to `timeout_s`; returns the exit code, 128+signal, or -1 on timeout.
  int wait(double timeout_s);
  bool running();
  std::string out() const;
  std::string err() const;

 private:
  int pid_ = -1;
  int status_ = -1;
  bool reaped_ = false;
  std::string out_path_, err_path_;
};

// A whole file as text ("" if it cannot be read).
std::string slurp(const std::string& path);

// Polls `pred` every 5 ms until it holds or `timeout_s` passes; returns whether it held.
bool wait_until(const std::function<bool()>& pred, double timeout_s);

// Seconds since `t0`.
double since(std::chrono::steady_clock::time_point t0);

// Runs a command to completion (timeout 60 s); returns exit code, stdout and stderr.
struct RunResult {
  int code;
  std::string out, err;
};
RunResult run(std::vector<std::string> argv, double timeout_s = 60.0);

// Fast DDS files in /dev/shm (shared-memory transport and data-sharing segments).
std::vector<std::string> shm_files();
// Removes the Fast DDS files in /dev/shm that are not in `keep` and that no live process
// holds (after a test SIGKILLed the only process that could have made them; a file held is a
// test's running beside this one).
void remove_shm_files_except(const std::vector<std::string>& keep);
// The shared-memory files that a live process has open or mapped (from /proc). Not the lock
// files launch::clean_fastdds_shm tests: this judges the launcher's cleanup, so it is written
// apart from it.
std::vector<std::string> shm_files_in_use();
// The shared-memory files new since `before` that no live process holds: left behind. A file
// held by a process (of a test running beside this one) is not left; one whose process is on
// its way out goes within `settle_s`, so the answer is what stays that long.
std::vector<std::string> left_shm_files(const std::vector<std::string>& before,
                                        double settle_s = 2.0);

}  // namespace taut::test
