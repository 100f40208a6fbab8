// Planning against where moving obstacles will be (issue 36, part 3), held to an independent
// check: the vehicle's position and each obstacle's are sampled at many instants along the
// plan's own timeline, apart from the relative-motion geometry the planner uses.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "common/planning/clearance_guard.hpp"
#include "common/planning/evade.hpp"
#include "common/planning/moving.hpp"
#include "common/planning/planner.hpp"
#include "tests/support/clearance_oracle.hpp"

namespace taut::planning {
namespace {

namespace bg = boost::geometry;
using geometry::Point;

geometry::Polygon box(double n0, double e0, double n1, double e1) {
  return geometry::make_polygon(
      std::vector<std::array<double, 2>>{{n0, e0}, {n0, e1}, {n1, e1}, {n1, e0}});
}

// The oracle: the least distance over `samples` instants between the vehicle flying a -> b
// from t0 to t1 and the obstacle translated to where its velocity puts it, measured with the
// plain geometry of tests/support/clearance_oracle.hpp (no Boost.Geometry).
double sampled_min(const MovingObstacle& o, const Point& a, const Point& b, double t0, double t1,
                   int samples) {
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k <= samples; ++k) {
    const double f = static_cast<double>(k) / samples;
    const double t = t0 + f * (t1 - t0);
    const oracle::Pt p{a.x() + f * (b.x() - a.x()), a.y() + f * (b.y() - a.y())};
    std::vector<oracle::Pt> ring;
    for (const auto& q : o.shape.outer()) {
      ring.push_back({q.x() + o.velocity_mps[0] * (t - o.stamp_s),
                      q.y() + o.velocity_mps[1] * (t - o.stamp_s)});
    }
    best = std::min(best, oracle::point_shape(p, oracle::Shape{ring}));
  }
  return best;
}

// The oracle over a whole plan flown from now_s: the least distance to the obstacle.
double plan_min(const Plan& plan, const MovingObstacle& o, double now_s) {
  double t = now_s, best = std::numeric_limits<double>::infinity();
  for (const auto& s : plan.segments) {
    best = std::min(best, sampled_min(o, s.start, s.end, t, t + s.travel_time_s, 400));
    t += s.travel_time_s;
  }
  return best;
}

TEST(MovingPlanning, ClosestApproachAgreesWithSampledMotionOverThousandsOfCases) {
  std::mt19937 rng(3603);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int meeting = 0;
  for (int k = 0; k < 3000; ++k) {
    MovingObstacle o;
    const double cn = 60 * u(rng), ce = 60 * u(rng), h = 3 + 10 * (u(rng) + 1);
    o.shape = box(cn - h, ce - h / 2, cn + h, ce + h / 2);
    o.stamp_s = 10 * u(rng);
    o.velocity_mps = {3 * u(rng), 3 * u(rng)};
    const Point a(80 * u(rng), 80 * u(rng)), b(80 * u(rng), 80 * u(rng));
    const double t0 = 20 + 10 * u(rng), t1 = t0 + 5 + 60 * (u(rng) + 1);
    const double exact = closest_approach(o, a, b, t0, t1);
    const int samples = 2000;
    const double sampled = sampled_min(o, a, b, t0, t1, samples);
    // The exact minimum is never above a sampled one, and below it by at most what the
    // relative motion covers between two samples.
    const double rel = std::hypot((b.x() - a.x()) / (t1 - t0) - o.velocity_mps[0],
                                  (b.y() - a.y()) / (t1 - t0) - o.velocity_mps[1]);
    const double step = rel * (t1 - t0) / samples;
    ASSERT_LE(exact, sampled + 1e-9) << "case " << k;
    ASSERT_GE(exact, sampled - step - 1e-9) << "case " << k;
    meeting += exact == 0.0;
  }
  EXPECT_GT(meeting, 50);  // the cases include encounters that meet
}

TEST(MovingPlanning, TheRequiredDistanceGrowsWithThePredictionsUncertainty) {
  MovingObstacle o;
  o.stamp_s = 100;
  o.position_sigma_m = 0.5;
  o.velocity_sigma_mps = 0.1;
  MovingParams p;
  EXPECT_DOUBLE_EQ(required_distance(o, 10, 100, p), 11.0);
  EXPECT_DOUBLE_EQ(required_distance(o, 10, 130, p), 10 + 2 * (0.5 + 3.0));
}

// Open water from (0, 0) to (300, 0), d_c 10, 1.5 m/s, the paper's 1-knot current against:
// a vessel 8 x 20 m crossing from port at 1.2 m/s meets the straight line at full speed.
Problem crossing() {
  Problem pr;
  pr.start = {0, 0};
  pr.goal = {300, 0};
  pr.clearance_m = 10;
  pr.c_u_mps = 1.5;
  pr.c_v_mps = 0.5144;
  pr.psi_c_rad = M_PI;
  MovingObstacle v;
  v.shape = box(136, -178, 144, -158);
  v.stamp_s = 0;
  v.velocity_mps = {0.0, 1.2};
  pr.moving.push_back(v);
  return pr;
}

TEST(MovingPlanning, APathAroundACrossingVesselKeepsTheClearanceAtEveryInstant) {
  Problem pr = crossing();
  // The straight line at full speed is not safe: the oracle says so.
  Problem without = pr;
  without.moving.clear();
  Planner straight;
  const Plan blind = straight.plan(without);
  ASSERT_EQ(blind.status, Status::kOk);
  ASSERT_EQ(blind.segments.size(), 1u);
  EXPECT_LT(plan_min(blind, pr.moving[0], pr.now_s), 10.0);

  Planner planner;
  const Plan p = planner.plan(pr);
  ASSERT_EQ(p.status, Status::kOk) << p.reason;
  EXPECT_GE(plan_min(p, pr.moving[0], pr.now_s), 10.0 - 1e-3);
  EXPECT_TRUE(check_clearance(p, pr).ok);
  double sum = 0;
  for (const auto& s : p.segments) {
    sum += s.travel_time_s;
    EXPECT_GE(s.speed_mps, pr.moving_params.min_speed_mps - 1e-9);
    EXPECT_LE(s.speed_mps, pr.c_u_mps + 1e-9);
  }
  EXPECT_NEAR(sum, p.cost_s, 1e-6);
}

TEST(MovingPlanning, EveryPlanAgainstRandomCrossingsPassesTheOracle) {
  std::mt19937 rng(36);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int slowed = 0, detoured = 0, planned = 0;
  for (int k = 0; k < 300; ++k) {
    Problem pr = crossing();
    pr.now_s = 50 * (u(rng) + 1);
    pr.moving.clear();
    const int n = 1 + static_cast<int>(3 * (u(rng) + 1));
    for (int i = 0; i < n; ++i) {
      MovingObstacle o;
      const double cn = 60 + 200 * (u(rng) + 1) / 2, ce = 150 * u(rng);
      o.shape = box(cn - 4, ce - 10, cn + 4, ce + 10);
      o.stamp_s = pr.now_s - 2 * (u(rng) + 1);
      const double speed = 0.3 + 1.2 * (u(rng) + 1) / 2, dir = M_PI * u(rng);
      o.velocity_mps = {speed * std::cos(dir), speed * std::sin(dir)};
      o.velocity_sigma_mps = 0.05 * (u(rng) + 1);
      pr.moving.push_back(o);
    }
    Planner planner;
    const Plan p = planner.plan(pr);
    if (p.status != Status::kOk) continue;  // no path is allowed; an unsafe one is not
    ++planned;
    double t = pr.now_s;
    for (std::size_t si = 0; si < p.segments.size(); ++si) {
      const auto& s = p.segments[si];
      for (const auto& o : pr.moving) {
        const double need =
            required_distance(o, pr.clearance_m, t + s.travel_time_s, pr.moving_params);
        ASSERT_GE(sampled_min(o, s.start, s.end, t, t + s.travel_time_s, 400), need - 1e-3)
            << "case " << k << " segment " << si;
      }
      slowed += s.speed_mps < pr.c_u_mps - 1e-6;
      t += s.travel_time_s;
    }
    detoured += p.segments.size() > 1;
  }
  EXPECT_GT(planned, 250);
  EXPECT_GT(detoured, 0);
  EXPECT_GT(slowed, 0);  // some encounters are let pass by flying slower
}

TEST(MovingPlanning, WithoutMovingObstaclesThePlanIsTheStaticOne) {
  Problem pr = crossing();
  pr.moving.clear();
  pr.cb.push_back(box(100, -20, 120, 20));
  Problem with = pr;
  with.now_s = 1234;  // a clock without moving obstacles changes nothing
  Planner a, b;
  const Plan pa = a.plan(pr), pb = b.plan(with);
  ASSERT_EQ(pa.segments.size(), pb.segments.size());
  EXPECT_DOUBLE_EQ(pa.cost_s, pb.cost_s);
  for (std::size_t i = 0; i < pa.segments.size(); ++i) {
    EXPECT_TRUE(bg::equals(pa.segments[i].end, pb.segments[i].end));
    EXPECT_DOUBLE_EQ(pa.segments[i].speed_mps, pr.c_u_mps);
  }
}

// A vessel 20 x 8 m coming up from astern at 1.6 m/s over ground on the vehicle's own line,
// `gap_m` from its stern to the vehicle's position at now_s = 0: the overtaken encounter.
Problem overtaken(double gap_m) {
  Problem pr = crossing();
  pr.moving.clear();
  MovingObstacle v;
  v.shape = box(-gap_m - 20, -4, -gap_m, 4);
  v.velocity_mps = {1.6, 0.0};
  pr.moving.push_back(v);
  return pr;
}

// The oracle's least distance over the leg start -> end flown in `duration_s` from now_s.
double leg_min(const Problem& pr, const Point& end, double duration_s) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& o : pr.moving)
    best = std::min(best, sampled_min(o, pr.start, end, pr.now_s, pr.now_s + duration_s, 600));
  return best;
}

