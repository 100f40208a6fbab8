#include "common/launch/supervisor.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sched.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <stdexcept>

extern char** environ;

#include "common/util/data_path.hpp"

namespace taut::launch {

using Clock = std::chrono::steady_clock;

RestartPolicy parse_restart_policy(const std::string& text) {
  if (text == "never") return RestartPolicy::kNever;
  if (text == "on-failure") return RestartPolicy::kOnFailure;
  if (text == "always") return RestartPolicy::kAlways;
  throw std::invalid_argument("restart policy '" + text +
                              "': expected one of never, on-failure, always");
}

const char* to_string(RestartPolicy p) {
  switch (p) {
    case RestartPolicy::kNever:
      return "never";
    case RestartPolicy::kOnFailure:
      return "on-failure";
    case RestartPolicy::kAlways:
      return "always";
  }
  return "?";
}

namespace {
bool executable(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(path.c_str(), X_OK) == 0;
}
}  // namespace

std::string find_program(const std::string& name, const std::vector<std::string>& dirs) {
  if (name.empty()) return {};
  if (name.find('/') != std::string::npos) return executable(name) ? name : std::string();
  for (const auto& d : dirs) {
    if (executable(d + "/" + name)) return d + "/" + name;
  }
  const char* path = std::getenv("PATH");
  std::string p = path ? path : "/usr/bin:/bin";
  std::size_t start = 0;
  while (start <= p.size()) {
    const std::size_t end = std::min(p.find(':', start), p.size());
    const std::string dir = p.substr(start, end - start);
    if (!dir.empty() && executable(dir + "/" + name)) return dir + "/" + name;
    start = end + 1;
  }
  return {};
}

struct Supervisor::Child {
  ChildSpec spec;
  std::string program;
  pid_t pid = 0;
  int fd = -1;
  std::string partial;
  int starts = 0;
  int restarts = 0;
  int last_exit = -1;
  bool gave_up = false;
  bool restart_pending = false;
  int consecutive = 0;
  Clock::time_point started_at{};
  Clock::time_point restart_at{};
  std::FILE* log = nullptr;
};

Supervisor::Supervisor(Options options) : options_(std::move(options)) {
  if (::pipe2(wake_pipe_, O_CLOEXEC | O_NONBLOCK) != 0) {
    throw std::runtime_error(std::string("supervisor: pipe: ") + std::strerror(errno));
  }
}

Supervisor::~Supervisor() {
  stop();
  for (auto& c : children_) {
    if (c->log) std::fclose(c->log);
  }
  ::close(wake_pipe_[0]);
  ::close(wake_pipe_[1]);
}

void Supervisor::add(ChildSpec spec) {
  if (spec.argv.empty()) throw std::runtime_error("child '" + spec.name + "': empty command");
  auto c = std::make_unique<Child>();
  c->program = find_program(spec.argv[0], {util::exe_dir()});
  if (c->program.empty()) {
    throw std::runtime_error("child '" + spec.name + "': program '" + spec.argv[0] +
                             "' not found (looked next to this program and on PATH)");
  }
  if (!spec.log_file.empty()) {
    c->log = std::fopen(spec.log_file.c_str(), "a");
    if (!c->log) {
      throw std::runtime_error("child '" + spec.name + "': cannot open log file " + spec.log_file +
                               ": " + std::strerror(errno));
    }
  }
  c->spec = std::move(spec);
  std::lock_guard lock(mutex_);
  if (started_) throw std::logic_error("Supervisor::add after start");
  for (const auto& o : children_) {
    if (o->spec.name == c->spec.name) {
      throw std::runtime_error("child name '" + c->spec.name + "' used twice");
    }
  }
  children_.push_back(std::move(c));
}

void Supervisor::start() {
  {
    std::lock_guard lock(mutex_);
    if (started_) return;
    started_ = true;
    for (auto& c : children_) spawn(*c);
  }
  thread_ = std::thread([this] { run(); });
}

namespace {

// The launcher's environment with the child's own entries in place of those of the same name.
std::vector<std::string> child_environment(const std::vector<std::string>& own) {
  std::vector<std::string> out;
  for (char** e = environ; *e; ++e) {
    const std::string entry = *e;
    const std::string key = entry.substr(0, entry.find('='));
    const bool overridden = std::any_of(
        own.begin(), own.end(), [&](const auto& x) { return x.substr(0, x.find('=')) == key; });
    if (!overridden) out.push_back(entry);
  }
  for (const auto& x : own) out.push_back(x);
  return out;
}

// The child's side of fork(): its own process group, dying with the launcher, default
// signals, stdin from /dev/null and stdout and stderr into `out_fd`, nothing else open, its
// niceness and priority, then exec. Only async-signal-safe calls.
[[noreturn]] void exec_child(const char* program, char* const* argv, char* const* envp, int out_fd,
                             pid_t parent, int nice, int rt_priority) {
  ::setpgid(0, 0);
  ::prctl(PR_SET_PDEATHSIG, SIGTERM);
  if (::getppid() != parent) ::_exit(127);
  sigset_t none;
  sigemptyset(&none);
  ::sigprocmask(SIG_SETMASK, &none, nullptr);
  ::signal(SIGPIPE, SIG_DFL);
  ::signal(SIGINT, SIG_DFL);
  ::signal(SIGTERM, SIG_DFL);
  const int devnull = ::open("/dev/null", O_RDONLY);
  if (devnull >= 0) ::dup2(devnull, 0);
  ::dup2(out_fd, 1);
  ::dup2(out_fd, 2);
  // Nothing else of ours crosses exec: not the launcher's DDS sockets (taut run's
  // recorder), which the child would otherwise hold open for its whole life.
  ::close_range(3, ~0U, 0);
  if (nice != 0 && ::setpriority(PRIO_PROCESS, 0, nice) != 0) {
    const char* msg =
        "-- could not set the configured niceness (needs root or CAP_SYS_NICE); running at the "
        "launcher's\n";
    (void)!::write(2, msg, std::strlen(msg));
  }
  if (rt_priority > 0) {
    // Its threads inherit the policy (and so would processes it forks: none do).
    sched_param sp{};
    sp.sched_priority = rt_priority;
    if (::sched_setscheduler(0, SCHED_FIFO, &sp) != 0) {
      const char* msg =
          "-- could not set the configured SCHED_FIFO priority (needs root or CAP_SYS_NICE); "
          "running without it\n";
      (void)!::write(2, msg, std::strlen(msg));
    }
  }
  ::execve(program, argv, envp);
  const char* msg = "exec failed\n";
  (void)!::write(2, msg, std::strlen(msg));
  ::_exit(127);
}

}  // namespace

void Supervisor::spawn(Child& c) {
  // Everything the child needs is built before fork(): after it, only async-signal-safe calls.
  std::vector<std::string> env_strings = child_environment(c.spec.env);
  std::vector<char*> envp;
  for (auto& s : env_strings) envp.push_back(s.data());
  envp.push_back(nullptr);
  std::vector<std::string> args = c.spec.argv;
  std::vector<char*> argv;
  for (auto& s : args) argv.push_back(s.data());
  argv.push_back(nullptr);

  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) {
    event(c, std::string("cannot start: pipe: ") + std::strerror(errno));
    c.gave_up = true;
    return;
  }
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    event(c, std::string("cannot start: fork: ") + std::strerror(errno));
    c.gave_up = true;
    return;
  }
  if (pid == 0)
    exec_child(c.program.c_str(), argv.data(), envp.data(), fds[1], parent, c.spec.nice,
               c.spec.rt_priority);
  ::setpgid(pid, pid);  // also here, so a signal to the group right after fork() finds it
  ::close(fds[1]);
  ::fcntl(fds[0], F_SETFL, O_NONBLOCK);
  c.fd = fds[0];
  c.pid = pid;
  ++c.starts;
  c.started_at = Clock::now();
  c.restart_pending = false;
  event(c, "started, pid " + std::to_string(pid));
}

