#include "common/vehicle/remus_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace taut::vehicle {

RemusModel::RemusModel(RemusCoefficients c, ActuatorParams a) : c_(c), a_(a) {}

RemusModel::Deriv RemusModel::derivative(const VehicleState& s, const Current& cur) const {
  const double u = s.u_mps, v = s.v_mps, r = s.r_radps, m = c_.mass_kg;
  const double delta = -s.rudder_rad;  // Prestero's sign
  // Forces without the added-mass terms (Prestero, horizontal plane, x_g = y_g = 0).
  const double fx =
      c_.x_uu * u * std::abs(u) + (c_.x_vr + m) * v * r + c_.x_rr * r * r + s.thrust_n;
  const double fy = c_.y_vv * v * std::abs(v) + c_.y_rr * r * std::abs(r) + c_.y_uv * u * v +
                    (c_.y_ur - m) * u * r + c_.y_uudr * u * u * delta;
  const double fn = c_.n_vv * v * std::abs(v) + c_.n_rr * r * std::abs(r) + c_.n_uv * u * v +
                    c_.n_ur * u * r + c_.n_uudr * u * u * delta;
  // Mass matrix: [m - Y_vdot, -Y_rdot; -N_vdot, Izz - N_rdot] [vdot; rdot] = [fy; fn]
  const double a11 = m - c_.y_vdot, a12 = -c_.y_rdot, a21 = -c_.n_vdot,
               a22 = c_.izz_kgm2 - c_.n_rdot;
  const double det = a11 * a22 - a12 * a21;
  Deriv d{};
  d.u = fx / (m - c_.x_udot);
  d.v = (a22 * fy - a12 * fn) / det;
  d.r = (a11 * fn - a21 * fy) / det;
  const double cp = std::cos(s.psi_rad), sp = std::sin(s.psi_rad);
  d.x = u * cp - v * sp + cur.north_mps;
  d.y = u * sp + v * cp + cur.east_mps;
  d.psi = r;
  return d;
}

void RemusModel::step(double dt, double thrust_demand_n, double rudder_demand_rad,
                      const Current& current) {
  // Actuators first, held over the step: propeller as an exact first-order lag, rudder
  // slewing toward its demand within the rate and angle limits.
  const double t_dem = std::clamp(thrust_demand_n, a_.thrust_min_n, a_.thrust_max_n);
  s_.thrust_n = t_dem + (s_.thrust_n - t_dem) * std::exp(-dt / a_.thrust_time_constant_s);
  const double r_dem = std::clamp(rudder_demand_rad, -a_.rudder_max_rad, a_.rudder_max_rad);
  const double max_move = a_.rudder_rate_max_radps * dt;
  s_.rudder_rad += std::clamp(r_dem - s_.rudder_rad, -max_move, max_move);

  auto add = [](VehicleState s, const Deriv& d, double h) {
    s.x_m += d.x * h;
    s.y_m += d.y * h;
    s.psi_rad += d.psi * h;
    s.u_mps += d.u * h;
    s.v_mps += d.v * h;
    s.r_radps += d.r * h;
    return s;
  };
  const Deriv k1 = derivative(s_, current);
  const Deriv k2 = derivative(add(s_, k1, dt / 2), current);
  const Deriv k3 = derivative(add(s_, k2, dt / 2), current);
  const Deriv k4 = derivative(add(s_, k3, dt), current);
  Deriv sum{};
  sum.x = (k1.x + 2 * k2.x + 2 * k3.x + k4.x) / 6;
  sum.y = (k1.y + 2 * k2.y + 2 * k3.y + k4.y) / 6;
  sum.psi = (k1.psi + 2 * k2.psi + 2 * k3.psi + k4.psi) / 6;
  sum.u = (k1.u + 2 * k2.u + 2 * k3.u + k4.u) / 6;
  sum.v = (k1.v + 2 * k2.v + 2 * k3.v + k4.v) / 6;
  sum.r = (k1.r + 2 * k2.r + 2 * k3.r + k4.r) / 6;
  s_ = add(s_, sum, dt);
  s_.psi_rad = std::remainder(s_.psi_rad, 2.0 * M_PI);
}

Current RemusModel::ground_velocity(const Current& current) const {
  const double cp = std::cos(s_.psi_rad), sp = std::sin(s_.psi_rad);
  return {s_.u_mps * cp - s_.v_mps * sp + current.north_mps,
          s_.u_mps * sp + s_.v_mps * cp + current.east_mps};
}

double RemusModel::steady_speed(double thrust_n) const {
  return std::sqrt(std::max(0.0, thrust_n) / -c_.x_uu);
}

double RemusModel::full_rudder_turn_rate(double u) const {
  // Steady turn: vdot = rdot = 0 with u held; solve fy = fn = 0 for (v, r) by Newton from the
  // linear solution. delta = -rudder_max (a starboard turn in our sign).
  const double m = c_.mass_kg, delta = -a_.rudder_max_rad;
  double v = 0.0, r = 0.0;
  for (int i = 0; i < 50; ++i) {
    const double fy = c_.y_vv * v * std::abs(v) + c_.y_rr * r * std::abs(r) + c_.y_uv * u * v +
                      (c_.y_ur - m) * u * r + c_.y_uudr * u * u * delta;
    const double fn = c_.n_vv * v * std::abs(v) + c_.n_rr * r * std::abs(r) + c_.n_uv * u * v +
                      c_.n_ur * u * r + c_.n_uudr * u * u * delta;
    const double j11 = 2 * c_.y_vv * std::abs(v) + c_.y_uv * u;
    const double j12 = 2 * c_.y_rr * std::abs(r) + (c_.y_ur - m) * u;
    const double j21 = 2 * c_.n_vv * std::abs(v) + c_.n_uv * u;
    const double j22 = 2 * c_.n_rr * std::abs(r) + c_.n_ur * u;
    const double det = j11 * j22 - j12 * j21;
    if (std::abs(det) < 1e-12) break;
    const double dv = (j22 * fy - j12 * fn) / det;
    const double dr = (j11 * fn - j21 * fy) / det;
    v -= dv;
    r -= dr;
    if (std::abs(dv) + std::abs(dr) < 1e-12) break;
  }
  return std::abs(r);
}

double min_turning_radius(const RemusModel& model, double u, double turn_rate_limit) {
  const double r_max = std::min(model.full_rudder_turn_rate(u), turn_rate_limit);
  return r_max > 0 ? u / r_max : std::numeric_limits<double>::infinity();
}

GaussMarkov::GaussMarkov(double mean, double sigma, double tau, unsigned seed)
    : mean_(mean), sigma_(sigma), tau_(tau), x_(mean), rng_(seed) {}

double GaussMarkov::step(double h) {
  const double phi = std::exp(-h / tau_);
  x_ = mean_ + phi * (x_ - mean_) + sigma_ * std::sqrt(1.0 - phi * phi) * normal_(rng_);
  return x_;
}

}  // namespace taut::vehicle
