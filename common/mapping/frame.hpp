#pragma once
// One sonar frame as the modeller takes it (what SonarImage carries), and the navigation pose
// it was taken at.

#include <cstdint>

namespace taut::mapping {

// A polar sonar image.
struct SonarScan {
  int beams = 0, bins = 0;
  double range_min_m = 0, range_resolution_m = 0, range_max_m = 0;
  double fov_rad = 0;
  const float* beam_angles_rad = nullptr;   // beams
  const std::uint8_t* intensity = nullptr;  // beams x bins, beam-major
};

struct Pose {
  double x_m = 0, y_m = 0, psi_rad = 0;
};

}  // namespace taut::mapping
