// The autopilot (common/control) closed around the REMUS 100 model (common/vehicle), against
// the numbers issue 3 names: heading step overshoot and steady error, cross-current drift
// with eq. 7, ground speed = eq. 6, and the fail-safe modes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "common/control/autopilot.hpp"
#include "common/vehicle/current_model.hpp"
#include "common/vehicle/remus_model.hpp"
#include "common/vehicle/velocity_triangle.hpp"

namespace taut::control {
namespace {

using vehicle::Current;
using vehicle::RemusModel;
using vehicle::wrap_angle;
constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;
constexpr double kPlantDt = 0.01;  // 100 Hz plant
constexpr int kSub = 5;            // autopilot at 20 Hz

// The vehicle model, its current and an autopilot fed with perfect navigation, stepped in
// sim time: the same wiring taut-vehicle and taut-autopilot make over DDS.
struct Loop {
  RemusModel model;
  Current current;
  Autopilot ap;
  double t = 0.0;
  AutopilotOutput last;

  explicit Loop(AutopilotParams p = {}, Current c = {}) : current(c), ap(p) {
    vehicle::VehicleState s;
    s.u_mps = 1.5;
    s.thrust_n = 1.62 * 1.5 * 1.5;
    model.set_state(s);
  }
  NavInput nav() const {
    const auto& s = model.state();
    const Current g = model.ground_velocity(current);
    return {s.psi_rad, s.r_radps, s.u_mps, s.v_mps, g.north_mps, g.east_mps, s.x_m, s.y_m};
  }
  // Runs for `seconds` with the planner sending `path` (stamped now) at 15 Hz, or none.
  template <class OnStep>
  void run(double seconds, PathInput path, OnStep on_step, bool paths) {
    const int n = static_cast<int>(std::lround(seconds / kPlantDt));
    double next_path = t;
    for (int i = 0; i < n; ++i) {
      if (paths && t >= next_path - 1e-9) {
        path.source_stamp_s = t;
        ap.on_path(path, t);
        next_path += 1.0 / 15.0;
      }
      if (i % kSub == 0) {
        ap.on_nav(nav(), t);
        last = ap.update(t);
      }
      model.step(kPlantDt, last.thrust_n, last.rudder_rad, current);
      t += kPlantDt;
      on_step(*this);
    }
  }
  // ... with the planner saying the goal (gn, ge) is reached.
  template <class OnStep>
  void hold(double seconds, double gn, double ge, OnStep on_step, bool paths = true) {
    run(seconds, {PathKind::kGoalReached, 0.0, 0.0, 0.0, gn, ge}, on_step, paths);
  }
  // ... with the planner asking for course chi at speed u.
  template <class OnStep>
  void fly(double seconds, double chi, double u, OnStep on_step, bool paths = true) {
    run(seconds, {PathKind::kFollow, chi, u, 0.0}, on_step, paths);
  }
  void fly(double seconds, double chi, double u, bool paths = true) {
    fly(
        seconds, chi, u, [](Loop&) {}, paths);
  }
  double psi() const { return model.state().psi_rad; }
};

TEST(VelocityTriangle, Eq6MatchesTheLawOfCosines) {
  // u^2 + c_v^2 - 2 u c_v cos(alpha) = c_u^2 for every feasible alpha.
  for (double alpha = -kPi; alpha <= kPi; alpha += 0.1) {
    const double u = vehicle::speed_made_good(1.5, 0.5, alpha);
    ASSERT_GT(u, 0.0);
    EXPECT_NEAR(u * u + 0.25 - 2.0 * u * 0.5 * std::cos(alpha), 2.25, 1e-9) << alpha;
  }
  EXPECT_DOUBLE_EQ(vehicle::speed_made_good(1.5, 0.0, 1.0), 1.5);
  // Against a 2 m/s current at 1.5 m/s no course with |sin alpha| >= 0.75 or upstream exists.
  EXPECT_EQ(vehicle::speed_made_good(1.5, 2.0, kPi / 2), 0.0);
  EXPECT_EQ(vehicle::speed_made_good(1.5, 2.0, kPi), 0.0);
  EXPECT_GT(vehicle::speed_made_good(1.5, 2.0, 0.2), 0.0);
  EXPECT_TRUE(std::isinf(vehicle::travel_time(10.0, 1.5, 2.0, kPi)));
  EXPECT_FALSE(std::isnan(vehicle::travel_time(10.0, 1.5, 1.5, kPi)));
}

// The paper's printed eq. (7), with its case split on psi_d - psi_c.
double paper_eq7(double psi_d, double u_d, double u_c, double psi_c) {
  const double u = vehicle::speed_made_good(u_d, u_c, psi_c - psi_d);
  const double a =
      std::acos(std::clamp((u_d * u_d + u * u - u_c * u_c) / (2 * u_d * u), -1.0, 1.0));
  const double diff = wrap_angle(psi_d - psi_c);
  return wrap_angle(diff >= 0.0 && diff <= kPi ? psi_d + a : psi_d - a);
}

TEST(VelocityTriangle, HeadingForCourseAgreesWithThePapersEq7) {
  for (double chi = -kPi + 0.05; chi < kPi; chi += 0.2) {
    for (double psi_c : {0.0, 1.0, kPi, -2.0}) {
      const auto sol = vehicle::heading_for_course(chi, 1.5, 0.5144, psi_c);
      ASSERT_TRUE(sol.feasible);
      EXPECT_NEAR(wrap_angle(sol.heading_rad - paper_eq7(chi, 1.5, 0.5144, psi_c)), 0.0, 1e-9)
          << "chi " << chi << " psi_c " << psi_c;
      // The water velocity plus the current points along chi at the eq. 6 speed.
      const double gn = 1.5 * std::cos(sol.heading_rad) + 0.5144 * std::cos(psi_c);
      const double ge = 1.5 * std::sin(sol.heading_rad) + 0.5144 * std::sin(psi_c);
      EXPECT_NEAR(wrap_angle(std::atan2(ge, gn) - chi), 0.0, 1e-9);
      EXPECT_NEAR(std::hypot(gn, ge), sol.ground_speed_mps, 1e-9);
    }
  }
  const auto bad = vehicle::heading_for_course(kPi / 2, 1.0, 1.5, 0.0);  // 1.5 m/s cross current
  EXPECT_FALSE(bad.feasible);
  EXPECT_FALSE(std::isnan(bad.heading_rad));
  EXPECT_NEAR(bad.heading_rad, kPi, 1e-9);  // crabs straight into the cross flow
}

TEST(HeadingControl, HeldHeadingHasUnderHalfADegreeSteadyError) {
  Loop loop;
  loop.fly(60.0, 30 * kDeg, 1.5);
  double worst = 0.0;
  loop.fly(30.0, 30 * kDeg, 1.5,
           [&](Loop& l) { worst = std::max(worst, std::abs(wrap_angle(l.psi() - 30 * kDeg))); });
  std::printf("[ measure ] held heading: worst error over 30 s %.4f deg\n", worst / kDeg);
  EXPECT_LT(worst, 0.5 * kDeg);
}

TEST(HeadingControl, NinetyDegreeStepSettlesWithUnderFiveDegreesOvershoot) {
  Loop loop;
  loop.fly(20.0, 0.0, 1.5);
  const double t0 = loop.t;
  double overshoot = 0.0, settled_at = -1.0;
  loop.fly(80.0, 90 * kDeg, 1.5, [&](Loop& l) {
    const double err = wrap_angle(l.psi() - 90 * kDeg);
    overshoot = std::max(overshoot, err);
    if (std::abs(err) > 2 * kDeg)
      settled_at = -1.0;
    else if (settled_at < 0)
      settled_at = l.t - t0;
  });
  std::printf(
      "[ measure ] 90 deg step at 1.5 m/s: overshoot %.3f deg, settling (2 deg) %.2f s, "
      "final error %.4f deg\n",
      overshoot / kDeg, settled_at, wrap_angle(loop.psi() - 90 * kDeg) / kDeg);
  EXPECT_LT(overshoot, 5 * kDeg);
  EXPECT_GT(settled_at, 0.0);
  EXPECT_LT(settled_at, 40.0);
  EXPECT_LT(std::abs(wrap_angle(loop.psi() - 90 * kDeg)), 0.5 * kDeg);
}

TEST(HeadingControl, StepsAreStableAcrossTheSpeedRange) {
  for (double u : {0.5, 1.0, 2.0, 2.5}) {
    Loop loop;
    loop.fly(40.0, 0.0, u);
    double overshoot = 0.0;
    loop.fly(120.0, -90 * kDeg, u,
             [&](Loop& l) { overshoot = std::max(overshoot, -wrap_angle(l.psi() + 90 * kDeg)); });
    std::printf("[ measure ] -90 deg step at %.1f m/s: overshoot %.3f deg\n", u, overshoot / kDeg);
    EXPECT_LT(overshoot, 5 * kDeg) << "u " << u;
    EXPECT_NEAR(wrap_angle(loop.psi() + 90 * kDeg), 0.0, 0.5 * kDeg) << "u " << u;
    EXPECT_NEAR(loop.model.state().u_mps, u, 0.02 * u) << "u " << u;
  }
}

TEST(CurrentCompensation, CrossCurrentDriftUnderOneMetreOver500m) {
  // Course north at 1.5 m/s through a 0.5 m/s current flowing east. Start on the line with
  // the compensated heading already held, as after any turn onto a new leg.
  for (bool estimate : {false, true}) {
    AutopilotParams p;
    p.current = {0.5, kPi / 2};
    p.estimate_current = estimate;
    p.current_filter_time_constant_s = 5.0;
    Loop loop(p, {0.0, 0.5});
    loop.fly(60.0, 0.0, 1.5);  // settle heading, speed and the estimate
    const double x0 = loop.model.state().x_m, y0 = loop.model.state().y_m;
    double worst = 0.0;
    loop.fly(400.0, 0.0, 1.5, [&](Loop& l) {
      if (l.model.state().x_m - x0 <= 500.0)
        worst = std::max(worst, std::abs(l.model.state().y_m - y0));
    });
    std::printf(
        "[ measure ] 0.5 m/s cross current, %s current: drift over 500 m %.3f m, "
        "heading %.2f deg (eq. 7: %.2f deg)\n",
        estimate ? "estimated" : "assumed", worst, loop.psi() / kDeg, -std::asin(0.5 / 1.5) / kDeg);
    ASSERT_GT(loop.model.state().x_m - x0, 500.0);
    EXPECT_LT(worst, 1.0) << (estimate ? "estimated" : "assumed");
    EXPECT_TRUE(loop.last.course_feasible);
  }
  // Without compensation the same run drifts by far more: the test can fail.
  Loop naive(AutopilotParams{}, {0.0, 0.5});
  naive.fly(60.0, 0.0, 1.5);
  const double y0 = naive.model.state().y_m;
  naive.fly(60.0, 0.0, 1.5);
  EXPECT_GT(std::abs(naive.model.state().y_m - y0), 10.0);
}

TEST(CurrentCompensation, GroundSpeedAlongCourseIsEq6) {
  const double cv = 0.5, psi_c = 0.0;  // current toward north
  for (double alpha_deg : {0.0, 45.0, 90.0, 135.0, 180.0}) {
    const double chi = psi_c - alpha_deg * kDeg;  // alpha = psi_c - chi
    AutopilotParams p;
    p.current = {cv, psi_c};
    Loop loop(p, {cv, 0.0});
    loop.fly(150.0, chi, 1.5);
    const Current g = loop.model.ground_velocity(loop.current);
    const double along = g.north_mps * std::cos(chi) + g.east_mps * std::sin(chi);
    const double eq6 = vehicle::speed_made_good(loop.model.state().u_mps, cv, alpha_deg * kDeg);
    std::printf("[ measure ] alpha %5.1f deg: ground speed %.4f m/s, eq. 6 %.4f m/s\n", alpha_deg,
                along, eq6);
    EXPECT_NEAR(along, eq6, 0.01 * eq6) << alpha_deg;
    EXPECT_NEAR(along, vehicle::speed_made_good(1.5, cv, alpha_deg * kDeg),
                0.01 * vehicle::speed_made_good(1.5, cv, alpha_deg * kDeg))
        << alpha_deg;
  }
}

TEST(CurrentCompensation, TooStrongACurrentIsReportedNotNaN) {
  AutopilotParams p;
  p.current = {2.0, kPi / 2};  // 2 m/s cross current against 1.5 m/s
  Loop loop(p, {0.0, 2.0});
  loop.fly(30.0, 0.0, 1.5);
  EXPECT_FALSE(loop.last.course_feasible);
  EXPECT_FALSE(std::isnan(loop.last.heading_ref_rad));
  EXPECT_FALSE(std::isnan(loop.last.rudder_rad));
  EXPECT_GT(loop.ap.counters().infeasible_updates, 0u);
  EXPECT_EQ(loop.last.mode, Mode::kTracking);
}

TEST(CurrentEstimate, ConvergesToTheTrueCurrent) {
  AutopilotParams p;
  p.estimate_current = true;
  p.current_filter_time_constant_s = 10.0;
  Loop loop(p, {-0.3, 0.4});
  loop.fly(100.0, 1.0, 1.5);
  EXPECT_NEAR(loop.ap.estimate_north(), -0.3, 0.01);
  EXPECT_NEAR(loop.ap.estimate_east(), 0.4, 0.01);
  EXPECT_NEAR(loop.last.current_north_mps, -0.3, 0.01);
}

TEST(FailSafe, StalePathsHoldThenStopThenResume) {
  AutopilotParams p;
  p.safe_hold_s = 5.0;
  p.safe_speed_mps = 0.8;
  Loop loop(p);
  loop.fly(20.0, 45 * kDeg, 1.5);
  ASSERT_EQ(loop.ap.mode(), Mode::kTracking);
  // Paths stop: after max_deadline_misses deadlines, SAFE_HOLD on the last course.
  double entered_hold = -1.0;
  loop.fly(
      4.0, 0.0, 1.5,
      [&](Loop& l) {
        if (entered_hold < 0 && l.last.mode == Mode::kSafeHold) entered_hold = l.t;
      },
      false);
  const double stopped_paths_at = 20.0;
  ASSERT_GT(entered_hold, 0.0);
  EXPECT_NEAR(entered_hold - stopped_paths_at, (p.max_deadline_misses + 1) * p.path_deadline_s,
              0.06);
  EXPECT_NEAR(loop.last.speed_ref_mps, 0.8, 1e-12);
  EXPECT_NEAR(loop.psi(), 45 * kDeg, 1 * kDeg);  // the last safe heading, not the new request
  loop.fly(3.0, 0.0, 1.5, false);
  EXPECT_EQ(loop.ap.mode(), Mode::kSafeStop);
  EXPECT_EQ(loop.last.thrust_n, 0.0);
  EXPECT_EQ(loop.last.rudder_rad, 0.0);
  EXPECT_EQ(loop.ap.counters().safe_hold_entries, 1u);
  EXPECT_EQ(loop.ap.counters().safe_stop_entries, 1u);
  // Fresh paths return: TRACKING after resume_after_paths of them.
  loop.fly(0.15, 0.0, 1.5);
  EXPECT_EQ(loop.ap.mode(), Mode::kSafeStop);
  loop.fly(0.1, 0.0, 1.5);
  EXPECT_EQ(loop.ap.mode(), Mode::kTracking);
  EXPECT_EQ(loop.ap.counters().resumes, 1u);
  loop.fly(60.0, 0.0, 1.5);
  EXPECT_NEAR(wrap_angle(loop.psi()), 0.0, 0.5 * kDeg);
}

TEST(FailSafe, OldDataEntersSafeHoldEvenWhenPathsKeepComing) {
  AutopilotParams p;
  p.max_data_age_s = 1.0;
  Autopilot ap(p);
  ap.on_nav({}, 0.0);
  ap.on_path({PathKind::kFollow, 0.0, 1.5, 0.0}, 0.0);
  EXPECT_EQ(ap.update(0.0).mode, Mode::kTracking);
  // Paths keep arriving, but derived from a sonar ping that is ever older (a stuck modeller).
  for (double t = 0.05; t < 1.5; t += 0.05) {
    ap.on_nav({}, t);
    ap.on_path({PathKind::kFollow, 0.0, 1.5, 0.0}, t);
  }
  EXPECT_EQ(ap.update(1.5).mode, Mode::kSafeHold);
  // The planner then says there is no way: stop at once, do not hold the old course.
  ap.on_nav({}, 1.55);
  ap.on_path({PathKind::kNoPath, 0.0, 0.0, 1.55}, 1.55);
  EXPECT_EQ(ap.update(1.55).mode, Mode::kSafeStop);
}

TEST(FailSafe, StaleNavigationStopsAndBlocksTheResume) {
  Autopilot ap(AutopilotParams{});
  ap.on_nav({}, 0.0);
  ap.on_path({PathKind::kFollow, 0.0, 1.5, 0.0}, 0.0);
  EXPECT_EQ(ap.update(0.0).mode, Mode::kTracking);
  for (double t = 0.05; t <= 1.0; t += 0.05) ap.on_path({PathKind::kFollow, 0.0, 1.5, t}, t);
  const auto out = ap.update(1.0);  // fresh paths, but the last fix is 1 s old
  EXPECT_EQ(out.mode, Mode::kSafeStop);
  EXPECT_EQ(out.thrust_n, 0.0);
  ap.on_path({PathKind::kFollow, 0.0, 1.5, 1.05}, 1.05);
  EXPECT_EQ(ap.update(1.05).mode, Mode::kSafeStop);
  for (double t = 1.1; t < 1.3; t += 0.05) {
    ap.on_nav({}, t);
    ap.on_path({PathKind::kFollow, 0.0, 1.5, t}, t);
  }
  EXPECT_EQ(ap.update(1.3).mode, Mode::kTracking);  // navigation back, three fresh paths
}

TEST(FailSafe, PlannerStatusesMapToModes) {
  Autopilot ap(AutopilotParams{});
  EXPECT_EQ(ap.update(0.0).mode, Mode::kIdle);  // nothing yet
  ap.on_nav({}, 0.0);
  ap.on_path({PathKind::kNoGoal, 0.0, 0.0, 0.1}, 0.1);
  EXPECT_EQ(ap.update(0.1).mode, Mode::kIdle);
  ap.on_path({PathKind::kFollow, 0.0, 1.5, 0.2}, 0.2);
  EXPECT_EQ(ap.update(0.2).mode, Mode::kTracking);
  ap.on_nav({}, 0.3);
  ap.on_path({PathKind::kNoPath, 0.0, 0.0, 0.3}, 0.3);
  const auto out = ap.update(0.3);
  EXPECT_EQ(out.mode, Mode::kSafeStop);
  EXPECT_EQ(out.thrust_n, 0.0);
  ap.on_path({PathKind::kGoalReached, 0.0, 0.0, 0.4}, 0.4);
  ap.on_path({PathKind::kGoalReached, 0.0, 0.0, 0.45}, 0.45);
  ap.on_path({PathKind::kGoalReached, 0.0, 0.0, 0.5}, 0.5);
  EXPECT_EQ(ap.update(0.5).mode, Mode::kStationKeeping);  // never a stopped propeller
}

// A planner that restarts mid-mission says NO_GOAL until the durable MissionGoal reaches it:
// under way that is a reason to hold, not to go idle, and it does not count toward resuming.
TEST(FailSafe, RestartedPlannerWithoutGoalHoldsAndResumesOnFreshPaths) {
  Autopilot ap(AutopilotParams{});
  ap.on_nav({}, 0.0);
  ap.on_path({PathKind::kFollow, 0.0, 1.5, 0.0}, 0.0);
  ASSERT_EQ(ap.update(0.0).mode, Mode::kTracking);
  double t = 0.05;
  for (int i = 0; i < 5; ++i, t += 0.05) {
    ap.on_nav({}, t);
    ap.on_path({PathKind::kNoGoal, 0.0, 0.0, t}, t);
    EXPECT_EQ(ap.update(t).mode, Mode::kSafeHold) << t;
  }
  for (int i = 0; i < 3; ++i, t += 0.05) {
    ap.on_nav({}, t);
    ap.on_path({PathKind::kFollow, 0.0, 1.5, t}, t);
    ap.update(t);
  }
  EXPECT_EQ(ap.update(t).mode, Mode::kTracking);
  EXPECT_EQ(ap.counters().safe_hold_entries, 1u);
  EXPECT_EQ(ap.counters().resumes, 1u);
}

// At the goal the autopilot keeps station (issue 22, item 5): REMUS under the law with
// perfect navigation, flown 600 s of sim time from where the planner declares the goal
// reached, on the tolerance circle (5 m, the shipped missions' goal_tolerance_m) at the
// mission speed of 1.5 m/s on the arrival course north. What bounds the truth is the turn:
// the heading reference turns at most 5 deg/s and full rudder gives a 4.2 m radius at any
// speed, so a vehicle that must turn away from its arrival course is set by the current
// while it turns (0.5 m/s for the 18 s of a 90 deg turn: about 9 m).
struct HoldCase {
  double current_north_mps, current_east_mps;
};
struct Held {
  double max_m = 0;      // the largest true distance from the goal over the 600 s
  double settled_m = 0;  // the same after the first 200 s
};

Held hold_at_goal(const HoldCase& c) {
  AutopilotParams p;
  const double cv = std::hypot(c.current_north_mps, c.current_east_mps);
  p.current = {cv, std::atan2(c.current_east_mps, c.current_north_mps)};
  Loop loop(p, {c.current_north_mps, c.current_east_mps});
  vehicle::VehicleState s;
  s.x_m = -5.0;  // the goal is at (0, 0), arrival course north
  s.u_mps = 1.5;
  s.thrust_n = 1.62 * 1.5 * 1.5;
  loop.model.set_state(s);
  Held h;
  double slowest = 1e9;
  loop.hold(600.0, 0.0, 0.0, [&](Loop& l) {
    const double d = std::hypot(l.model.state().x_m, l.model.state().y_m);
    h.max_m = std::max(h.max_m, d);
    if (l.t > 200) h.settled_m = std::max(h.settled_m, d);
    if (l.t > 60) slowest = std::min(slowest, l.model.state().u_mps);
    EXPECT_EQ(l.last.mode, Mode::kStationKeeping);
  });
  // Never a stopped propeller: once slowed down, it keeps at least u_min through the water.
  EXPECT_GT(slowest, 0.9 * p.station.min_speed_mps);
  EXPECT_GT(loop.last.thrust_n, 0.0);
  return h;
}

TEST(StationKeeping, AgainstTheCurrentStaysWithinTheGoalTolerance) {
  const Held h = hold_at_goal({-0.5, 0.0});  // 0.5 m/s toward south, against the arrival
  std::printf("[ measure ] 0.5 m/s current against the arrival: max %.2f m, after 200 s %.2f m\n",
              h.max_m, h.settled_m);
  EXPECT_LE(h.max_m, 5.0);
  EXPECT_LT(h.settled_m, 1.0);
}

TEST(StationKeeping, CurrentAcrossTheArrivalSetsItWhileItTurnsThenItHolds) {
  const Held h = hold_at_goal({0.0, 0.5});  // 0.5 m/s toward east, across the arrival
  std::printf("[ measure ] 0.5 m/s current across the arrival: max %.2f m, after 200 s %.2f m\n",
              h.max_m, h.settled_m);
  EXPECT_LT(h.max_m, 10.0);  // the 90 deg turn into the current: not within 5 m
  EXPECT_LT(h.settled_m, 1.0);
}

TEST(StationKeeping, CurrentAlongTheArrivalCarriesItThroughTheTurnThenItHolds) {
  const Held h = hold_at_goal({0.5, 0.0});  // 0.5 m/s toward north, behind the vehicle
  std::printf("[ measure ] 0.5 m/s current along the arrival: max %.2f m, after 200 s %.2f m\n",
              h.max_m, h.settled_m);
  EXPECT_LT(h.max_m, 30.0);  // the 180 deg turn, downstream: far outside 5 m
  EXPECT_LT(h.settled_m, 3.0);
}

TEST(StationKeeping, StillWaterLoitersAroundTheGoal) {
  const Held h = hold_at_goal({0.0, 0.0});
  std::printf("[ measure ] still water (loiter at u_min): max %.2f m, after 200 s %.2f m\n",
              h.max_m, h.settled_m);
  EXPECT_LT(h.max_m, 16.0);
  EXPECT_LT(h.settled_m, 11.0);  // a pursuit loop around the goal, wider than 5 m
}

// The approach (autopilot.hpp): the vehicle flies to the goal from 80 m south at 1.5 m/s,
// as the planner would send it (a free leg to the goal, course toward it at 15 Hz), until it
// is within the 5 m tolerance; then the planner says the goal is reached and the vehicle
// holds it 600 s. What counts is the largest true distance from the goal once reached.
struct Approach {
  double held_max_m = 0;  // after the goal was first reached
  double reached_s = -1;  // when
  int resumed = 0;        // times the path's speed came back after the law took over
};

Approach approach_and_hold(const HoldCase& c, bool approach, bool hold_station = true) {
  AutopilotParams p;
  p.station.approach = approach;
  const double cv = std::hypot(c.current_north_mps, c.current_east_mps);
  p.current = {cv, std::atan2(c.current_east_mps, c.current_north_mps)};
  Loop loop(p, {c.current_north_mps, c.current_east_mps});
  loop.ap.set_hold_station(hold_station);
  vehicle::VehicleState s;
  s.x_m = -80.0;
  s.u_mps = 1.5;
  s.thrust_n = 1.62 * 1.5 * 1.5;
  loop.model.set_state(s);
  Approach a;
  double next_path = 0;
  const int n = static_cast<int>(std::lround(900.0 / kPlantDt));
  for (int i = 0; i < n; ++i) {
    const auto& st = loop.model.state();
    const double d = std::hypot(st.x_m, st.y_m);
    if (a.reached_s < 0 && d <= 5.0) a.reached_s = loop.t;
    if (a.reached_s >= 0) a.held_max_m = std::max(a.held_max_m, d);
    if (loop.t >= next_path - 1e-9) {
      PathInput path{PathKind::kFollow, std::atan2(-st.y_m, -st.x_m), 1.5, loop.t, 0.0, 0.0};
      if (a.reached_s >= 0) path.kind = PathKind::kGoalReached;
      path.goal_in_sight = true;
      loop.ap.on_path(path, loop.t);
      next_path += 1.0 / 15.0;
    }
    if (i % kSub == 0) {
      loop.ap.on_nav(loop.nav(), loop.t);
      const double before = loop.last.speed_ref_mps;
      loop.last = loop.ap.update(loop.t);
      a.resumed += a.reached_s < 0 && before > 0 && before < 1.49 && loop.last.speed_ref_mps > 1.49;
    }
    loop.model.step(kPlantDt, loop.last.thrust_n, loop.last.rudder_rad, loop.current);
    loop.t += kPlantDt;
  }
  return a;
}

// Under 0.5 m/s from any side the vehicle stays within the 5 m tolerance for the 600 s
// (without the approach: 5.67 m across, 26.5 m along, 14.7 m quartering); the bound is 5.05 m
// because the vehicle is 5.0 m off when it enters the circle. The price is the arrival:
// downstream it must turn into the current early and drift onto the goal at c - u_min,
// about two minutes later. Not asserted, and printed: a weak current (0.3 m/s, slower than
// u_min + v_max, so the law cannot point into it and make good v_max against it) and still
// water, where the law loiters around the goal wider than the tolerance.
TEST(StationKeeping, TheApproachArrivesIntoTheCurrentAndStaysWithinTheGoalTolerance) {
  const struct {
    const char* name;
    HoldCase c;
    bool held;  // asserted to stay within the tolerance
  } cases[] = {{"against", {-0.5, 0.0}, true},     {"across", {0.0, 0.5}, true},
               {"along", {0.5, 0.0}, true},        {"quartering", {0.35, 0.35}, true},
               {"across, 0.3", {0.0, 0.3}, false}, {"still", {0.0, 0.0}, false}};
  for (const auto& k : cases) {
    const Approach before = approach_and_hold(k.c, false);
    const Approach after = approach_and_hold(k.c, true);
    std::printf("[ measure ] %-12s reached at %.0f s -> %.0f s; held within %.2f m -> %.2f m\n",
                k.name, before.reached_s, after.reached_s, before.held_max_m, after.held_max_m);
    ASSERT_GE(after.reached_s, 0.0) << k.name;
    EXPECT_EQ(after.resumed, 0) << k.name << ": the approach began, then gave way to the path";
    if (k.held) {
      EXPECT_LE(after.held_max_m, 5.05) << k.name;
    }
  }
}

// A mission that only reaches its goal (MissionGoal.hold_station false) arrives on the planned
// course: the approach is flown only when the goal is to be held.
TEST(StationKeeping, WithoutAHoldTheVehicleArrivesOnThePlannedCourse) {
  for (const HoldCase c : {HoldCase{0.5, 0.0}, HoldCase{0.35, 0.35}, HoldCase{0.0, 0.5}}) {
    const Approach plain = approach_and_hold(c, false);
    const Approach reach_only = approach_and_hold(c, true, false);
    EXPECT_EQ(reach_only.reached_s, plain.reached_s) << c.current_north_mps;
  }
  // Along the current, the hold's approach costs the arrival (the price it is paid for).
  EXPECT_GT(approach_and_hold({0.5, 0.0}, true).reached_s,
            approach_and_hold({0.5, 0.0}, true, false).reached_s + 30.0);
}

// Stale paths in station keeping still hold, then stop, as in tracking; fresh ones return.
TEST(StationKeeping, StalePathsStillGoToSafeHoldThenSafeStop) {
  AutopilotParams p;
  p.safe_hold_s = 5.0;
  p.current = {0.5, kPi};
  Loop loop(p, {-0.5, 0.0});
  loop.hold(30.0, 20.0, 0.0, [](Loop&) {});
  ASSERT_EQ(loop.ap.mode(), Mode::kStationKeeping);
  double entered_hold = -1.0;
  loop.hold(
      1.0, 20.0, 0.0,
      [&](Loop& l) {
        if (entered_hold < 0 && l.last.mode == Mode::kSafeHold) entered_hold = l.t;
      },
      false);
  ASSERT_GT(entered_hold, 0.0);
  EXPECT_NEAR(entered_hold - 30.0, (p.max_deadline_misses + 1) * p.path_deadline_s, 0.06);
  EXPECT_EQ(loop.ap.counters().safe_hold_entries, 1u);
  loop.hold(
      6.0, 20.0, 0.0, [](Loop&) {}, false);
  EXPECT_EQ(loop.ap.mode(), Mode::kSafeStop);
  EXPECT_EQ(loop.last.thrust_n, 0.0);
  loop.hold(0.5, 20.0, 0.0, [](Loop&) {});
  EXPECT_EQ(loop.ap.mode(), Mode::kStationKeeping);
  // Stale navigation stops at once.
  loop.ap.on_path({PathKind::kGoalReached, 0.0, 0.0, loop.t, 20.0, 0.0}, loop.t);
  EXPECT_EQ(loop.ap.update(loop.t + 0.6).mode, Mode::kSafeStop);
}

TEST(CurrentModel, GaussMarkovCurrentMatchesItsConfiguredLaw) {
  vehicle::CurrentParams p;
  p.speed_mps = 0.5;
  p.direction_rad = kPi;
  p.kind = vehicle::CurrentKind::kGaussMarkov;
  p.speed_sigma_mps = 0.05;
  p.direction_sigma_rad = 0.1;
  p.time_constant_s = 10.0;
  p.seed = 7;
  vehicle::CurrentModel c(p);
  double sum = 0, sum2 = 0, dsum = 0;
  const int n = 400000;
  for (int i = 0; i < n; ++i) {
    c.step(0.5);
    sum += c.speed_mps();
    sum2 += c.speed_mps() * c.speed_mps();
    dsum += c.direction_rad();
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.5, 0.005);
  EXPECT_NEAR(sd, 0.05, 0.0025);
  EXPECT_NEAR(dsum / n, kPi, 0.01);
  vehicle::CurrentModel same(p);
  same.step(0.5);
  vehicle::CurrentModel again(p);
  again.step(0.5);
  EXPECT_EQ(same.value().north_mps, again.value().north_mps);  // seeded: runs repeat
}

}  // namespace
}  // namespace taut::control