void Supervisor::emit(const Child& c, const std::string& line) {
  std::lock_guard lock(output_mutex_);
  if (options_.output) {
    std::fprintf(options_.output, "[%s] %s\n", c.spec.name.c_str(), line.c_str());
    std::fflush(options_.output);
  }
  if (c.log) {
    std::fprintf(c.log, "%s\n", line.c_str());
    std::fflush(c.log);
  }
}

void Supervisor::event(const Child& c, const std::string& what) {
  emit(c, "-- " + what);
  if (options_.on_event) options_.on_event(c.spec.name, what);
}

void Supervisor::pump(Child& c) {
  char buf[65536];
  while (c.fd >= 0) {
    const ssize_t n = ::read(c.fd, buf, sizeof buf);
    if (n > 0) {
      c.partial.append(buf, static_cast<std::size_t>(n));
      std::size_t pos = 0;
      for (std::size_t nl; (nl = c.partial.find('\n', pos)) != std::string::npos; pos = nl + 1) {
        emit(c, c.partial.substr(pos, nl - pos));
      }
      c.partial.erase(0, pos);
      continue;
    }
    if (n < 0 && (errno == EAGAIN || errno == EINTR)) return;
    // EOF or error: the child (and anything that inherited the pipe) is gone.
    if (!c.partial.empty()) emit(c, c.partial);
    c.partial.clear();
    ::close(c.fd);
    c.fd = -1;
  }
}