TEST(MovingPlanning, AVehicleTooNearAClosingVesselEvadesAsWellAsAnyHeading) {
  Problem pr = overtaken(6.0);  // inside its 10 m and closing: no leg from here keeps it
  Planner planner;
  const Plan p = planner.plan(pr);
  ASSERT_EQ(p.status, Status::kEscaping) << p.reason;
  EXPECT_TRUE(p.evasion);
  ASSERT_EQ(p.segments.size(), 1u);
  EXPECT_NE(p.reason.find("evading on course"), std::string::npos) << p.reason;
  const auto& s = p.segments.front();
  EXPECT_DOUBLE_EQ(s.travel_time_s, pr.moving_params.evade_horizon_s);
  // Stopping would be run down (the oracle, apart from the planner's geometry) ...
  const double h = pr.moving_params.evade_horizon_s;
  const Point drift(pr.c_v_mps * std::cos(pr.psi_c_rad) * h,
                    pr.c_v_mps * std::sin(pr.psi_c_rad) * h);
  EXPECT_LT(leg_min(pr, drift, h), 0.5);
  // ... the evasion does as well as the best of every whole degree at full speed, less the
  // tie and the 5 degree step, and turns aside rather than back.
  double best = 0;
  for (int deg = 0; deg < 360; ++deg) {
    const double psi = deg * M_PI / 180;
    const Point end(drift.x() + pr.c_u_mps * std::cos(psi) * h,
                    drift.y() + pr.c_u_mps * std::sin(psi) * h);
    best = std::max(best, leg_min(pr, end, h));
  }
  EXPECT_GT(best, 1.0);
  EXPECT_GE(leg_min(pr, s.end, h), best - pr.moving_params.evade_tie_m - 0.5);
  EXPECT_GT(leg_min(pr, s.end, h), leg_min(pr, drift, h) + 0.5);
  EXPECT_LT(std::abs(std::atan2(s.end.y(), s.end.x())), 100 * M_PI / 180);
  EXPECT_GT(std::abs(s.end.y()), 10.0);
}

