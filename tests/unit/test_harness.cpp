// The mission harness shared by `taut run` and `taut sim`: the outcome names and exit
// statuses, and the judge that reads how a leg ended from the vehicle's VehicleState.
#include <gtest/gtest.h>

#include "common/scenario/mission.hpp"
#include "tools/harness/mission_setup.hpp"

namespace taut::harness {
namespace {

TEST(Outcome, NamesRoundTripAndMapToTheDocumentedExitStatus) {
  const Outcome all[] = {Outcome::kGoalReached, Outcome::kCollision, Outcome::kTimeout,
                         Outcome::kInterrupted, Outcome::kFailed,    Outcome::kFailedToStart};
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

}  // namespace
}  // namespace taut::harness
