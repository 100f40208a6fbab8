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
  const auto add = [&](const mapping::ModelledObstacle& o) {
    msg::Obstacle mo;
    mo.id(o.id);
    mo.shape(to_msg(o.shape));
    mo.hits(o.hits);
    mo.confirmed(o.confirmed);
    mo.known_a_priori(o.known_a_priori);
    mo.first_seen_s(o.first_seen_s);
    mo.last_seen_s(o.last_seen_s);
    mo.moving(o.moving);
    mo.velocity_mps().x(o.velocity_mps[0]);
    mo.velocity_mps().y(o.velocity_mps[1]);
    mo.velocity_cov_nn(o.velocity_cov[0]);
    mo.velocity_cov_ne(o.velocity_cov[1]);
    mo.velocity_cov_ee(o.velocity_cov[2]);
    mo.position_sigma_m(o.position_sigma_m);
    mo.stamp_s(o.moving ? o.stamp_s : o.last_seen_s);
    out.obstacles().push_back(std::move(mo));
  };
  for (const auto& o : m.obstacles) add(o);
  // Moving tracks after the standing obstacles; their ids are the tracker's (another series).
  for (const auto& o : m.moving) add(o);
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