TEST(MovingPlanning, AnEvasionKeepsItsSideFromOneCycleToTheNext) {
  Problem pr = overtaken(6.0);  // symmetric: east and west are equal
  Planner planner;
  const Plan first = planner.plan(pr);
  ASSERT_TRUE(first.evasion) << first.reason;
  for (int k = 1; k <= 10; ++k) {
    // The vehicle flew 1/15 s on; the vessel too.
    const double dt = 1.0 / 15;
    const auto& s0 = first.segments.front();
    const double f = k * dt / s0.travel_time_s;
    pr.start = Point(s0.start.x() + f * (s0.end.x() - s0.start.x()),
                     s0.start.y() + f * (s0.end.y() - s0.start.y()));
    pr.now_s = k * dt;
    const Plan p = planner.plan(pr);
    ASSERT_TRUE(p.evasion) << "cycle " << k << ": " << p.reason;
    EXPECT_GT(p.segments.front().end.y() * s0.end.y(), 0.0) << "cycle " << k;
  }
}

TEST(MovingPlanning, AnEvasionNeverComesNearerAStaticObstacleThanDc) {
  Problem pr = overtaken(6.0);
  // A wall 15 m to the east, 400 m long: east is shut, so the evasion goes west.
  pr.obstacles.push_back(box(-200, 15, 200, 17));
  pr.cb.push_back(box(-210, 5, 210, 27));
  Planner planner;
  const Plan p = planner.plan(pr);
  ASSERT_TRUE(p.evasion) << p.reason;
  ASSERT_EQ(p.segments.size(), 1u);
  EXPECT_LT(p.segments.front().end.y(), 0.0);
  EXPECT_TRUE(check_clearance(p, pr.obstacles, pr.clearance_m).ok);
}

