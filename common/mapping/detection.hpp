#pragma once
// Detection along each beam of a sonar frame, and the sensor model that turns what was
// detected into evidence (modeller.hpp).
//
//   detector      CA-CFAR (default) or a threshold along each beam: an echo where a run of
//                 bins above the detector's level begins
//   false alarms  the detector's rate per range bin in Rayleigh noise: CFAR's from its window,
//                 the threshold's from the frame's noise level (its median amplitude)
//   evidence      a hit in a cell adds log(P_d / P_fa), P_fa over the bins and beams of the
//                 cell; a beam that saw through it adds log((1 - P_d) / (1 - P_fa))

#include <vector>

#include "common/geometry/geometry.hpp"
#include "common/mapping/frame.hpp"
#include "common/mapping/modeller_params.hpp"

namespace taut::mapping {

// One frame's echoes, world frame: for each, its beam and range.
struct Detections {
  std::vector<geometry::Point> points;
  std::vector<int> beams;
  std::vector<double> ranges_m;
  double false_alarm_bin = 0;  // the detector's false-alarm probability per range bin
  std::size_t size() const { return points.size(); }
};

// The echoes of `scan` taken at `pose` by the params' detector.
void detect(const ModellerParams& p, const SonarScan& scan, const Pose& pose, Detections& out);

// The sensor model of one frame: a cell's false-alarm probability at range r_m (over `cells`
// cells for a hit spread by the position error), and the log-odds a hit and a pass-through
// add there.
class SensorModel {
 public:
  SensorModel(const ModellerParams& p, const SonarScan& scan, double false_alarm_bin)
      : cell_m_(p.cell_m),
        p_d_(p.detection_probability),
        bin_m_(scan.range_resolution_m),
        fov_rad_(scan.fov_rad),
        beams_(scan.beams),
        false_alarm_bin_(false_alarm_bin) {}
  double false_alarm(double r_m, double cells) const;
  double hit_evidence(double r_m, double cells) const;  // in [0, 1]
  double miss_evidence(double r_m) const;               // <= 0

 private:
  double cell_m_, p_d_, bin_m_, fov_rad_;
  int beams_;
  double false_alarm_bin_;
};

}  // namespace taut::mapping
