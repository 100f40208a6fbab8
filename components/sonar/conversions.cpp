#include "components/sonar/conversions.hpp"

#include <numbers>

namespace taut::components {

msg::SonarImage to_msg(const sonar::Frame& f, const sonar::SonarParams& p) {
  msg::SonarImage m;
  m.ping_stamp_s(f.ping_stamp_s);
  m.beam_count(static_cast<std::uint32_t>(f.beams));
  m.bin_count(static_cast<std::uint32_t>(f.bins));
  m.beam_angles_rad(f.beam_angles_rad);
  m.fov_horizontal_rad(p.fov_horizontal_deg * std::numbers::pi / 180.0);
  m.fov_vertical_rad(p.fov_vertical_deg * std::numbers::pi / 180.0);
  m.range_min_m(f.range_min_m);
  m.range_resolution_m(f.range_resolution_m);
  m.range_max_m(f.range_max_m);
  m.sound_speed_mps(p.sound_speed_mps);
  m.intensity(f.intensity);
  return m;
}

}  // namespace taut::components
