#pragma once
// The ocean current the simulator applies: constant (the paper's Assumption 2), or speed and
// direction each a first-order Gauss-Markov process (Fossen), exactly discretised, seeded.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "common/vehicle/remus_model.hpp"

namespace taut::vehicle {

// How the current varies: constant (Assumption 2), or first-order Gauss-Markov speed and
// direction around the mean.
enum class CurrentKind { kConstant, kGaussMarkov };
// The kinds by their names in config and mission files.
inline std::vector<std::pair<std::string, CurrentKind>> current_kind_names() {
  return {{"constant", CurrentKind::kConstant}, {"gauss_markov", CurrentKind::kGaussMarkov}};
}
inline const char* name_of(CurrentKind k) {
  return k == CurrentKind::kGaussMarkov ? "gauss_markov" : "constant";
}

struct CurrentParams {
  double speed_mps = 0.0;      // mean speed
  double direction_rad = 0.0;  // mean direction the water flows toward, world NED
  CurrentKind kind = CurrentKind::kConstant;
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
