#include "common/runtime/memory.hpp"

#include <sys/mman.h>
#include <sys/resource.h>

#include <cerrno>
#include <cstring>

#ifndef MCL_ONFAULT
#define MCL_ONFAULT 4
#endif

namespace taut::runtime {

std::string lock_memory() {
  if (::mlockall(MCL_CURRENT | MCL_FUTURE | MCL_ONFAULT) == 0) return {};
  const int err = errno;
  return std::string("mlockall: ") + std::strerror(err) +
         (err == EPERM || err == ENOMEM ? " (needs CAP_IPC_LOCK or a larger RLIMIT_MEMLOCK)" : "");
}

std::uint64_t major_page_faults() {
  rusage u{};
  ::getrusage(RUSAGE_SELF, &u);
  return static_cast<std::uint64_t>(u.ru_majflt);
}

}  // namespace taut::runtime
