// The REMUS 100 model against numbers from ../shared/reference/remus100.md.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "common/vehicle/navigation.hpp"
#include "common/vehicle/remus_model.hpp"

namespace taut::vehicle {
namespace {

constexpr double kDt = 0.02;  // 50 Hz of sim time

// A model already cruising north at speed u with Prestero's nominal thrust.
RemusModel cruising(double u_mps) {
  RemusModel m;
  VehicleState s;
  s.u_mps = u_mps;
  s.thrust_n = 3.86;
  m.set_state(s);
  return m;
}

TEST(RemusModel, NominalThrustGivesPresterosSteadySpeed) {
  // X_prop = 3.86 N against X_uu = -1.62 kg/m: u = sqrt(3.86 / 1.62) = 1.5436 m/s.
  RemusModel m;
  for (int i = 0; i < static_cast<int>(120.0 / kDt); ++i) m.step(kDt, 3.86, 0.0, {});
  EXPECT_NEAR(m.state().u_mps, std::sqrt(3.86 / 1.62), 0.02 * 1.5436);
  EXPECT_NEAR(m.steady_speed(3.86), 1.5436, 1e-3);
  EXPECT_EQ(m.state().v_mps, 0.0);
  EXPECT_EQ(m.state().r_radps, 0.0);
  EXPECT_GT(m.state().x_m, 150.0);  // heading north
  EXPECT_NEAR(m.state().y_m, 0.0, 1e-9);
}

TEST(RemusModel, CurrentCarriesTheVehicle) {
  // Uncommanded, it drifts with the current: ground velocity = current.
  RemusModel m;
  const Current c{0.0, 0.5};
  for (int i = 0; i < 500; ++i) m.step(kDt, 0.0, 0.0, c);
  EXPECT_NEAR(m.state().y_m, 0.5 * 500 * kDt, 1e-9);
  EXPECT_NEAR(m.ground_velocity(c).east_mps, 0.5, 1e-12);
}

TEST(RemusModel, PositiveRudderTurnsToStarboard) {
  RemusModel m = cruising(1.5);
  for (int i = 0; i < 100; ++i) m.step(kDt, 3.86, 0.1, {});
  EXPECT_GT(m.state().r_radps, 0.0);
  EXPECT_GT(m.state().psi_rad, 0.0);
}

TEST(RemusModel, SteadyFullRudderTurnMatchesReportedRmin) {
  RemusModel m = cruising(1.5436);
  for (int i = 0; i < static_cast<int>(200.0 / kDt); ++i) m.step(kDt, 3.86, 1.0, {});
  const double u = std::hypot(m.state().u_mps, m.state().v_mps);
  const double radius = u / std::abs(m.state().r_radps);
  const double r_full = m.full_rudder_turn_rate(m.state().u_mps);
  EXPECT_NEAR(std::abs(m.state().r_radps), r_full, 0.03 * r_full);
  std::printf("full rudder at %.3f m/s: r = %.2f deg/s, radius %.2f m\n", m.state().u_mps,
              std::abs(m.state().r_radps) * 180.0 / M_PI, radius);
  // With no turn-rate limit, R_min is the full-rudder radius.
  EXPECT_NEAR(min_turning_radius(m, m.state().u_mps, 1e9), radius, 0.05 * radius);
  // With the autopilot's 5 deg/s limit: 1.5 m/s / 0.0873 rad/s = 17.2 m (remus100.md).
  EXPECT_NEAR(min_turning_radius(m, 1.5, 5.0 * M_PI / 180.0), 17.2, 0.05);
}

TEST(RemusModel, RudderIsRateAndAngleLimited) {
  RemusModel m;
  m.step(0.1, 0.0, 1.0, {});
  EXPECT_NEAR(m.state().rudder_rad, m.actuators().rudder_rate_max_radps * 0.1, 1e-12);
  for (int i = 0; i < 100; ++i) m.step(0.1, 0.0, 1.0, {});
  EXPECT_NEAR(m.state().rudder_rad, m.actuators().rudder_max_rad, 1e-12);
}

TEST(GaussMarkov, StationaryMeanAndVarianceMatch) {
  GaussMarkov g(0.5, 0.1, 20.0, 7);
  const double h = 0.5;
  for (int i = 0; i < 1000; ++i) g.step(h);  // forget the start
  double sum = 0, sum2 = 0;
  const int n = 400000;
  for (int i = 0; i < n; ++i) {
    const double x = g.step(h);
    sum += x;
    sum2 += x * x;
  }
  const double mean = sum / n, var = sum2 / n - mean * mean;
  // n h / T = 10^4 independent-ish stretches: standard error of the mean ~ 0.1/100.
  EXPECT_NEAR(mean, 0.5, 0.005);
  EXPECT_NEAR(var, 0.01, 0.001);
}

}  // namespace
}  // namespace taut::vehicle

namespace taut::vehicle {
namespace {

TEST(Navigation, DriftGrowsLinearlyAndNoiseHasItsConfiguredSpread) {
  NavigationParams p;
  p.drift_north_mps = 0.01;
  p.position_noise_m = 0.5;
  p.seed = 3;
  NavigationModel nav(p);
  double sum = 0, sum2 = 0;
  const int n = 20000;
  NavFix f{};
  for (int i = 0; i < n; ++i) {
    f = nav.fix(0.05, 100.0, 200.0, 1.0, 0.0);
    sum += f.y_m - 200.0;
    sum2 += (f.y_m - 200.0) * (f.y_m - 200.0);
  }
  // 1000 s at 1 cm/s: 10 m north, within the noise.
  EXPECT_NEAR(f.x_m - 100.0, 10.0, 2.5);
  EXPECT_NEAR(f.ground_north_mps, 1.01, 1e-12);
  EXPECT_NEAR(sum / n, 0.0, 0.02);
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.5, 0.02);
  NavigationModel exact(NavigationParams{});
  const NavFix e = exact.fix(0.05, 1.0, 2.0, 0.5, 0.5);
  EXPECT_EQ(e.x_m, 1.0);
  EXPECT_EQ(e.y_m, 2.0);
}

}  // namespace
}  // namespace taut::vehicle
