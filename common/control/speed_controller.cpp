#include "common/control/speed_controller.hpp"

#include <algorithm>
#include <cmath>

namespace taut::control {

double SpeedController::update(double u_cmd, double u, double dt) {
  if (u_cmd <= 0.0) {
    integral_ = 0.0;
    return 0.0;
  }
  const double e = u_cmd - u;
  const double unsat = p_.drag_n_per_mps2 * u_cmd * u_cmd + p_.kp * e + integral_;
  const double out = std::clamp(unsat, 0.0, p_.thrust_max_n);
  const double di = p_.ki * e * std::max(dt, 0.0);
  if (unsat == out || (di > 0.0) != (unsat > out)) {
    integral_ = std::clamp(integral_ + di, -p_.integral_limit_n, p_.integral_limit_n);
  }
  return out;
}

}  // namespace taut::control
