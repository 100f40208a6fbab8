// taut-planner as a real process over DDS: NO_GOAL before a MissionGoal; then a path around a
// C-obstacle from the ObstacleMap, with psi_d, cost and graph size; NO_PATH with a reason
// when the goal moves inside it. One path per map, carrying the map's ping; with the maps
// stopped, paths at 15 Hz that say why.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <thread>

#include "common/clock/clock.hpp"
#include "common/dds/reader.hpp"
#include "common/dds/writer.hpp"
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
}

// The test as the vehicle (VehicleState at 20 Hz) and the modeller (ObstacleMap at 15 Hz,
// each with its own ping stamp). The watchdog plans 1.5 periods after the last map: at warp
// 0.5 a map must come 33 ms of sim time (66 ms of wall) behind its schedule for it to step in,
// so it stays out of the first part.
TEST(PlannerProcess, OnePathPerMapCarryingItsPingAndPlansOnWhenMapsStop) {
  constexpr double kWarp = 0.5;
  const int domain = test::private_domain(25);
  const double epoch = test::epoch_now();
  const runtime::Clock clock(kWarp, epoch);
  auto participant = test::test_participant(domain, kWarp);
  dds::Writer<msg::VehicleState> states(*participant, dds::topics::kVehicleState);
  dds::Writer<msg::ObstacleMap> maps(*participant, dds::topics::kObstacleMap);
  dds::Writer<msg::MissionGoal> goals(*participant, dds::topics::kMissionGoal);
  dds::Reader<msg::PlannedPath> paths(*participant, dds::topics::kPlannedPath);
  Process planner({test::bin("taut-planner"), "--domain", std::to_string(domain), "--warp",
                   std::to_string(kWarp), "--epoch", std::to_string(epoch)});
  msg::MissionGoal goal;
  goal.mission_id("test");
  goal.goal_m().x(300);
  goal.goal_tolerance_m(5);
  goal.desired_speed_mps(1.5);
  goal.clearance_m(40);
  goals.write(goal, clock.now(), clock.now(), clock.now());
  msg::VehicleState st;
  msg::ObstacleMap map;
  map.map_version(1);
  std::vector<msg::PlannedPath> got;
  std::vector<double> pings, state_stamps;
  std::map<double, double> map_stamps;  // ping -> the map's stamp
  // Feeds states at 20 Hz, and maps at 15 Hz while `mapping`, for `seconds` (sim) or until
  // `done`.
  double next_state = clock.now(), next_map = clock.now();
  auto feed = [&](double seconds, bool mapping, const auto& done) {
    const double until = clock.now() + seconds;
    while (clock.now() < until) {
      const double now = clock.now();
      if (now >= next_state) {
        states.write(st, now, now, now);
        state_stamps.push_back(now);
        next_state += 0.05;
        if (next_state < now) next_state = now + 0.05;
      }
      if (mapping && now >= next_map) {
        const double ping = now - 0.01;  // the sonar pinged 10 ms before the map was made
        maps.write(map, now, ping, ping);
        pings.push_back(ping);
        map_stamps[ping] = now;
        next_map += 1.0 / 15.0;
        if (next_map < now) next_map = now + 1.0 / 15.0;  // after a stall: no burst of maps
      }
      paths.take(got, now);
      if (done()) return true;
      std::this_thread::sleep_until(
          clock.to_wall(std::min(next_state, mapping ? next_map : next_state)));
    }
    return false;
  };
  // Planning on maps: wait for a path planned on one, then count from there.
  ASSERT_TRUE(feed(20.0, true, [&] {
    return !got.empty() && got.back().status() == msg::PATH_OK && got.back().map_version() == 1;
  })) << planner.err();
  const std::size_t first_ping = pings.size();
  got.clear();
  feed(5.0, true, [] { return false; });
  const double last_ping = pings.back();
  ASSERT_TRUE(feed(1.0, false, [&] {
    return !got.empty() && got.back().header().source_stamp_s() == last_ping;
  })) << "no path for the last map";
  std::map<double, int> paths_of_ping;
  double slowest = 0;
  for (const auto& p : got) {
    const double ping = p.header().source_stamp_s();
    ++paths_of_ping[ping];
    // Planned on the map's arrival: within a quarter period of it (a planner on a 15 Hz
    // tick waits 33 ms on average).
    if (map_stamps.count(ping))
      slowest = std::max(slowest, p.header().stamp_s() - map_stamps[ping]);
    // The state it planned from is traced apart from the ping: one the test wrote.
    EXPECT_TRUE(std::find(state_stamps.begin(), state_stamps.end(), p.header().nav_stamp_s()) !=
                state_stamps.end())
        << p.header().nav_stamp_s();
    EXPECT_NE(p.header().nav_stamp_s(), p.header().source_stamp_s());
  }
  int missing = 0, repeated = 0;
  for (std::size_t i = first_ping; i < pings.size(); ++i) {
    const int n = paths_of_ping[pings[i]];
    missing += n == 0;
    repeated += n > 1;
  }
  std::printf(
      "[ measure ] %zu maps, %zu paths: %d maps without a path, %d with more than one; "
      "slowest map to path %.1f ms (sim)\n",
      pings.size() - first_ping, got.size(), missing, repeated, slowest * 1e3);
  EXPECT_LT(slowest, 0.25 / 15.0);
  EXPECT_EQ(missing, 0);
  EXPECT_EQ(repeated, 0);
  for (const auto& [ping, n] : paths_of_ping) {
    EXPECT_TRUE(std::find(pings.begin(), pings.end(), ping) != pings.end())
        << n << " paths from no map's ping: " << ping;
  }

  // The sonar goes silent: the planner plans on at 15 Hz from the vehicle's motion, through
  // the last map, and says so.
  got.clear();
  const double stopped = clock.now();
  feed(3.0, false, [] { return false; });
  std::vector<msg::PlannedPath> late;
  for (const auto& p : got) {
    if (p.header().stamp_s() > stopped + 0.2) late.push_back(p);
  }
  ASSERT_GE(late.size(), 2u) << planner.err();
  const double t0 = late.front().header().stamp_s(), t1 = late.back().header().stamp_s();
  const double rate = static_cast<double>(late.size() - 1) / (t1 - t0);
  std::printf("[ measure ] maps stopped: %zu paths at %.2f Hz (sim)\n", late.size(), rate);
  EXPECT_NEAR(rate, 15.0, 0.3);
  for (const auto& p : late) {
    EXPECT_EQ(p.status(), msg::PATH_OK);
    EXPECT_EQ(p.header().source_stamp_s(), last_ping);
    EXPECT_NE(p.reason().find("no ObstacleMap for"), std::string::npos) << p.reason();
  }
  EXPECT_GT(late.back().header().nav_stamp_s(), late.front().header().nav_stamp_s())
      << "planned from the vehicle's motion";
}

}  // namespace
}  // namespace taut
