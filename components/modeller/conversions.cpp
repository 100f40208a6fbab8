#include "components/modeller/conversions.hpp"

namespace taut::components {

mapping::SonarScan scan_of(const msg::SonarImage& img) {
  mapping::SonarScan s;
  s.beams = static_cast<int>(img.beam_count());
  s.bins = static_cast<int>(img.bin_count());
  s.range_min_m = img.range_min_m();
  s.range_resolution_m = img.range_resolution_m();
  s.range_max_m = img.range_max_m();
  s.fov_rad = img.fov_horizontal_rad();
  s.beam_angles_rad = img.beam_angles_rad().data();
  s.intensity = img.intensity().data();
  return s;
}

msg::ObstacleMap to_msg(const mapping::Map& m) {
  msg::ObstacleMap out;
  out.map_version(m.version);
  out.clearance_m(m.clearance_m);
  for (const auto& o : m.obstacles) {
    msg::Obstacle mo;
    mo.id(o.id);
    mo.shape(to_msg(o.shape));
    mo.hits(o.hits);
    mo.confirmed(o.confirmed);
    mo.known_a_priori(o.known_a_priori);
    mo.first_seen_s(o.first_seen_s);
    mo.last_seen_s(o.last_seen_s);
    out.obstacles().push_back(std::move(mo));
  }
  for (const auto& c : m.c_obstacles) {
    msg::CObstacle mc;
    mc.shape(to_msg(c.shape));
    mc.obstacle_ids(c.obstacle_ids);
    out.c_obstacles().push_back(std::move(mc));
  }
  for (const auto& k : m.known_area) out.known_area().push_back(to_msg(k));
  return out;
}

}  // namespace taut::components
