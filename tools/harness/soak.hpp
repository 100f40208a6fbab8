#pragma once
// `taut soak`'s flight: the five components launched once fly a mission there and back, leg
// after leg, for a number of wall minutes; each leg recorded into its own folder and summarized
// while the vehicle holds at its goal; each process's usage followed through its Health.

#include <cstdint>
#include <string>

#include "common/scenario/mission.hpp"
#include "common/summaries/soak_report.hpp"
#include "common/util/args.hpp"
#include "tools/harness/live_system.hpp"

namespace taut::harness {

struct SoakOptions {
  double minutes = 1;           // wall minutes to keep flying; the last leg is cut at the end
  std::string dir;              // leg-N/, config/, logs/, soak.txt, soak.json, processes.csv, plots
  LiveSystem::Options live;     // the processes and the recorder (its dir: leg-N's parent)
  double start_timeout_s = 30;  // [s, wall] for every component's first Health
  bool plots = false;           // each leg's map and heading plots
  bool keep_recordings = false;  // else each leg's recording is removed once summarized
};

// Removes what an earlier soak wrote into `dir` (nothing else), flies, writes the soak's
// files and returns its report; progress goes to stdout. `a` carries the DDS options.
// Throws config::ConfigError on bad configs, std::runtime_error otherwise.
analysis::SoakReport soak(const util::Args& a, const scenario::Mission& mission,
                          const SoakOptions& o);

}  // namespace taut::harness
