#pragma once
// The velocity triangle of a vehicle moving at speed c_u through water that itself moves at
// c_v (paper, Appendix I and eqs. 6-7; Fossen's course/heading relation). Shared by the
// planner (edge cost, eq. 6) and the autopilot (heading reference, eq. 7).
//
// Angles are world NED (clockwise from north). The current direction is where the water
// flows toward.

namespace taut::vehicle {

// Eq. (6) denominator: the speed made good along a course at angle alpha from the current,
//   u = c_v cos(alpha) + sqrt(c_u^2 - c_v^2 sin^2(alpha)).
// Returns 0 when the course cannot be made good (c_v |sin alpha| >= c_u, or u <= 0), never NaN.
double speed_made_good(double c_u_mps, double c_v_mps, double alpha_rad);

// Travelling time of a straight run of `length_m` along a course (eq. 6); +inf when the
// course cannot be made good, never NaN.
double travel_time(double length_m, double c_u_mps, double c_v_mps, double alpha_rad);

struct CourseSolution {
  bool feasible = false;        // the course can be made good
  double heading_rad = 0.0;     // psi_r: heading through the water, in (-pi, pi]
  double ground_speed_mps = 0;  // speed made good along the course (0 when infeasible)
};

// The heading psi_r whose water velocity plus the current points along course chi_d (eq. 7):
//   psi_r = chi_d - asin((c_v / c_u) sin(psi_c - chi_d)).
// This is the paper's arccos form with its case split (the sign follows from NED's
// clockwise headings; tests/unit/test_control.cpp checks both forms and the simulation).
// When the course is infeasible the returned heading is the best effort: it cancels as much
// of the cross current as the vehicle can, and `feasible` is false.
CourseSolution heading_for_course(double chi_d_rad, double c_u_mps, double c_v_mps,
                                  double psi_c_rad);

// Wraps an angle to (-pi, pi].
double wrap_angle(double a_rad);

}  // namespace taut::vehicle
