#pragma once
// Where a data file named in a config (a scenario, a mission) is: an absolute path as given;
// a relative one from the working directory, or else from the source tree the binaries were
// built from (so `deploy/scenarios/fig6a.yaml` works from anywhere in a checkout).
// Throws std::runtime_error naming every place it looked.
#include <string>

namespace taut::runtime {
std::string find_data_file(const std::string& path);
}  // namespace taut::runtime
