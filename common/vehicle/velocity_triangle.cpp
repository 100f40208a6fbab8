#include "common/vehicle/velocity_triangle.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace taut::vehicle {

double wrap_angle(double a) {
  a = std::remainder(a, 2.0 * std::numbers::pi);  // [-pi, pi]
  return a <= -std::numbers::pi ? a + 2.0 * std::numbers::pi : a;
}

double speed_made_good(double c_u, double c_v, double alpha) {
  const double s = c_v * std::sin(alpha);
  const double disc = c_u * c_u - s * s;
  if (disc <= 0.0) return 0.0;
  const double u = c_v * std::cos(alpha) + std::sqrt(disc);
  return u > 0.0 ? u : 0.0;
}

double travel_time(double length_m, double c_u, double c_v, double alpha) {
  if (length_m <= 0.0) return 0.0;
  const double u = speed_made_good(c_u, c_v, alpha);
  return u > 0.0 ? length_m / u : std::numeric_limits<double>::infinity();
}

CourseSolution heading_for_course(double chi_d, double c_u, double c_v, double psi_c) {
  CourseSolution s;
  const double alpha = psi_c - chi_d;
  s.ground_speed_mps = speed_made_good(c_u, c_v, alpha);
  s.feasible = s.ground_speed_mps > 0.0;
  const double ratio = c_u > 0.0 ? c_v * std::sin(alpha) / c_u : 0.0;
  // Infeasible: |ratio| >= 1 gives the full +-90 deg crab; or the cross part is fine but
  // the current along the course is stronger than the vehicle: the same crab still cancels
  // the cross current, and the vehicle loses ground slowly.
  s.heading_rad = wrap_angle(chi_d - std::asin(std::clamp(ratio, -1.0, 1.0)));
  return s;
}

}  // namespace taut::vehicle
