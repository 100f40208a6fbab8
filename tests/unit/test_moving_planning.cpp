// Planning against where moving obstacles will be (issue 36, part 3), held to an independent
// check: the vehicle's position and each obstacle's are sampled at many instants along the
// plan's own timeline, apart from the relative-motion geometry the planner uses.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "common/planning/clearance_guard.hpp"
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

}  // namespace
}  // namespace taut::planning
