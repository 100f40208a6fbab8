#pragma once
// The run's figures, like the paper's: the map of Fig. 6 (true obstacles, modelled polygons,
// C-obstacles, sonar footprints, planned paths over time, the track, start, goal, current)
// and the headings of Fig. 7 (psi_d, psi_r and the vehicle's heading over time).

#include <string>
#include <vector>

#include "common/summaries/run_analysis.hpp"

namespace taut::analysis {

// Writes map.png, map.svg, heading.png and heading.svg into `dir`; returns their paths.
std::vector<std::string> draw_run_plots(const RunData& data, const scenario::Mission& mission,
                                        const std::string& dir);

// A run folder's outputs from its data: summary.json, summary.txt and (with `plots`) the four
// figures. Throws std::runtime_error naming a file it cannot write.
struct RunOutputs {
  RunSummary summary;
  std::string text;                // summary.txt
  std::vector<std::string> plots;  // the figure files written
};
RunOutputs write_run_outputs(const RunData& data, const scenario::Mission& mission,
                             const std::string& dir, bool plots);

}  // namespace taut::analysis
