#include "common/vehicle/navigation.hpp"

namespace taut::vehicle {

NavFix NavigationModel::fix(double dt, double x, double y, double vn, double ve) {
  drift_x_ += p_.drift_north_mps * dt;
  drift_y_ += p_.drift_east_mps * dt;
  NavFix f{x + drift_x_, y + drift_y_, vn + p_.drift_north_mps, ve + p_.drift_east_mps};
  if (p_.position_noise_m > 0.0) {
    f.x_m += p_.position_noise_m * normal_(rng_);
    f.y_m += p_.position_noise_m * normal_(rng_);
  }
  return f;
}

}  // namespace taut::vehicle
