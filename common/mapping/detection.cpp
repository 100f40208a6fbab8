#include "common/mapping/detection.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace taut::mapping {

void detect(const ModellerParams& p, const SonarScan& s, const Pose& pose, Detections& out) {
  out.points.clear();
  out.beams.clear();
  out.ranges_m.clear();
  double& fa = out.false_alarm_bin;
  const auto nr = static_cast<std::size_t>(s.bins);
  const bool cfar = p.detector == Detector::kCfar;
  // The detector's false-alarm rate per bin in Rayleigh noise. CA-CFAR on amplitude: the
  // threshold is `scale` x the mean of 2 N training bins, about a power ratio T = scale^2
  // pi / 4 over the noise power, and P_fa = (1 + T / 2N)^-2N whatever the noise level. The
  // threshold: P_fa = exp(-threshold^2 / 2 sigma^2), sigma from the frame's median amplitude
  // (most bins hold noise only; the Rayleigh median is sigma sqrt(2 ln 2)).
  if (cfar) {
    const double n = 2.0 * p.cfar_training_bins;
    const double ratio = p.cfar_scale * p.cfar_scale * std::numbers::pi / 4.0;
    fa = std::pow(1.0 + ratio / n, -n);
  } else {
    std::array<std::size_t, 256> histogram{};
    const std::size_t total = nr * static_cast<std::size_t>(s.beams);
    for (std::size_t i = 0; i < total; ++i) ++histogram[s.intensity[i]];
    std::size_t below = 0;
    int median = 0;
    while (median < 255 && (below += histogram[static_cast<std::size_t>(median)]) < total / 2)
      ++median;
    const double sigma = std::max(0.5, median + 0.5) / std::sqrt(2.0 * std::numbers::ln2);
    fa = std::exp(-p.threshold * p.threshold / (2.0 * sigma * sigma));
  }
  fa = std::max(fa, p.false_alarm_floor);
  std::vector<double> prefix(nr + 1);
  for (int b = 0; b < s.beams; ++b) {
    const std::uint8_t* row = s.intensity + static_cast<std::size_t>(b) * nr;
    const double bearing = pose.psi_rad + static_cast<double>(s.beam_angles_rad[b]);
    const double cb = std::cos(bearing), sb = std::sin(bearing);
    bool in_echo = false;
    if (cfar) {
      prefix[0] = 0;
      for (std::size_t i = 0; i < nr; ++i) prefix[i + 1] = prefix[i] + row[i];
    }
    for (std::size_t i = 0; i < nr; ++i) {
      bool hit;
      if (cfar) {
        const auto g = static_cast<std::size_t>(p.cfar_guard_bins);
        const auto t = static_cast<std::size_t>(p.cfar_training_bins);
        double sum = 0;
        std::size_t cnt = 0;
        if (i > g) {
          const std::size_t lo = i > g + t ? i - g - t : 0, hi = i - g;  // [lo, hi)
          sum += prefix[hi] - prefix[lo];
          cnt += hi - lo;
        }
        if (i + g + 1 < nr) {
          const std::size_t lo = i + g + 1, hi = std::min(nr, i + g + 1 + t);
          sum += prefix[hi] - prefix[lo];
          cnt += hi - lo;
        }
        const double mean = cnt ? sum / static_cast<double>(cnt) : 0.0;
        hit = row[i] > p.cfar_scale * std::max(mean, 1.0);
      } else {
        hit = row[i] >= p.threshold;
      }
      if (hit && !in_echo) {
        const double r = s.range_min_m + (static_cast<double>(i) + 0.5) * s.range_resolution_m;
        out.points.emplace_back(pose.x_m + r * cb, pose.y_m + r * sb);
        out.beams.push_back(b);
        out.ranges_m.push_back(r);
      }
      in_echo = hit;
    }
  }
}

double SensorModel::false_alarm(double r, double cells) const {
  // The cell spans c / dr range bins and, at range r, c / (r dtheta) beams (at least one of
  // each); a false alarm in any of them is a false hit of the cell. A hit spread over `cells`
  // cells (the position error) is a false hit of each of them when a false alarm falls in
  // any: near the vehicle, where a cell spans many beams, that makes a spread hit worth
  // nothing, instead of noise that confirms cells around the vehicle.
  const double c = cell_m_;
  const double bins = std::max(1.0, c / bin_m_);
  const double beams = std::max(1.0, c / (std::max(r, c) * fov_rad_ / beams_));
  return -std::expm1(bins * beams * cells * std::log1p(-false_alarm_bin_));
}

double SensorModel::hit_evidence(double r, double cells) const {
  return std::clamp(std::log(p_d_ / false_alarm(r, cells)), 0.0, 1.0);
}

double SensorModel::miss_evidence(double r) const {
  return std::min(0.0, std::log((1.0 - p_d_) / (1.0 - false_alarm(r, 1.0))));
}

}  // namespace taut::mapping
