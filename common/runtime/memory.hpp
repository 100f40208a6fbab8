#pragma once
// Memory residency for real-time processes (as PX4 and ROS 2's real-time guides do): a host
// that evicts page cache would otherwise make the next cycle page its code back in from disk,
// stalling every process at once. Locking pages as they are touched keeps them resident
// without populating untouched thread stacks.
#include <cstdint>
#include <string>

namespace taut::runtime {

// mlockall(MCL_CURRENT | MCL_FUTURE | MCL_ONFAULT). Returns "" on success, else why not
// (it needs CAP_IPC_LOCK or a large enough RLIMIT_MEMLOCK).
std::string lock_memory();

// Major page faults (pages read from disk) of this process so far.
std::uint64_t major_page_faults();

}  // namespace taut::runtime
