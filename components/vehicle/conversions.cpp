#include "components/vehicle/conversions.hpp"

#include <cmath>

#include "common/vehicle/velocity_triangle.hpp"

namespace taut::components {

msg::VehicleState to_msg(const vehicle::VehicleState& s, const vehicle::Current& c,
                         const vehicle::NavFix& nav, double depth_m) {
  msg::VehicleState m;
  const double psi = vehicle::wrap_angle(s.psi_rad);
  m.truth().x_m(s.x_m);
  m.truth().y_m(s.y_m);
  m.truth().psi_rad(psi);
  m.nav().x_m(nav.x_m);
  m.nav().y_m(nav.y_m);
  m.nav().psi_rad(psi);  // the compass is taken as exact; position carries the error
  m.depth_m(depth_m);
  m.u_mps(s.u_mps);
  m.v_mps(s.v_mps);
  m.r_radps(s.r_radps);
  m.ground_velocity_mps().x(nav.ground_north_mps);
  m.ground_velocity_mps().y(nav.ground_east_mps);
  // Navigation's raw current: ground velocity minus the water-relative velocity (DVL).
  const double cp = std::cos(psi), sp = std::sin(psi);
  m.current_mps().x(nav.ground_north_mps - (s.u_mps * cp - s.v_mps * sp));
  m.current_mps().y(nav.ground_east_mps - (s.u_mps * sp + s.v_mps * cp));
  m.true_current_mps().x(c.north_mps);
  m.true_current_mps().y(c.east_mps);
  m.thrust_n(s.thrust_n);
  m.rudder_rad(s.rudder_rad);
  m.nav_error_m(std::hypot(nav.x_m - s.x_m, nav.y_m - s.y_m));
  return m;
}

}  // namespace taut::components
