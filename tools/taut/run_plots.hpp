#pragma once
// The run's figures, like the paper's: the map of Fig. 6 (true obstacles, modelled polygons,
// C-obstacles, sonar footprints, planned paths over time, the track, start, goal, current)
// and the headings of Fig. 7 (psi_d, psi_r and the vehicle's heading over time).

#include <string>
#include <vector>

#include "run_analysis.hpp"

namespace taut::cli {

// Writes map.png, map.svg, heading.png and heading.svg into `dir`; returns their paths.
std::vector<std::string> draw_run_plots(const RunData& data, const scenario::Mission& mission,
                                        const std::string& dir);

}  // namespace taut::cli
