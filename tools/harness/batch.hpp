#pragma once
// `taut sim --batch N`: N missions drawn from stated distributions (random obstacle fields, or
// Fig. 5's long-wall family), each flown by taut sim and compared with the optimal travel
// time in the fully known map (the same planner given the true C-obstacles). Writes a CSV,
// a summary and a histogram of the competitive ratio.

#include <cstdint>
#include <string>

#include "tools/harness/mission_setup.hpp"

namespace taut::harness {

enum class BatchFamily { kRandom, kWall };

struct BatchOptions {
  int count = 10;
  std::uint32_t seed = 1;  // mission i uses seed + i
  int jobs = 1;            // missions in parallel
  BatchFamily family = BatchFamily::kRandom;
  std::string out_dir = "runs/batch";
  bool plots = false;        // also each mission's summary and plots in DIR/SEED/
  double clearance_m = 0;    // d_c; 0: 10 m for random fields, 40 m (> 2 R_min, Remark 1) for walls
  ConfigFiles config_files;  // --config: files the components' configs start from
};

// Returns the exit code: 0 without collisions, 1 with any.
int run_batch(const BatchOptions& o);

}  // namespace taut::harness
