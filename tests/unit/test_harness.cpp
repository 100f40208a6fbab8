// The mission harness shared by `taut run` and `taut sim`: the outcome names and exit
// statuses, and the judge that reads how a leg ended from the vehicle's VehicleState.
#include <gtest/gtest.h>

#include "common/scenario/judge.hpp"
#include "common/scenario/mission.hpp"
#include "common/summaries/run_analysis.hpp"
#include "common/vehicle/velocity_triangle.hpp"
#include "tools/harness/mission_setup.hpp"
#include "tools/harness/simulation.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>

namespace taut::harness {
namespace {

TEST(Outcome, NamesRoundTripAndMapToTheDocumentedExitStatus) {
  const Outcome all[] = {Outcome::kGoalReached, Outcome::kCollision, Outcome::kTimeout,
                         Outcome::kInterrupted, Outcome::kFailed,    Outcome::kFailedToStart,
                         Outcome::kLeftGoal};
  for (const Outcome o : all) {
    const auto back = parse_outcome(to_string(o));
    ASSERT_TRUE(back.has_value()) << to_string(o);
    EXPECT_EQ(*back, o);
  }
  EXPECT_EQ(to_string(Outcome::kGoalReached), "goal_reached");
  EXPECT_EQ(to_string(Outcome::kFailedToStart), "failed_to_start");
  EXPECT_FALSE(parse_outcome("Goal_Reached").has_value());
  EXPECT_FALSE(parse_outcome("").has_value());
  EXPECT_EQ(exit_status(Outcome::kGoalReached), 0);
  EXPECT_EQ(exit_status(Outcome::kCollision), 3);
  EXPECT_EQ(exit_status(Outcome::kTimeout), 4);
  EXPECT_EQ(exit_status(Outcome::kInterrupted), 130);
  EXPECT_EQ(exit_status(Outcome::kFailed), 5);
  EXPECT_EQ(exit_status(Outcome::kFailedToStart), 5);
  EXPECT_EQ(exit_status(Outcome::kLeftGoal), 6);
}

msg::VehicleState state(double goal_stamp, double reached, double collided) {
  msg::VehicleState s;
  s.goal_stamp_s(goal_stamp);
  s.goal_reached_s(reached);
  s.collided_s(collided);
  return s;
}

TEST(MissionJudge, ReadsTheEndOfTheLegFromTheVehiclesVerdictOnTheTruth) {
  scenario::MissionParams p;
  p.goal_tolerance_m = 5;
  p.collision_distance_m = 0.8;
  // Still flying: no verdict.
  EXPECT_FALSE(judged(state(100, -1, -1), 100, p).has_value());
  // The goal reached, with the time it happened (not when the sample came).
  auto j = judged(state(100, 412.5, -1), 100, p);
  ASSERT_TRUE(j);
  EXPECT_EQ(j->outcome, Outcome::kGoalReached);
  EXPECT_EQ(j->at_s, 412.5);
  EXPECT_EQ(j->reason, "within 5 m of the goal");
  // A collision before the goal is a collision, whatever came after.
  j = judged(state(100, 420, 300), 100, p);
  ASSERT_TRUE(j);
  EXPECT_EQ(j->outcome, Outcome::kCollision);
  EXPECT_EQ(j->at_s, 300);
  EXPECT_EQ(j->reason, "the true position came within 0.8 m of a true obstacle");
  // A collision after the goal was reached does not undo it.
  j = judged(state(100, 400, 410), 100, p);
  ASSERT_TRUE(j);
  EXPECT_EQ(j->outcome, Outcome::kGoalReached);
  // A verdict on another MissionGoal (the last leg's) says nothing about this one.
  EXPECT_FALSE(judged(state(99, 400, -1), 100, p).has_value());
  // Out of time.
  const Judged t = timed_out(600, 700);
  EXPECT_EQ(t.outcome, Outcome::kTimeout);
  EXPECT_EQ(t.reason, "goal not reached after 600 s (sim)");
}

// The truth judge follows the vehicle after the goal: the largest true distance from it since
// it was first reached, which `taut sim --hold-s` judges the hold by.
TEST(MissionJudge, RecordsTheLargestDistanceFromTheGoalAfterReachingIt) {
  scenario::MissionJudge judge;
  judge.set_goal({0, 0}, 5);
  judge.check(20, 0, 1);
  EXPECT_FALSE(judge.hold_m().has_value());  // not reached: the approach does not count
  judge.check(4, 0, 2);
  ASSERT_TRUE(judge.hold_m().has_value());
  EXPECT_DOUBLE_EQ(*judge.hold_m(), 4);
  judge.check(0, 3, 3);
  EXPECT_DOUBLE_EQ(*judge.hold_m(), 4);
  judge.check(-6, 8, 4);
  EXPECT_DOUBLE_EQ(*judge.hold_m(), 10);
  EXPECT_DOUBLE_EQ(*judge.reached_s(), 2);
  judge.set_goal({100, 0}, 5);  // a new mission is judged afresh
  EXPECT_FALSE(judge.hold_m().has_value());
}

msg::VehicleState holding(double stamp, double reached, double collided, double hold_m) {
  msg::VehicleState s = state(100, reached, collided);
  s.header().stamp_s(stamp);
  s.goal_hold_m(hold_m);
  return s;
}

TEST(MissionJudge, AHoldFliesOnThenJudgesTheHoldDistance) {
  scenario::MissionParams p;
  p.goal_tolerance_m = 5;
  p.collision_distance_m = 0.8;
  EXPECT_FALSE(judged_hold(holding(300, -1, -1, -1), 100, p, 600).has_value());
  // Reached at 400: no verdict before 1000.
  EXPECT_FALSE(judged_hold(holding(999.9, 400, -1, 4.2), 100, p, 600).has_value());
  auto j = judged_hold(holding(1000, 400, -1, 4.2), 100, p, 600);
  ASSERT_TRUE(j);
  EXPECT_EQ(j->outcome, Outcome::kGoalReached);
  EXPECT_EQ(j->at_s, 1000);
  EXPECT_EQ(j->reason,
            "held within 4.20 m of the goal for 600 s after reaching it (goal tolerance 5 m)");
  j = judged_hold(holding(1000, 400, -1, 9.5), 100, p, 600);
  ASSERT_TRUE(j);
  EXPECT_EQ(j->outcome, Outcome::kLeftGoal);
  EXPECT_EQ(
      j->reason,
      "strayed up to 9.50 m from the goal within 600 s after reaching it (goal tolerance 5 m)");
  // A collision while holding ends the leg at once, as a collision.
  j = judged_hold(holding(700, 400, 650, 30), 100, p, 600);
  ASSERT_TRUE(j);
  EXPECT_EQ(j->outcome, Outcome::kCollision);
  EXPECT_EQ(j->at_s, 650);
}

// Issue 32, item 4: open water, 600 m north at 1.5 m/s under 0.5 m/s from 8 directions,
// flown by the whole chain (taut sim's nodes): each arrival within 1 % of eq. 6 over the
// 595 m to the goal disc. A mission that only reaches its goal arrives on the planned course;
// before the approach was gated on hold_station, 386 s were flown along the current against
// 297.5 s by eq. 6.
class OpenWater : public ::testing::TestWithParam<int> {};

TEST_P(OpenWater, ArrivalIsWithinOnePercentOfEq6) {
  {
    const int k = GetParam();
    scenario::Mission m;
    m.params.name = "open";
    m.params.speed_mps = 1.5;
    m.params.clearance_m = 10;
    m.params.goal_tolerance_m = 5;
    m.params.timeout_s = 900;
    m.params.current.speed_mps = 0.5;
    m.params.current.direction_deg = 45.0 * k;
    m.scenario.name = "open";
    m.scenario.start = {0, 0};
    m.scenario.goal = {600, 0};
    const SimResult r = simulate(m, SimOptions{});
    ASSERT_EQ(r.outcome, Outcome::kGoalReached) << k;
    const double flown = analysis::summarize_run(r.data, m).travel_time_s;
    const double eq6 = vehicle::travel_time(595.0, 1.5, 0.5, 45.0 * k * std::numbers::pi / 180.0);
    std::printf("[ measure ] current toward %3d deg: %.1f s flown, %.1f s by eq. 6 (%+.2f %%)\n",
                45 * k, flown, eq6, 100 * (flown / eq6 - 1));
    EXPECT_NEAR(flown / eq6, 1.0, 0.01) << "current toward " << 45 * k << " deg";
  }
}
// One direction of the current each (0, 45, ... 315 deg), so that ctest flies them side by side.
INSTANTIATE_TEST_SUITE_P(CurrentDirections, OpenWater, ::testing::Range(0, 8));

}  // namespace
}  // namespace taut::harness
