#include "common/launch/shm.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <regex>

namespace taut::launch {

std::set<std::string> fastdds_shm_files(const std::string& dir) {
  std::set<std::string> out;
  DIR* d = ::opendir(dir.c_str());
  if (!d) return out;
  while (const dirent* e = ::readdir(d)) {
    const std::string name = e->d_name;
    if (name.rfind("fastrtps_", 0) == 0 || name.rfind("sem.fastrtps_", 0) == 0) out.insert(name);
  }
  ::closedir(d);
  return out;
}

namespace {
// True if some process holds the lock (the owner of the segment or port is alive).
bool locked(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDWR | O_CLOEXEC);
  if (fd < 0) return true;  // cannot tell: keep it
  const bool held = ::flock(fd, LOCK_EX | LOCK_NB) != 0;
  ::close(fd);
  return held;
}
}  // namespace

ShmCleanResult clean_fastdds_shm(const std::set<std::string>& before, const std::string& dir) {
  static const std::regex segment_lock("^fastrtps_[0-9a-z]{16}_(el|sl)$");
  static const std::regex port_lock("^fastrtps_port[0-9]{1,5}_(el|sl)$");
  ShmCleanResult r;
  auto remove = [&](const std::string& name) {
    if (::unlink((dir + "/" + name).c_str()) == 0) ++r.removed_files;
  };
  for (const auto& name : fastdds_shm_files(dir)) {
    if (before.count(name)) continue;
    const bool seg = std::regex_match(name, segment_lock);
    const bool port = std::regex_match(name, port_lock);
    if (!seg && !port) continue;
    if (locked(dir + "/" + name)) {
      ++r.in_use;
      continue;
    }
    const std::string base = name.substr(0, name.size() - 3);
    remove(base);
    remove(name);
    if (port) remove("sem." + base + "_mutex");
  }
  return r;
}

}  // namespace taut::launch
