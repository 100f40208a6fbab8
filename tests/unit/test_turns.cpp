// Paths the vehicle can fly (common/planning/turns.hpp): the speed and course that make the
// turns of a plan fit within the clearance at R = u / r_max.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/planning/turns.hpp"

namespace taut {
namespace {
using geometry::Point;
constexpr double kPi = std::numbers::pi;

planning::Segment segment(Point a, Point b) {
  planning::Segment s;
  s.start = a;
  s.end = b;
  s.length_m = std::hypot(b.x() - a.x(), b.y() - a.y());
  return s;
}

planning::Plan plan_through(const std::vector<Point>& pts) {
  planning::Plan p;
  p.status = planning::Status::kOk;
  for (std::size_t i = 0; i + 1 < pts.size(); ++i)
    p.segments.push_back(segment(pts[i], pts[i + 1]));
  p.first_heading_rad = std::atan2(pts[1].y() - pts[0].y(), pts[1].x() - pts[0].x());
  return p;
}

geometry::Polygon box(double x0, double y0, double x1, double y1) {
  return geometry::make_polygon({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}});
}

// A bay 30 m wide in C-space (walls grown by d_c at y <= -15 and y >= 15) closed 40 m
// ahead; the vehicle heads north at (0, 0) and the path turns back south.
planning::Problem bay(double half_width) {
  planning::Problem pr;
  pr.start = Point(0, 0);
  pr.goal = Point(-200, 0);
  pr.cb.push_back(box(-100, -60, 40, -half_width));
  pr.cb.push_back(box(-100, half_width, 40, 60));
  pr.cb.push_back(box(40, -60, 80, 60));
  pr.c_u_mps = 1.5;
  return pr;
}

TEST(Turns, OpenWaterIsFlownAtTheMissionsSpeed) {
  planning::Problem pr;
  pr.start = Point(0, 0);
  const auto plan = plan_through({{0, 0}, {-100, 0}});
  const auto c = planning::fly_turns(plan, pr, 0.0, 1.5, planning::TurnLimits{});
  EXPECT_DOUBLE_EQ(c.speed_mps, 1.5);
  EXPECT_FALSE(c.holding);
  EXPECT_FALSE(c.long_way);
  EXPECT_TRUE(c.note.empty()) << c.note;
  EXPECT_NEAR(c.course_rad, kPi, 1e-9);
}

TEST(Turns, AReversalInABaySlowsOnCourseFirstThenTurnsSlowly) {
  const auto pr = bay(15.0);
  const auto plan = plan_through({{0, 0}, {-100, 0}});
  planning::TurnLimits lim;
  // At 1.5 m/s the reversal needs 2 R = 34 m of the 30; at 0.6 m/s 14 m.
  const auto fast = planning::fly_turns(plan, pr, 0.0, 1.5, lim);
  EXPECT_TRUE(fast.holding) << fast.note;
  EXPECT_NEAR(fast.course_rad, 0.0, 1e-9) << "the course is held while slowing";
  EXPECT_LT(fast.speed_mps, 1.0);
  EXPECT_GE(fast.speed_mps, lim.min_speed_mps);
  EXPECT_NE(fast.note.find("slowing"), std::string::npos) << fast.note;
  // Once slow, the turn is asked for, at a speed that fits from here.
  const auto slow = planning::fly_turns(plan, pr, 0.0, fast.speed_mps, lim);
  EXPECT_FALSE(slow.holding) << slow.note;
  EXPECT_NEAR(std::abs(slow.course_rad), kPi, 1e-9);
  EXPECT_GE(slow.speed_mps, fast.speed_mps - 1e-9);
  EXPECT_LT(slow.speed_mps, 1.0);
}

TEST(Turns, NoRoomAheadToSlowMeansTurningNowAtTheSlowestSpeed) {
  auto pr = bay(15.0);
  pr.cb[2] = box(14, -60, 80, 60);  // the back wall's C-obstacle 14 m ahead
  const auto plan = plan_through({{0, 0}, {-100, 0}});
  const auto c = planning::fly_turns(plan, pr, 0.0, 1.5, planning::TurnLimits{});
  EXPECT_FALSE(c.holding) << c.note;
  EXPECT_NEAR(std::abs(c.course_rad), kPi, 1e-9);
  EXPECT_LT(c.speed_mps, 1.0);
}

TEST(Turns, ATurnThatFitsOnlyTheLongWayIsAskedForAsAQuarterTurnThatWay) {
  // The path back south-south-east: a 170 deg turn to starboard, where a C-obstacle lies
  // 3 m off; to port there is room.
  planning::Problem pr;
  pr.start = Point(0, 0);
  pr.c_u_mps = 1.5;
  pr.cb.push_back(box(-100, 3, 100, 60));
  const double back = kPi - 10.0 * kPi / 180.0;
  const auto plan = plan_through({{0, 0}, {100 * std::cos(back), 100 * std::sin(back)}});
  const auto c = planning::fly_turns(plan, pr, 0.0, 0.6, planning::TurnLimits{});
  EXPECT_TRUE(c.long_way) << c.note;
  EXPECT_NEAR(c.course_rad, -kPi / 2, 1e-9) << "a quarter turn to port";
}

// Issue 32 (Fig. 5's wall, seed 2): a reversal asked for while the vehicle heads toward a
// C-obstacle 2 m off, where neither way fits. The short way turned into it and the vehicle
// came 1.86 m inside d_c; the way that reaches less deep is turned, here away from it.
TEST(Turns, WhenNeitherWayFitsTheTurnIsMadeTheWayThatReachesLessDeep) {
  planning::Problem pr;
  pr.start = Point(0, 0);
  pr.c_u_mps = 1.5;
  pr.cb.push_back(box(2, -200, 60, 200));             // 2 m ahead (north), across the way
  pr.cb.push_back(box(-60, 6, 60, 60));               // and 6 m to starboard (east)
  const double heading = 35.0 * kPi / 180.0;          // north-east, toward both
  const double back = heading - 150.0 * kPi / 180.0;  // shorter to port: turning into the wall
  const auto plan = plan_through({{0, 0}, {100 * std::cos(back), 100 * std::sin(back)}});
  const auto c = planning::fly_turns(plan, pr, heading, 0.8, planning::TurnLimits{});
  EXPECT_FALSE(c.fits);
  EXPECT_NE(c.note.find("either way"), std::string::npos) << c.note;
  // Whichever way it turns, it is the one the note says reaches less deep.
  const auto into = c.note.find("m into the C-obstacles; ");
  ASSERT_NE(into, std::string::npos) << c.note;
  const double chosen = std::stod(c.note.substr(c.note.rfind('(', into) + 1));
  const double other = std::stod(c.note.substr(into + 24));
  EXPECT_LE(chosen, other) << c.note;
  EXPECT_TRUE(c.long_way) << c.note;
  EXPECT_NEAR(c.course_rad, heading + kPi / 2, 1e-9) << "a quarter turn to starboard";
}

// Issue 32 (Fig. 5's wall): the autopilot turns its heading the shorter way to the heading
// that makes good the course asked (eq. 7). Under a current that can be the other way from
// the turn chosen: then the course asked is a quarter turn the chosen way, until the rest of
// the turn is the shorter way for the heading too.
TEST(Turns, UnderACurrentTheTurnChosenIsAskedAQuarterAtATime) {
  planning::Problem pr;
  pr.start = Point(0, 0);
  pr.c_u_mps = 1.5;
  pr.cb.push_back(box(4, -200, 60, 200));   // 4 m ahead (north), across the way
  pr.cb.push_back(box(-60, -200, 60, -2));  // and 2 m to port (west): the long way is deeper
  const double back = 170.0 * kPi / 180.0;  // a reversal, shorter to starboard
  const auto plan = plan_through({{0, 0}, {100 * std::cos(back), 100 * std::sin(back)}});
  const auto still = planning::fly_turns(plan, pr, 0.0, 0.8, planning::TurnLimits{});
  ASSERT_FALSE(still.fits) << still.note;
  ASSERT_FALSE(still.long_way) << still.note;
  EXPECT_EQ(still.note.find("quarter turn"), std::string::npos) << still.note;
  // 0.15 m/s toward the south-east: at 0.6 m/s the heading that makes good the course now is
  // about -10 deg and the one for 170 deg about 178 deg, 188 deg to starboard: the heading's
  // shorter way is to port, though the turn chosen is to starboard.
  pr.c_v_mps = 0.15;
  pr.psi_c_rad = 0.75 * kPi;
  const auto c = planning::fly_turns(plan, pr, 0.0, 0.8, planning::TurnLimits{});
  ASSERT_FALSE(c.long_way) << c.note;
  EXPECT_NE(c.note.find("a quarter turn at a time"), std::string::npos) << c.note;
  EXPECT_NEAR(c.course_rad, kPi / 2, 1e-9) << "a quarter turn to starboard: " << c.note;
}

TEST(Turns, ATightCornerAheadLowersTheSpeedNowByTheCoastingLaw) {
  // North 3 m, then a right angle east, with a C-obstacle 15 m past the corner: the turn
  // fits at about 0.97 m/s (the lag's run 4 u plus R = u / r_max = 11.5 u within 15 m), so
  // the vehicle must be below 0.97 exp(3 / 19.4) = 1.13 m/s now.
  planning::Problem pr;
  pr.start = Point(0, 0);
  pr.c_u_mps = 1.5;
  pr.cb.push_back(box(18, -50, 60, 200));
  const auto plan = plan_through({{0, 0}, {3, 0}, {3, 100}});
  planning::TurnLimits lim;
  const auto c = planning::fly_turns(plan, pr, 0.0, 1.5, lim);
  EXPECT_LT(c.speed_mps, 1.18) << c.note;
  EXPECT_GT(c.speed_mps, 1.0) << c.note;
  EXPECT_FALSE(c.holding);
  EXPECT_NEAR(c.course_rad, 0.0, 1e-9);
  // The same corner beyond the coasting reach (19.4 ln(1.5 / 0.6) = 17.8 m) does not bind.
  planning::Problem far = pr;
  far.cb = {box(55, -50, 90, 200)};
  EXPECT_DOUBLE_EQ(
      planning::fly_turns(plan_through({{0, 0}, {40, 0}, {40, 100}}), far, 0.0, 1.5, lim).speed_mps,
      1.5);
}

TEST(Turns, AChainOfSmallCornersIsOneTurn) {
  // A reversal drawn as a C-obstacle's rounded cap: eight corners of 22.5 deg, 2 m apart, in
  // a bay 26 m wide. Each corner alone fits at 1.5 m/s; the reversal they make does not.
  planning::Problem pr = bay(13.0);
  pr.cb[0] = box(-100, -60, 40, -8);
  pr.cb[1] = box(-100, 18, 40, 60);
  std::vector<Point> pts{{0, 0}};
  for (int i = 0; i <= 8; ++i) {
    const double a = kPi * i / 8.0;
    pts.emplace_back(5 + 5 * std::sin(a), 5 - 5 * std::cos(a));
  }
  pts.emplace_back(-100, 10);
  const auto c = planning::fly_turns(plan_through(pts), pr, 0.0, 1.5, planning::TurnLimits{});
  // Alone, each 22.5 deg corner fits at 1.5 m/s (6 m of lag run, 6.5 m of arc, 1.5 m aside).
  EXPECT_LT(c.speed_mps, 1.2) << c.note;
}

TEST(Turns, UnderACurrentTheTurnIsFlownFromTheHeadingThatMakesGoodTheCourse) {
  // The corner ahead as in the coasting test, under a 0.5 m/s current from the east (toward
  // the west, away from the wall): it fits faster than in still water, and the still-water
  // answer is not returned.
  planning::Problem pr;
  pr.start = Point(0, 0);
  pr.c_u_mps = 1.5;
  pr.cb.push_back(box(18, -50, 60, 200));
  const auto plan = plan_through({{0, 0}, {3, 0}, {3, 100}});
  const double still = planning::fly_turns(plan, pr, 0.0, 1.5, planning::TurnLimits{}).speed_mps;
  pr.c_v_mps = 0.5;
  pr.psi_c_rad = kPi;  // toward the south: away from the wall ahead
  const double away = planning::fly_turns(plan, pr, 0.0, 1.5, planning::TurnLimits{}).speed_mps;
  pr.psi_c_rad = 0.0;  // toward the north: onto the wall
  const double onto = planning::fly_turns(plan, pr, 0.0, 1.5, planning::TurnLimits{}).speed_mps;
  std::printf("[ measure ] corner speed: still %.2f, current away %.2f, onto %.2f m/s\n", still,
              away, onto);
  EXPECT_GT(away, still);
  EXPECT_LT(onto, still);
}

TEST(Turns, DepthInsideTheCObstaclesIsTheDistanceToTheirBoundary) {
  geometry::MultiPolygon cb{box(0, 0, 10, 10)};
  EXPECT_NEAR(planning::depth_in(cb, Point(5, 2)), 2.0, 1e-12);
  EXPECT_NEAR(planning::depth_in(cb, Point(-1, 5)), 0.0, 1e-12);
}

}  // namespace
}  // namespace taut
