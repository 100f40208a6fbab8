#pragma once
// REMUS 100 in the horizontal plane (surge, sway, yaw), after Prestero 2001, with the ocean
// current entering through the relative velocity nu_r = nu - nu_c (Fossen). MOOS-IvP's
// uSimMarine is the model: the app owns a model and calls step(dt); time is passed in.
//
// Conventions: world NED (x north, y east, psi clockwise from north); body x forward,
// y starboard; rudder_rad > 0 turns to starboard (r > 0). Prestero's sign is the opposite
// (+delta_r gives r < 0, ../shared/reference/remus100.md caveat 3), so the model feeds
// delta_r = -rudder_rad to his coefficients.

#include <random>

namespace taut::vehicle {

// Horizontal-plane coefficients, SI, Prestero's tables C.2-C.10 (sway-yaw in his sign).
struct RemusCoefficients {
  double mass_kg = 30.48;  // W = 299 N
  double izz_kgm2 = 3.45;
  double x_udot = -0.93, y_vdot = -35.5, y_rdot = 1.93, n_vdot = 1.93, n_rdot = -4.88;
  double x_uu = -1.62;  // caveat 4: other sources give -2.94 and about -6.1
  double x_vr = 35.5, x_rr = -1.93;
  double y_vv = -131.0;  // caveat 1: the thesis prints -1310; its method gives Y_vv = Z_ww = -131
  double y_rr = 0.632, y_uv = -28.6, y_ur = 5.22, y_uudr = 9.64;
  double n_vv = -3.18;
  double n_rr = -94.0;  // caveat 2: M_qq = -188 by the same method; some copies use -9.4
  double n_uv = -24.0, n_ur = -2.00, n_uudr = -6.15;  // N_uudr = x_fin * Y_uudr, x_fin = -0.638 m
};

struct ActuatorParams {
  double rudder_max_rad = 0.2618;         // 15 deg, Fossen's model (the thesis fixes none)
  double rudder_rate_max_radps = 0.5236;  // 30 deg/s fin servo slew
  double thrust_time_constant_s = 1.0;    // first-order propeller response (Fossen: 1 s)
  double thrust_max_n = 12.0;             // covers 2.5 m/s at Prestero's drag (10.1 N)
  double thrust_min_n = 0.0;              // no astern thrust
};

struct VehicleState {
  double x_m = 0, y_m = 0, psi_rad = 0;      // world NED
  double u_mps = 0, v_mps = 0, r_radps = 0;  // body, relative to the water
  double thrust_n = 0;                       // acting now
  double rudder_rad = 0;                     // acting now
};

// Current velocity in the world frame [m/s].
struct Current {
  double north_mps = 0, east_mps = 0;
};

class RemusModel {
 public:
  RemusModel(RemusCoefficients c = {}, ActuatorParams a = {});

  // Advances by dt (fixed-step RK4 for the body, exact first-order lag for the propeller,
  // rate- and angle-limited rudder) with the demands held over the step.
  void step(double dt_s, double thrust_demand_n, double rudder_demand_rad, const Current& current);

  const VehicleState& state() const { return s_; }
  void set_state(const VehicleState& s) { s_ = s; }
  // Velocity over ground, world NED.
  Current ground_velocity(const Current& current) const;

  // Steady straight-line speed through water for a thrust (X_uu u|u| + T = 0).
  double steady_speed(double thrust_n) const;
  // Steady turn rate magnitude at full rudder and speed u (solves the sway-yaw balance).
  double full_rudder_turn_rate(double u_mps) const;

  const RemusCoefficients& coefficients() const { return c_; }
  const ActuatorParams& actuators() const { return a_; }

 private:
  struct Deriv {
    double x, y, psi, u, v, r;
  };
  Deriv derivative(const VehicleState& s, const Current& c) const;
  RemusCoefficients c_;
  ActuatorParams a_;
  VehicleState s_;
};

// R_min = u / r_max (paper, Remark 1), r_max the lesser of the full-rudder steady turn rate
// and the autopilot's turn-rate limit.
double min_turning_radius(const RemusModel& model, double u_mps, double turn_rate_limit_radps);

// First-order Gauss-Markov process with exact discretisation (Fossen):
//   x[k+1] = mean + exp(-h/T) (x[k] - mean) + sigma sqrt(1 - exp(-2h/T)) w[k],  w ~ N(0, 1)
// whose stationary law is N(mean, sigma^2).
class GaussMarkov {
 public:
  GaussMarkov(double mean, double sigma, double time_constant_s, unsigned seed);
  double step(double h_s);
  double value() const { return x_; }

 private:
  double mean_, sigma_, tau_, x_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace taut::vehicle