void Supervisor::reap(Child& c, int wait_status) {
  pump(c);
  if (c.fd >= 0) {
    if (!c.partial.empty()) emit(c, c.partial);
    c.partial.clear();
    ::close(c.fd);
    c.fd = -1;
  }
  c.pid = 0;
  c.last_exit = WIFEXITED(wait_status)
                    ? WEXITSTATUS(wait_status)
                    : 128 + (WIFSIGNALED(wait_status) ? WTERMSIG(wait_status) : 0);
  const std::string how = WIFSIGNALED(wait_status)
                              ? std::string("killed by signal ") +
                                    std::to_string(WTERMSIG(wait_status)) + " (" +
                                    strsignal(WTERMSIG(wait_status)) + ")"
                              : "exited with status " + std::to_string(c.last_exit);
  if (stopping_) {
    event(c, how);
    return;
  }
  const bool failed = c.last_exit != 0;
  const bool again = c.spec.restart == RestartPolicy::kAlways ||
                     (c.spec.restart == RestartPolicy::kOnFailure && failed);
  if (!again) {
    c.gave_up = true;
    event(c, how + "; not restarted (restart: " + to_string(c.spec.restart) + ")");
    return;
  }
  const auto& b = options_.backoff;
  if (b.max_restarts >= 0 && c.restarts >= b.max_restarts) {
    c.gave_up = true;
    event(c, how + "; gave up after " + std::to_string(c.restarts) + " restarts");
    return;
  }
  const double ran_s = std::chrono::duration<double>(Clock::now() - c.started_at).count();
  if (ran_s >= b.stable_after_s) c.consecutive = 0;
  const double delay = std::min(b.max_s, b.initial_s * std::pow(2.0, c.consecutive));
  ++c.consecutive;
  ++c.restarts;
  c.restart_pending = true;
  c.restart_at = Clock::now() +
                 std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(delay));
  char text[64];
  std::snprintf(text, sizeof text, "%.2f", delay);
  event(c, how + "; restart " + std::to_string(c.restarts) + " in " + text + " s");
}

void Supervisor::run() {
  while (true) {
    std::vector<pollfd> pfds;
    pfds.push_back({wake_pipe_[0], POLLIN, 0});
    int timeout_ms = 100;
    {
      std::lock_guard lock(mutex_);
      const auto now = Clock::now();
      for (auto& c : children_) {
        if (c->fd >= 0) pfds.push_back({c->fd, POLLIN, 0});
        if (c->restart_pending) {
          const auto ms =
              std::chrono::duration_cast<std::chrono::milliseconds>(c->restart_at - now);
          timeout_ms = std::clamp(static_cast<int>(ms.count()), 0, timeout_ms);
        }
      }
    }
    ::poll(pfds.data(), pfds.size(), timeout_ms);
    char drain[64];
    while (::read(wake_pipe_[0], drain, sizeof drain) > 0) {
    }
    std::lock_guard lock(mutex_);
    for (auto& c : children_) {
      if (c->fd >= 0) pump(*c);
      if (c->pid > 0) {
        int st = 0;
        if (::waitpid(c->pid, &st, WNOHANG) == c->pid) reap(*c, st);
      }
      if (c->restart_pending && !stopping_ && Clock::now() >= c->restart_at) spawn(*c);
    }
    if (stopping_) {
      const bool any = std::any_of(children_.begin(), children_.end(),
                                   [](const auto& c) { return c->pid > 0 || c->fd >= 0; });
      if (!any) return;
    }
  }
}

void Supervisor::stop(std::chrono::milliseconds grace) {
  {
    std::lock_guard lock(mutex_);
    if (stopped_) return;
    stopped_ = true;
    stopping_ = true;
    for (auto& c : children_) {
      c->restart_pending = false;
      if (c->pid > 0) ::kill(-c->pid, SIGINT);
    }
  }
  if (!thread_.joinable()) return;
  (void)!::write(wake_pipe_[1], "x", 1);
  const auto deadline = Clock::now() + grace;
  while (Clock::now() < deadline) {
    {
      std::lock_guard lock(mutex_);
      if (std::none_of(children_.begin(), children_.end(),
                       [](const auto& c) { return c->pid > 0; })) {
        break;
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  {
    std::lock_guard lock(mutex_);
    for (auto& c : children_) {
      if (c->pid > 0) {
        event(*c, "still running after " + std::to_string(grace.count()) + " ms: SIGKILL");
        ::kill(-c->pid, SIGKILL);
      }
    }
  }
  (void)!::write(wake_pipe_[1], "x", 1);
  thread_.join();
}

std::vector<ChildStatus> Supervisor::status() const {
  std::lock_guard lock(mutex_);
  std::vector<ChildStatus> out;
  for (const auto& c : children_) {
    out.push_back(
        {c->spec.name, c->pid, c->starts, c->restarts, c->last_exit, c->pid > 0, c->gave_up});
  }
  return out;
}

ChildStatus Supervisor::status(const std::string& name) const {
  for (auto& s : status()) {
    if (s.name == name) return s;
  }
  throw std::out_of_range("no child named '" + name + "'");
}

bool Supervisor::all_done() const {
  std::lock_guard lock(mutex_);
  return std::none_of(children_.begin(), children_.end(),
                      [](const auto& c) { return c->pid > 0 || c->restart_pending; });
}

}  // namespace taut::launch
