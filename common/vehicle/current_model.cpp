#include "common/vehicle/current_model.hpp"

#include <algorithm>
#include <cmath>

namespace taut::vehicle {

CurrentModel::CurrentModel(const CurrentParams& p) : p_(p) {
  if (p_.kind == CurrentKind::kGaussMarkov) {
    speed_.emplace(p_.speed_mps, p_.speed_sigma_mps, p_.time_constant_s, p_.seed);
    direction_.emplace(p_.direction_rad, p_.direction_sigma_rad, p_.time_constant_s,
                       p_.seed * 2654435761u + 1u);
  }
}

double CurrentModel::speed_mps() const {
  // A Gaussian speed can dip below zero; water does not flow at negative speed.
  return speed_ ? std::max(0.0, speed_->value()) : p_.speed_mps;
}

double CurrentModel::direction_rad() const {
  return direction_ ? direction_->value() : p_.direction_rad;
}

Current CurrentModel::step(double h) {
  if (speed_) {
    speed_->step(h);
    direction_->step(h);
  }
  return value();
}

Current CurrentModel::value() const {
  const double s = speed_mps(), d = direction_rad();
  return {s * std::cos(d), s * std::sin(d)};
}

}  // namespace taut::vehicle
