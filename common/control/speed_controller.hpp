#pragma once
// Surge speed controller: quadratic-drag feed-forward (thrust = -X_uu u_d |u_d|) plus a PI on
// the speed error with clamping anti-windup. Pure: time is passed in.

namespace taut::control {

struct SpeedControllerParams {
  double drag_n_per_mps2 = 1.62;  // [N/(m/s)^2] -X_uu, Prestero
  double kp = 8.0;                // [N/(m/s)]
  double ki = 1.0;                // [N/(m/s s)]
  double integral_limit_n = 3.0;  // [N]
  double thrust_max_n = 12.0;     // [N] the vehicle's limit (2.5 m/s needs 10.1 N)

  template <class V>
  void describe(V& v) {
    v.number("drag_n_per_mps2", drag_n_per_mps2, 0.0, 20.0,
             "feed-forward drag coefficient -X_uu [N/(m/s)^2]");
    v.number("kp", kp, 0.0, 100.0, "proportional gain [N/(m/s)]");
    v.number("ki", ki, 0.0, 100.0, "integral gain [N/(m/s s)]");
    v.number("integral_limit_n", integral_limit_n, 0.0, 20.0, "largest integral thrust [N]");
    v.number("thrust_max_n", thrust_max_n, 0.1, 100.0, "propeller thrust limit [N]");
  }
};

class SpeedController {
 public:
  explicit SpeedController(SpeedControllerParams p = {}) : p_(p) {}
  void reset() { integral_ = 0.0; }
  // Returns the thrust demand [N], within [0, thrust_max].
  double update(double u_cmd_mps, double u_mps, double dt_s);

 private:
  SpeedControllerParams p_;
  double integral_ = 0.0;
};

}  // namespace taut::control
