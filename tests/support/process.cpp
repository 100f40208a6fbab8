#include "tests/support/process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace taut::test {

std::string bin(const std::string& name) { return std::string(TAUT_BIN_DIR) + "/" + name; }

int private_domain(int offset) {
  static std::mutex m;
  static std::map<int, int> held;  // offset -> domain, its lock's descriptor kept open
  const std::lock_guard<std::mutex> lock(m);
  if (const auto it = held.find(offset); it != held.end()) return it->second;
  constexpr int kDomains = 180;  // 40..79 and 90..229
  const int first = (static_cast<int>(getpid()) * 7 + offset) % kDomains;
  for (int k = 0; k < kDomains; ++k) {
    int d = 40 + (first + k) % kDomains;
    if (d >= 80) d += 10;
    const std::string path = "/tmp/taut-test-domain-" + std::to_string(d) + ".lock";
    const int fd = ::open(path.c_str(), O_CREAT | O_RDWR | O_CLOEXEC, 0666);
    if (fd < 0) continue;
    if (::flock(fd, LOCK_EX | LOCK_NB) == 0) {
      held[offset] = d;
      return d;
    }
    ::close(fd);
  }
  throw std::runtime_error("private_domain: every test domain is held by a live test process");
}

namespace {
std::string temp_path(const std::string& tag) {
  static std::atomic<int> n{0};
  return (std::filesystem::temp_directory_path() /
          ("taut-test-" + std::to_string(getpid()) + "-" + std::to_string(n++) + "." + tag))
      .string();
}
}  // namespace

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

Process::Process(std::vector<std::string> argv)
    : out_path_(temp_path("out")), err_path_(temp_path("err")) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, out_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0644);
  posix_spawn_file_actions_addopen(&actions, 2, err_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0644);
  // Children start with SIGINT and SIGTERM unblocked and default, whatever the test runner does.
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t none, defaults;
  sigemptyset(&none);
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGINT);
  sigaddset(&defaults, SIGTERM);
  sigaddset(&defaults, SIGPIPE);
  posix_spawnattr_setsigmask(&attr, &none);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  std::vector<char*> args;
  for (auto& a : argv) args.push_back(a.data());
  args.push_back(nullptr);
  const int rc = posix_spawn(&pid_, args[0], &actions, &attr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  if (rc != 0) throw std::runtime_error("cannot start " + argv[0]);
}

Process::~Process() {
  if (!reaped_ && pid_ > 0) {
    ::kill(pid_, SIGKILL);
    waitpid(pid_, &status_, 0);
  }
  std::filesystem::remove(out_path_);
  std::filesystem::remove(err_path_);
}

void Process::signal(int sig) {
  if (!reaped_) ::kill(pid_, sig);
}

bool Process::running() {
  if (reaped_) return false;
  const int r = waitpid(pid_, &status_, WNOHANG);
  if (r == pid_) reaped_ = true;
  return !reaped_;
}

int Process::wait(double timeout_s) {
  if (!wait_until([&] { return !running(); }, timeout_s)) return -1;
  if (WIFEXITED(status_)) return WEXITSTATUS(status_);
  if (WIFSIGNALED(status_)) return 128 + WTERMSIG(status_);
  return -1;
}

std::string Process::out() const { return slurp(out_path_); }
std::string Process::err() const { return slurp(err_path_); }

bool wait_until(const std::function<bool()>& pred, double timeout_s) {
  const auto t0 = std::chrono::steady_clock::now();
  while (!pred()) {
    if (since(t0) > timeout_s) return pred();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

RunResult run(std::vector<std::string> argv, double timeout_s) {
  Process p(std::move(argv));
  const int code = p.wait(timeout_s);
  return {code, p.out(), p.err()};
}

std::vector<std::string> shm_files() {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator("/dev/shm", ec)) {
    const std::string n = e.path().filename().string();
    if (n.rfind("fastrtps_", 0) == 0 || n.rfind("sem.fastrtps_", 0) == 0 ||
        n.rfind("fast_datasharing_", 0) == 0) {
      out.push_back(n);
    }
  }
  return out;
}

std::vector<std::string> shm_files_in_use() {
  std::set<std::string> used;
  std::error_code ec;
  const std::string shm = "/dev/shm/";
  auto add = [&](const std::string& path) {
    if (path.rfind(shm, 0) != 0) return;
    std::string n = path.substr(shm.size());
    if (const auto del = n.find(" (deleted)"); del != std::string::npos) n.resize(del);
    used.insert(n);
  };
  for (const auto& e : std::filesystem::directory_iterator("/proc", ec)) {
    const std::string pid = e.path().filename().string();
    if (pid.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream maps(e.path() / "maps");
    for (std::string line; std::getline(maps, line);) {
      if (const auto at = line.find(shm); at != std::string::npos) add(line.substr(at));
    }
    std::error_code fd_ec;
    for (const auto& fd : std::filesystem::directory_iterator(e.path() / "fd", fd_ec)) {
      std::error_code link_ec;
      add(std::filesystem::read_symlink(fd.path(), link_ec).string());
    }
  }
  return {used.begin(), used.end()};
}

std::vector<std::string> left_shm_files(const std::vector<std::string>& before, double settle_s) {
  auto left = [&] {
    const auto used = shm_files_in_use();
    std::vector<std::string> out;
    for (const auto& f : shm_files()) {
      if (std::find(before.begin(), before.end(), f) == before.end() &&
          std::find(used.begin(), used.end(), f) == used.end())
        out.push_back(f);
    }
    return out;
  };
  std::vector<std::string> out;
  wait_until([&] { return (out = left()).empty(); }, settle_s);
  return out;
}

void remove_shm_files_except(const std::vector<std::string>& keep) {
  const auto used = shm_files_in_use();
  for (const auto& f : shm_files()) {
    if (std::find(keep.begin(), keep.end(), f) == keep.end() &&
        std::find(used.begin(), used.end(), f) == used.end()) {
      std::error_code ec;
      std::filesystem::remove(std::filesystem::path("/dev/shm") / f, ec);
    }
  }
}

}  // namespace taut::test
