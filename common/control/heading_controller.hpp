#pragma once
// Heading autopilot: a turn-rate and turn-acceleration limited reference model followed by a
// PID on the heading error with rate feedback, gains scheduled with speed (kp / u, kd / u^2),
// and conditional-integration anti-windup. Pure: time is passed in.
//
// The reference model never asks for more than turn_rate_max (the r_max of the paper's
// Remark 1, R_min = u / r_max) and decelerates so that it stops on the commanded heading
// without overshoot: r_des = sign(e) min(r_max, k e, sqrt(2 a_max |e|)).

namespace taut::control {

struct HeadingControllerParams {
  double kp = 1.2;                       // [rad rudder / rad error] at nominal speed
  double ki = 0.08;                      // [rad rudder / (rad s)]
  double kd = 1.6;                       // [rad rudder / (rad/s) rate error]
  double integral_limit_rad = 0.08;      // [rad rudder] largest integral contribution
  double turn_rate_max_radps = 0.0873;   // [rad/s] 5 deg/s, Fossen's REMUS examples
  double turn_accel_max_radps2 = 0.035;  // [rad/s^2] reference turn acceleration limit
  double ref_gain_1ps = 0.5;             // [1/s] k of the reference model near the target
  double rudder_max_rad = 0.2618;        // [rad] 15 deg
  double nominal_speed_mps = 1.5;        // [m/s] speed the gains are given at
  double min_schedule_speed_mps = 0.5;   // [m/s] below this the gains stop growing

  template <class V>
  void describe(V& v) {
    v.number("kp", kp, 0.0, 20.0, "proportional gain at nominal speed [rad rudder / rad]");
    v.number("ki", ki, 0.0, 5.0, "integral gain at nominal speed [rad rudder / (rad s)]");
    v.number("kd", kd, 0.0, 20.0, "turn-rate gain at nominal speed [rad rudder / (rad/s)]");
    v.number("integral_limit_rad", integral_limit_rad, 0.0, 1.0,
             "largest rudder angle the integral may contribute [rad]");
    v.number("turn_rate_max_radps", turn_rate_max_radps, 0.001, 1.0,
             "turn-rate limit of the reference model, r_max of R_min = u / r_max [rad/s]");
    v.number("turn_accel_max_radps2", turn_accel_max_radps2, 0.001, 2.0,
             "turn-acceleration limit of the reference model [rad/s^2]");
    v.number("ref_gain_1ps", ref_gain_1ps, 0.01, 10.0,
             "reference model gain near the commanded heading [1/s]");
    v.number("rudder_max_rad", rudder_max_rad, 0.01, 0.8, "rudder angle limit [rad]");
    v.number("nominal_speed_mps", nominal_speed_mps, 0.3, 3.0,
             "speed the gains are given at [m/s]");
    v.number("min_schedule_speed_mps", min_schedule_speed_mps, 0.1, 3.0,
             "gain scheduling holds the gains constant below this speed [m/s]");
  }
};

class HeadingController {
 public:
  explicit HeadingController(HeadingControllerParams p = {}) : p_(p) {}

  // Starts the reference at the vehicle's heading and turn rate; clears the integral.
  void reset(double psi_rad, double r_radps);
  // One step of dt: returns the rudder demand [rad], positive turns to starboard.
  double update(double psi_cmd_rad, double psi_rad, double r_radps, double u_mps, double dt_s);

  double reference_heading() const { return psi_ref_; }
  double reference_rate() const { return r_ref_; }
  bool initialised() const { return initialised_; }
  const HeadingControllerParams& params() const { return p_; }

 private:
  HeadingControllerParams p_;
  bool initialised_ = false;
  double psi_ref_ = 0.0, r_ref_ = 0.0, integral_ = 0.0;
};

}  // namespace taut::control
