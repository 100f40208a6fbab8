#include "common/launch/capture.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>

namespace taut::launch {

Captured run_captured(const std::string& program, const std::vector<std::string>& args,
                      bool merge_stderr) {
  Captured c;
  int fd[2];
  if (::pipe2(fd, O_CLOEXEC) != 0) return c;
  std::vector<std::string> owned{program};
  owned.insert(owned.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : owned) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fd[0]);
    ::close(fd[1]);
    return c;
  }
  if (pid == 0) {
    ::dup2(fd[1], STDOUT_FILENO);
    if (merge_stderr) ::dup2(fd[1], STDERR_FILENO);
    ::close_range(3, ~0U, 0);  // nothing of ours crosses exec
    ::execv(program.c_str(), argv.data());
    ::_exit(127);
  }
  ::close(fd[1]);
  char buf[4096];
  for (;;) {
    const ssize_t n = ::read(fd[0], buf, sizeof buf);
    if (n > 0) {
      c.out.append(buf, static_cast<std::size_t>(n));
    } else if (n == 0 || errno != EINTR) {
      break;
    }
  }
  ::close(fd[0]);
  int st = 0;
  while (::waitpid(pid, &st, 0) < 0 && errno == EINTR) {
  }
  c.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return c;
}

}  // namespace taut::launch
