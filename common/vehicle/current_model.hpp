#pragma once
// The ocean current the simulator applies: constant (the paper's Assumption 2), or speed and
// direction each a first-order Gauss-Markov process (Fossen), exactly discretised, seeded.

#include <optional>

#include "common/vehicle/remus_model.hpp"

namespace taut::vehicle {

struct CurrentParams {
  double speed_mps = 0.0;         // mean speed
  double direction_rad = 0.0;     // mean direction the water flows toward, world NED
  bool gauss_markov = false;      // false: constant
  double speed_sigma_mps = 0.05;  // stationary standard deviation of the speed
  double direction_sigma_rad = 0.1;
  double time_constant_s = 60.0;
  unsigned seed = 1;
};

class CurrentModel {
 public:
  explicit CurrentModel(const CurrentParams& p);
  // Advances the process by h seconds (no-op when constant) and returns the current.
  Current step(double h_s);
  Current value() const;
  double speed_mps() const;
  double direction_rad() const;

 private:
  CurrentParams p_;
  std::optional<GaussMarkov> speed_, direction_;
};

}  // namespace taut::vehicle
