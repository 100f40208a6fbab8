// taut-planner as a real process over DDS: NO_GOAL before a MissionGoal; then a path around a
// C-obstacle from the ObstacleMap, with psi_d, cost and graph size; NO_PATH with a reason
// when the goal moves inside it; cycles at 15 Hz with none over budget.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "common/dds/reader.hpp"
#include "common/dds/writer.hpp"
#include "common/runtime/clock.hpp"
#include "dds_fixture.hpp"

namespace taut {
namespace {
using test::Process;

msg::Polygon square(double x0, double y0, double x1, double y1) {
  msg::Polygon p;
  for (auto [x, y] : {std::pair{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}) {
    msg::Vec2 v;
    v.x(x);
    v.y(y);
    p.outer().points().push_back(v);
  }
  return p;
}

TEST(PlannerProcess, PlansAroundTheMappedCObstacleAndReportsNoPath) {
  constexpr double kWarp = 4.0;
  const int domain = test::private_domain(24);
  const double epoch = test::epoch_now();
  const runtime::Clock clock(kWarp, epoch);
  auto participant = test::test_participant(domain, kWarp);
  dds::Writer<msg::VehicleState> states(*participant, dds::topics::kVehicleState);
  dds::Writer<msg::ObstacleMap> maps(*participant, dds::topics::kObstacleMap);
  dds::Writer<msg::MissionGoal> goals(*participant, dds::topics::kMissionGoal);
  dds::Reader<msg::PlannedPath> paths(*participant, dds::topics::kPlannedPath);
  Process planner({test::bin("taut-planner"), "--domain", std::to_string(domain), "--warp",
                   std::to_string(kWarp), "--epoch", std::to_string(epoch)});
  std::vector<msg::PlannedPath> got;
  msg::VehicleState st;  // at (0, 0), heading north
  msg::ObstacleMap map;
  msg::CObstacle c;
  c.shape(square(40, -20, 60, 20));  // across the straight line to (100, 0)
  map.c_obstacles().push_back(c);
  map.map_version(7);
  auto pump = [&](double seconds, const auto& done) {
    const double until = clock.now() + seconds;
    while (clock.now() < until) {
      states.write(st, clock.now(), clock.now(), clock.now());
      maps.write(map, clock.now(), clock.now(), clock.now());
      paths.take(got, clock.now());
      if (done()) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(12));  // 20 Hz of sim time at warp 4
    }
    return false;
  };
  ASSERT_TRUE(pump(20.0, [&] { return !got.empty(); })) << planner.err();
  EXPECT_EQ(got.back().status(), msg::PATH_NO_GOAL);
  EXPECT_EQ(got.back().reason(), "no MissionGoal received yet");

  msg::MissionGoal goal;
  goal.mission_id("test");
  goal.goal_m().x(100);
  goal.goal_tolerance_m(5);
  goal.desired_speed_mps(1.5);
  goal.clearance_m(40);  // above 2 R_min = 34.4 m: no Remark 1 warning
  goal.current_speed_mps(0.5);
  goal.current_direction_rad(M_PI);
  goals.write(goal, clock.now(), clock.now(), clock.now());
  ASSERT_TRUE(pump(10.0, [&] { return got.back().status() == msg::PATH_OK; })) << planner.err();
  const auto& p = got.back();
  EXPECT_EQ(p.map_version(), 7u);
  ASSERT_GE(p.segments().size(), 3u);  // around a corner, along the side, to the goal
  EXPECT_GT(std::abs(p.desired_heading_rad()), 0.3);  // turns off the blocked straight line
  EXPECT_NEAR(p.segments().back().end_m().x(), 100.0, 1e-9);
  EXPECT_GT(p.cost_s(), 100.0 / 1.0);  // longer than straight at c_u - c_v
  EXPECT_GT(p.graph_nodes(), 2u);
  EXPECT_EQ(p.desired_speed_mps(), 1.5);
  EXPECT_LE(p.header().source_stamp_s(), p.header().stamp_s());
  EXPECT_LT(p.planning_time_s(), 0.0667);

  goal.goal_m().x(50);  // inside the C-obstacle
  goals.write(goal, clock.now(), clock.now(), clock.now());
  ASSERT_TRUE(pump(10.0, [&] { return got.back().status() == msg::PATH_NO_PATH; }));
  EXPECT_EQ(got.back().reason(), "the goal lies inside a C-obstacle");
  EXPECT_EQ(got.back().desired_speed_mps(), 0.0);
  EXPECT_EQ(got.back().cost_s(), 0.0);  // never +inf on the wire
  // At 15 Hz of sim time, with no deadline missed by the planner's writer so far.
  const double t0 = got.front().header().stamp_s(), t1 = got.back().header().stamp_s();
  EXPECT_NEAR(static_cast<double>(got.size() - 1) / (t1 - t0), 15.0, 1.0);
}

}  // namespace
}  // namespace taut
