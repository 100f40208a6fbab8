#pragma once
// Runs child processes and keeps them running (MOOS-IvP's pAntler, ROS 2 launch's respawn):
// every child's stdout and stderr are read line by line, prefixed with its name and copied
// to one output and to the child's own log file; a child that exits is restarted per its
// policy with exponential backoff and counted; stop() sends SIGINT to every child, then
// SIGKILL to any still running after the grace period. Pure POSIX, no DDS.
//
// Children run in their own process groups (a terminal's Ctrl-C reaches only us; we forward
// it) and get SIGTERM if we die (PR_SET_PDEATHSIG), so no child outlives a killed launcher.

#include <sys/types.h>

#include <chrono>
#include <cstdio>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace taut::launch {

enum class RestartPolicy { kNever, kOnFailure, kAlways };
RestartPolicy parse_restart_policy(const std::string& text);  // throws std::invalid_argument
const char* to_string(RestartPolicy p);

struct Backoff {
  double initial_s = 0.5;        // delay before the first restart
  double max_s = 8.0;            // the delay doubles per consecutive restart up to this
  double stable_after_s = 30.0;  // a child that ran this long starts again from initial_s
  int max_restarts = 5;          // restarts per child before giving up (-1: unlimited)
};

struct ChildSpec {
  std::string name;               // unique; the prefix of its output lines
  std::vector<std::string> argv;  // argv[0]: the program, a path or a name on PATH
  std::vector<std::string> env;   // extra KEY=VALUE entries over our environment
  RestartPolicy restart = RestartPolicy::kOnFailure;
  std::string log_file;  // the child's output is also appended here (empty: not)
  int nice = 0;          // scheduling niceness of the child (negative needs root or
                         // CAP_SYS_NICE; refused, the child runs at ours and says so)
  int rt_priority = 0;   // 1-99: SCHED_FIFO at this priority, every thread (needs
                         // root or CAP_SYS_NICE; refused, it runs as above and says so)
};

struct ChildStatus {
  std::string name;
  pid_t pid = 0;       // 0 while not running
  int starts = 0;      // times started (first start included)
  int restarts = 0;    // starts after the first
  int last_exit = -1;  // last exit status (128 + signal for a signal), -1 before any
  bool running = false;
  bool gave_up = false;  // exited and will not be restarted
};

class Supervisor {
 public:
  struct Options {
    std::FILE* output = stdout;  // prefixed lines go here (nullptr: only to log files)
    Backoff backoff;
    // Called from the supervisor thread on every start, exit and restart decision.
    std::function<void(const std::string& child, const std::string& event)> on_event;
  };

  explicit Supervisor(Options options);
  ~Supervisor();  // stop()s
  Supervisor(const Supervisor&) = delete;
  Supervisor& operator=(const Supervisor&) = delete;

  // Resolves argv[0] (throws std::runtime_error naming a missing program) and adds the child.
  void add(ChildSpec spec);
  // Starts every child and the thread that reads their output and restarts them.
  void start();
  // SIGINT to every child, SIGKILL after `grace`; returns when all have exited. Idempotent.
  void stop(std::chrono::milliseconds grace = std::chrono::milliseconds(1500));

  std::vector<ChildStatus> status() const;
  ChildStatus status(const std::string& name) const;
  // True once every child has exited for good (none running, none waiting to restart).
  bool all_done() const;

 private:
  struct Child;
  void run();
  void spawn(Child& c);
  void pump(Child& c);
  void reap(Child& c, int wait_status);
  void emit(const Child& c, const std::string& line);
  void event(const Child& c, const std::string& what);

  Options options_;
  mutable std::mutex mutex_;
  std::vector<std::unique_ptr<Child>> children_;
  std::thread thread_;
  bool started_ = false;
  bool stopping_ = false;
  bool stopped_ = false;
  int wake_pipe_[2] = {-1, -1};
  std::mutex output_mutex_;
};

// argv[0] as given if it has a '/', else the first match in `dirs`, then on PATH; empty if none.
std::string find_program(const std::string& name, const std::vector<std::string>& dirs);

}  // namespace taut::launch
