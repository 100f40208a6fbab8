#include "common/control/heading_controller.hpp"

#include <algorithm>
#include <cmath>

#include "common/vehicle/velocity_triangle.hpp"

namespace taut::control {

using vehicle::wrap_angle;

void HeadingController::reset(double psi, double r) {
  psi_ref_ = wrap_angle(psi);
  r_ref_ = std::clamp(r, -p_.turn_rate_max_radps, p_.turn_rate_max_radps);
  integral_ = 0.0;
  initialised_ = true;
}

double HeadingController::update(double psi_cmd, double psi, double r, double u, double dt) {
  if (!initialised_) reset(psi, r);
  dt = std::max(dt, 0.0);  // two updates at one instant: no time passed between them

  // Reference model: rate- and acceleration-limited approach to the commanded heading.
  const double e_ref = wrap_angle(psi_cmd - psi_ref_);
  const double mag = std::min({p_.turn_rate_max_radps, p_.ref_gain_1ps * std::abs(e_ref),
                               std::sqrt(2.0 * p_.turn_accel_max_radps2 * std::abs(e_ref))});
  const double r_des = std::copysign(mag, e_ref);
  const double dr = p_.turn_accel_max_radps2 * dt;
  r_ref_ += std::clamp(r_des - r_ref_, -dr, dr);
  psi_ref_ = wrap_angle(psi_ref_ + r_ref_ * dt);

  // PID on the error to the reference. The linear sway-yaw dynamics scale with u and the
  // rudder force with u^2, so the closed loop keeps its shape in distance travelled when kp
  // scales with 1/u, kd with 1/u^2 and ki not at all.
  const double us = std::max(std::abs(u), p_.min_schedule_speed_mps);
  const double g = p_.nominal_speed_mps / us;
  const double e = wrap_angle(psi_ref_ - psi);
  const double unsat = g * p_.kp * e + g * g * p_.kd * (r_ref_ - r) + integral_;
  const double out = std::clamp(unsat, -p_.rudder_max_rad, p_.rudder_max_rad);
  // Conditional integration: integrate unless the rudder is saturated in the direction the
  // integral would push it further.
  const double di = p_.ki * e * dt;
  const bool saturated = unsat != out;
  if (!saturated || (di > 0.0) != (unsat > 0.0)) {
    integral_ = std::clamp(integral_ + di, -p_.integral_limit_rad, p_.integral_limit_rad);
  }
  return out;
}

}  // namespace taut::control
