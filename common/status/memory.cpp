#include "common/status/memory.hpp"

#include <malloc.h>
#include <sys/mman.h>
#include <sys/resource.h>

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#ifndef MCL_ONFAULT
#define MCL_ONFAULT 4
#endif

namespace taut::runtime {

std::string lock_memory() {
  ::mallopt(M_TRIM_THRESHOLD, -1);
  ::mallopt(M_MMAP_MAX, 0);
  if (::mlockall(MCL_CURRENT | MCL_FUTURE | MCL_ONFAULT) == 0) return {};
  const int err = errno;
  return std::string("mlockall: ") + std::strerror(err) +
         (err == EPERM || err == ENOMEM ? " (needs CAP_IPC_LOCK or a larger RLIMIT_MEMLOCK)" : "");
}

ProcessUsage process_usage() {
  ProcessUsage p;
  rusage u{};
  ::getrusage(RUSAGE_SELF, &u);
  p.cpu_s = static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
            1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
  p.major_faults = static_cast<std::uint64_t>(u.ru_majflt);
  // /proc/self/statm: size resident shared text lib data dt, in pages.
  if (std::FILE* f = std::fopen("/proc/self/statm", "r")) {
    unsigned long size = 0, resident = 0;
    if (std::fscanf(f, "%lu %lu", &size, &resident) == 2) {
      p.rss_bytes = static_cast<std::uint64_t>(resident) *
                    static_cast<std::uint64_t>(::sysconf(_SC_PAGESIZE));
    }
    std::fclose(f);
  }
  return p;
}

}  // namespace taut::runtime
