#pragma once
// `taut sim --batch N`: N missions drawn from stated distributions (random obstacle fields,
// Fig. 5's long-wall family, thin walls and bays, or encounters with one moving vessel), each flown
// by taut sim and compared with the optimal travel time in the fully known map (the same planner
// given the true C-obstacles). `--noise` and `--nav-noise` sweep the sonar's noise and the
// navigation's: every mission is flown at every level, and the summary has a row per level. Writes
// a CSV, a summary and a histogram of the competitive ratio.

#include <cstdint>
#include <string>
#include <vector>

#include "tools/harness/mission_setup.hpp"

namespace taut::harness {

enum class BatchFamily { kRandom, kWall, kWalls, kEncounters };

struct BatchOptions {
  int count = 10;
  std::uint32_t seed = 1;  // mission i uses seed + i
  int jobs = 1;            // missions in parallel
  BatchFamily family = BatchFamily::kRandom;
  std::string out_dir = "runs/batch";
  bool plots = false;        // also each mission's summary and plots in DIR/SEED/
  double clearance_m = 0;    // d_c; 0: 10 m for random fields, 40 m (> 2 R_min, Remark 1) for walls
  ConfigFiles config_files;  // --config: files the components' configs start from
  bool contacts = false;     // --contacts: moving obstacles report themselves (SimOptions)
  // The sweep: multiples of the sonar config's Rayleigh noise sigma, and navigation position
  // noise per axis [m] (also the modeller's stated position error, and 2 sigma of it added to
  // the stated navigation tolerance of the clearance check).
  std::vector<double> noise_factors{1.0};
  std::vector<double> nav_noise_m{0.0};
};

// "1,2,4": a list of numbers in [lo, hi]; throws std::invalid_argument naming the option.
std::vector<double> parse_levels(const std::string& option, const std::string& text, double lo,
                                 double hi);

// Returns the exit code: 0 without collisions, 1 with any.
int run_batch(const BatchOptions& o);

}  // namespace taut::harness
