#pragma once
// Fast DDS's shared-memory transport files in /dev/shm, and the cleanup of those a crashed
// process left (what `fastdds shm clean` does, limited to files that appeared after a given
// snapshot, so a launcher removes only its own processes' leftovers). A segment or port is a
// leftover when its lock file (`..._el`/`..._sl`) is not held by any live process.

#include <set>
#include <string>

namespace taut::launch {

// Names of the Fast DDS files (fastrtps_*, sem.fastrtps_*) in `dir`.
std::set<std::string> fastdds_shm_files(const std::string& dir = "/dev/shm");

struct ShmCleanResult {
  int removed_files = 0;  // files deleted
  int in_use = 0;         // segments and ports still held by a live process (kept)
};

// Removes unheld segments and ports among the files not in `before`.
ShmCleanResult clean_fastdds_shm(const std::set<std::string>& before,
                                 const std::string& dir = "/dev/shm");

}  // namespace taut::launch
