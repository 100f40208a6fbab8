#pragma once
// The navigation estimate the simulator publishes next to the truth: the true position plus a
// drift that grows linearly in time (dead reckoning with a biased velocity) and white
// Gaussian position noise per fix. The paper folds positioning error into the clearance d_c;
// this makes it observable (VehicleState.nav_error_m).

#include <random>

namespace taut::vehicle {

struct NavigationParams {
  double position_noise_m = 0.0;  // standard deviation per axis of each fix
  double drift_north_mps = 0.0;   // velocity bias integrated into the position error
  double drift_east_mps = 0.0;
  unsigned seed = 1;

  template <class V>
  void describe(V& v) {
    v.number("position_noise_m", position_noise_m, 0.0, 50.0,
             "standard deviation per axis of the white position noise [m]");
    v.number("drift_north_mps", drift_north_mps, -1.0, 1.0,
             "north velocity bias, integrated into the position error [m/s]");
    v.number("drift_east_mps", drift_east_mps, -1.0, 1.0,
             "east velocity bias, integrated into the position error [m/s]");
    v.integer("seed", seed, 0, 4294967295, "random seed of the noise");
  }
};

struct NavFix {
  double x_m, y_m;                           // estimated position, world NED
  double ground_north_mps, ground_east_mps;  // estimated velocity over ground
};

class NavigationModel {
 public:
  explicit NavigationModel(const NavigationParams& p) : p_(p), rng_(p.seed) {}
  // Advances the drift by dt and returns the estimate of a true position and ground velocity.
  NavFix fix(double dt_s, double true_x_m, double true_y_m, double true_vn_mps, double true_ve_mps);
  // The accumulated drift (north, east) [m]: saved and given back by a restarted simulator.
  double drift_x_m() const { return drift_x_; }
  double drift_y_m() const { return drift_y_; }
  void set_drift(double x_m, double y_m) { drift_x_ = x_m, drift_y_ = y_m; }

 private:
  NavigationParams p_;
  double drift_x_ = 0.0, drift_y_ = 0.0;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace taut::vehicle
