#pragma once
// Memory residency for real-time processes (as PX4 and ROS 2's real-time guides do): a host
// that evicts page cache would otherwise make the next cycle page its code back in from disk,
// stalling every process at once. Locking pages as they are touched keeps them resident
// without populating untouched thread stacks. The heap keeps what it was given: a freed
// sonar-sized buffer returned to the kernel would be faulted (and locked) in again by the
// next one, with a TLB flush on every CPU each time the heap shrinks.
#include <cstdint>
#include <string>

namespace taut::runtime {

// mlockall(MCL_CURRENT | MCL_FUTURE | MCL_ONFAULT), and malloc neither trims its heap nor
// maps large blocks apart (mallopt M_TRIM_THRESHOLD, M_MMAP_MAX), so freed memory is reused.
// Returns "" on success, else why the pages are not locked (it needs CAP_IPC_LOCK or a large
// enough RLIMIT_MEMLOCK); the heap is kept either way.
std::string lock_memory();

// What this process has used so far, as every component's Health reports it (soaks chart
// CPU and RSS over time from it, on any machine).
struct ProcessUsage {
  double cpu_s = 0;                // [s] user + system CPU time since start
  std::uint64_t rss_bytes = 0;     // [B] resident set now
  std::uint64_t major_faults = 0;  // [count] pages read back from disk since start
};
ProcessUsage process_usage();

}  // namespace taut::runtime