TEST(MovingPlanning, NoEvasionWhenStoppingKeepsClear) {
  Problem pr = crossing();
  pr.moving.front().velocity_mps = {0.0, -1.2};  // it runs away to the west
  EXPECT_FALSE(evade(pr, FreeSpace(pr.cb)).has_value());
  // Against random vessels: an evasion is never worse than stopping, by the oracle.
  std::mt19937 rng(3636);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int evaded = 0;
  for (int k = 0; k < 500; ++k) {
    Problem q = overtaken(0.0);
    MovingObstacle& o = q.moving.front();
    const double cn = 40 * u(rng), ce = 40 * u(rng), dir = M_PI * u(rng);
    const double speed = 0.2 + 1.8 * (u(rng) + 1) / 2;
    o.shape = box(cn - 4, ce - 10, cn + 4, ce + 10);
    o.velocity_mps = {speed * std::cos(dir), speed * std::sin(dir)};
    const std::optional<Plan> e = evade(q, FreeSpace(q.cb));
    const double h = q.moving_params.evade_horizon_s;
    const Point drift(q.c_v_mps * std::cos(q.psi_c_rad) * h, q.c_v_mps * std::sin(q.psi_c_rad) * h);
    if (!e) {
      // Stopping keeps the required distance throughout.
      EXPECT_GE(leg_min(q, drift, h),
                required_distance(o, q.clearance_m, h, q.moving_params) - 1e-3)
          << "case " << k;
      continue;
    }
    if (e->segments.empty()) continue;  // stopping came off best
    ++evaded;
    EXPECT_GE(leg_min(q, e->segments.front().end, h),
              std::min(leg_min(q, drift, h) - q.moving_params.evade_tie_m,
                       required_distance(o, q.clearance_m, h, q.moving_params)) -
                  1e-2)
        << "case " << k;
  }
  EXPECT_GT(evaded, 50);
}

TEST(MovingPlanning, NoFirstLegTurnsAboutBesideAVessel) {
  // Heading north with a slower vessel 14 m to the west, the goal astern: turned on the spot,
  // the way back south keeps 14 m; a torpedo-type AUV turning about sweeps up to 2 R sideways.
  Problem pr = crossing();
  pr.goal = {-150, 0};
  pr.moving.clear();
  MovingObstacle v;
  v.shape = box(-10, -22, 10, -14);
  v.velocity_mps = {0.7, 0.0};
  pr.moving.push_back(v);
  Planner on_the_spot;
  const Plan back = on_the_spot.plan(pr);
  ASSERT_EQ(back.status, Status::kOk) << back.reason;
  const auto course = [](const Plan& p) {
    const auto& s = p.segments.front();
    return std::atan2(s.end.y() - s.start.y(), s.end.x() - s.start.x());
  };
  EXPECT_GT(std::abs(course(back)), M_PI / 2);
  pr.course_rad = 0.0;
  pr.turn_radius_m = 17.2;
  Planner turning;
  const Plan p = turning.plan(pr);
  ASSERT_EQ(p.status, Status::kOk) << p.reason;
  // It goes on first, and the leg keeps the margin with its turn's sweep (R (1 - cos delta)).
  const double delta = std::abs(course(p));
  EXPECT_LT(delta, M_PI / 2);
  EXPECT_GE(plan_min(p, v, pr.now_s), pr.clearance_m + pr.moving_params.plan_margin_m +
                                          pr.turn_radius_m * (1 - std::cos(delta)) - 1e-3);
  // Far from any vessel the turn costs nothing.
  pr.moving.front().shape = box(-10, -222, 10, -214);
  Planner far;
  const Plan free = far.plan(pr);
  ASSERT_EQ(free.status, Status::kOk) << free.reason;
  EXPECT_EQ(free.segments.size(), 1u);
}

TEST(MovingPlanning, PredictionsAreUsedAsFarAsTheHorizonOnly) {
  Problem pr = crossing();  // the vessel meets the straight line about 140 s on
  pr.moving_params.horizon_s = 60;
  Planner planner;
  const Plan p = planner.plan(pr);
  ASSERT_EQ(p.status, Status::kOk) << p.reason;
  ASSERT_EQ(p.segments.size(), 1u);  // straight on: nothing within 60 s
  const auto& s = p.segments.front();
  const double f = 60 / s.travel_time_s;
  const Point at60(s.start.x() + f * (s.end.x() - s.start.x()),
                   s.start.y() + f * (s.end.y() - s.start.y()));
  // The oracle: clear for the first 60 s, not after.
  EXPECT_GE(sampled_min(pr.moving[0], s.start, at60, 0, 60, 600), 10.0);
  EXPECT_LT(plan_min(p, pr.moving[0], 0), 10.0);
  EXPECT_TRUE(check_clearance(p, pr).ok);
  pr.moving_params.horizon_s = 200;
  Planner farther;
  EXPECT_GE(plan_min(farther.plan(pr), pr.moving[0], 0), 10.0 - 1e-3);
}

}  // namespace
}  // namespace taut::planning
