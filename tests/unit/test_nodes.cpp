// Component nodes without DDS (the logic the taut-* processes and `taut sim` share), and the
// shipped deploy/ files.
#include <gtest/gtest.h>

#include <filesystem>

#include "common/analysis/chain_latency.hpp"
#include "common/launch/system.hpp"
#include "common/runtime/schedule.hpp"
#include "common/scenario/mission.hpp"
#include "components/autopilot/autopilot_node.hpp"
#include "components/planner/planner_node.hpp"

namespace taut::components {
namespace {

msg::VehicleState state_at(double x, double y, double t) {
  msg::VehicleState s;
  s.header().stamp_s(t);
  s.nav().x_m(x);
  s.nav().y_m(y);
  s.truth().x_m(x);
  s.truth().y_m(y);
  return s;
}

msg::MissionGoal goal_to(double x, double y) {
  msg::MissionGoal g;
  g.goal_m().x(x);
  g.goal_m().y(y);
  g.goal_tolerance_m(5);
  g.desired_speed_mps(1.5);
  g.clearance_m(40);
  return g;
}

// Once the goal is reached the mission is complete: a vehicle that coasts out of the
// tolerance afterwards is not sent back; a new MissionGoal starts a new mission.
TEST(PlannerNode, GoalReachedIsLatchedUntilTheNextGoal) {
  PlannerNode node(PlannerComponentParams{});
  runtime::Status st;
  node.start(st);
  Provenance source;
  EXPECT_EQ(node.step(st, 0.0, source).status(), msg::PATH_NO_GOAL);
  node.on_goal(goal_to(100, 0));
  node.on_state(state_at(0, 0, 0.1));
  EXPECT_EQ(node.step(st, 0.1, source).status(), msg::PATH_OK);
  node.on_state(state_at(97, 0, 60));
  EXPECT_EQ(node.step(st, 60, source).status(), msg::PATH_GOAL_REACHED);
  node.on_state(state_at(115, 10, 70));  // coasted 18 m past
  const auto after = node.step(st, 70, source);
  EXPECT_EQ(after.status(), msg::PATH_GOAL_REACHED);
  EXPECT_EQ(after.desired_speed_mps(), 0.0);
  EXPECT_EQ(st.mode(), "GOAL_REACHED");
  node.on_goal(goal_to(300, 0));
  EXPECT_EQ(node.step(st, 71, source).status(), msg::PATH_OK);
}

msg::ObstacleMap map_of_ping(double ping_s, double stamp_s) {
  msg::ObstacleMap m;
  m.header().stamp_s(stamp_s);
  m.header().source_stamp_s(ping_s);
  m.header().nav_stamp_s(ping_s);
  m.map_version(1);
  m.clearance_m(10);
  return m;
}

// A path carries the ping of the map it was planned on, unchanged, and the stamp of the state
// it started from: the two ages are traced apart (before, the older of the two stood for both).
TEST(PlannerNode, PathCarriesTheMapsPingAndTheStatesStampApart) {
  PlannerNode node(PlannerComponentParams{});
  runtime::Status st;
  node.start(st);
  node.on_goal(goal_to(100, 0));
  node.on_state(state_at(0, 0, 10.05));
  Provenance from;
  auto before_map = node.step(st, 10.06, from);
  EXPECT_FALSE(from.ping_s) << "no map yet: derived from no ping";
  EXPECT_NE(before_map.reason().find("no ObstacleMap yet"), std::string::npos)
      << before_map.reason();
  node.on_map(map_of_ping(10.0, 10.01));
  const auto p = node.step(st, 10.07, from);
  EXPECT_EQ(p.status(), msg::PATH_OK);
  EXPECT_EQ(from.ping_s, 10.0);
  EXPECT_EQ(from.nav_s, 10.05);
  EXPECT_EQ(st.mode(), "OK");
  EXPECT_TRUE(p.reason().empty()) << p.reason();
  // The watchdog's step, on no fresh map: still planned, from the new pose, and it says why.
  node.on_state(state_at(1, 0, 10.5));
  const auto late = node.step(st, 10.5, from);
  EXPECT_EQ(late.status(), msg::PATH_OK);
  EXPECT_EQ(from.ping_s, 10.0);
  EXPECT_EQ(from.nav_s, 10.5);
  EXPECT_NE(late.reason().find("no ObstacleMap for 0.49 s"), std::string::npos) << late.reason();
  EXPECT_NE(st.mode().find("MAP_LATE"), std::string::npos) << st.mode();
  EXPECT_EQ(st.counter("map_late_cycles"), 1u);
}

msg::VehicleState moving_state(double t) {
  msg::VehicleState s = state_at(0, 0, t);
  s.u_mps(1.5);
  return s;
}

msg::PlannedPath path_of_ping(double ping_s, double stamp_s) {
  msg::PlannedPath p;
  p.header().stamp_s(stamp_s);
  p.header().source_stamp_s(ping_s);
  p.status(msg::PATH_OK);
  p.desired_speed_mps(1.5);
  p.map_version(3);
  return p;
}

// The reaction is measured once per ping, on the first command that steers by it; later
// commands on the same path only age.
TEST(AutopilotNode, ReactionOncePerPingThenTheCommandsAge) {
  AutopilotNode node(AutopilotComponentParams{});
  runtime::Status st;
  node.start(st);
  node.on_state(moving_state(1.0));
  Provenance from;
  for (const double ping : {1.0, 1.0667}) {
    const double t = ping + 0.003;
    node.on_path(path_of_ping(ping, ping + 0.002), t);
    // resume_after_paths fresh paths before tracking
    for (int i = 0; i < 3; ++i) node.on_path(path_of_ping(ping, ping + 0.002), t);
    node.on_state(moving_state(t - 0.001));
    node.step(st, t, from);
    ASSERT_EQ(node.mode(), control::Mode::kTracking);
    EXPECT_EQ(from.ping_s, ping);
    EXPECT_EQ(from.nav_s, t - 0.001);
    node.published(st, t + 0.0005, from, ping + 0.002);
    node.on_state(moving_state(t + 0.02));
    node.step(st, t + 0.021, from);
    node.published(st, t + 0.021, from, -1.0);
  }
  std::map<std::string, runtime::Status::LatencyStats> l;
  for (const auto& x : st.latencies()) l[x.name] = x;
  EXPECT_EQ(l["reaction"].count, 2u);
  EXPECT_NEAR(l["reaction"].max_s, 0.0035, 1e-9);
  EXPECT_EQ(l["hop"].count, 2u);
  EXPECT_NEAR(l["hop"].max_s, 0.0015, 1e-9);
  EXPECT_EQ(l["ping_age"].count, 4u);
  EXPECT_NEAR(l["ping_age"].max_s, 0.024, 1e-9);
  EXPECT_EQ(l["nav_age"].count, 4u);
}

}  // namespace
}  // namespace taut::components

namespace taut::runtime {
namespace {

// Periodic: every period from the start, skipping ticks it fell behind on.
TEST(CycleTimer, PeriodicTicksWithoutDriftAndSkipsWhenBehind) {
  CycleTimer t({10.0, false}, 0.0);
  EXPECT_TRUE(t.due(0.0));
  t.ran(0.0, Wake::kRate, true);
  EXPECT_NEAR(t.next_s(), 0.1, 1e-12);
  t.ran(0.1, Wake::kInput, true);  // no trigger schedule: inputs do not move the rate
  EXPECT_NEAR(t.next_s(), 0.1, 1e-12);
  t.ran(0.1, Wake::kRate, true);
  t.ran(0.55, Wake::kRate, true);  // ran late, past the 0.3 tick
  EXPECT_NEAR(t.next_s(), 0.65, 1e-12);
}

// On input with a rate floor: inputs hold the timer off by 1.5 periods; silent inputs leave
// the rate, which then ticks at the period until the next input.
TEST(CycleTimer, TriggeredTheRateIsAWatchdog) {
  CycleTimer t({15.0, true}, 0.0);
  const double period = 1.0 / 15.0;
  t.ran(0.0, Wake::kInput, true);
  EXPECT_NEAR(t.next_s(), 1.5 * period, 1e-12);
  t.ran(0.07, Wake::kInput, true);  // maps at 15 Hz with jitter: never a periodic cycle
  EXPECT_FALSE(t.due(0.07 + period * 1.4));
  t.ran(0.08, Wake::kInput, false);  // a wake that found nothing holds nothing off
  EXPECT_TRUE(t.due(0.07 + period * 1.5));
  t.ran(0.07 + 1.5 * period, Wake::kRate, false);  // the sonar went silent
  EXPECT_NEAR(t.next_s(), 0.07 + 2.5 * period, 1e-12);
  t.ran(0.07 + 2.5 * period, Wake::kRate, true);  // a map came as the watchdog woke
  EXPECT_NEAR(t.next_s(), 0.07 + 4.0 * period, 1e-12);
  CycleTimer none({0.0, true}, 0.0);
  EXPECT_FALSE(none.due(1e9));
}

}  // namespace
}  // namespace taut::runtime

namespace taut::analysis {
namespace {

// Each ping is followed down the chain by its stamp: the first map, path and command derived
// from it. A ping whose map no path used has hops up to the map and no reaction.
TEST(ChainLatency, TracesEachPingByItsStamp) {
  const std::vector<double> pings{1.0, 2.0, 3.0, 9.0};
  const std::vector<Stamped> maps{{1.002, 1.0}, {2.003, 2.0}, {3.001, 3.0}};
  const std::vector<Stamped> paths{{1.004, 1.0}, {1.05, 1.0}, {3.002, 3.0}};
  const std::vector<Stamped> commands{{1.0045, 1.0}, {1.03, 1.0}, {1.051, 1.0}, {3.0031, 3.0}};
  const ChainLatency c = trace_chain(pings, maps, paths, commands, 0.5, 5.0);
  EXPECT_EQ(c.pings, 3u);  // 9.0 is past the window
  ASSERT_EQ(c.ping_to_map_s.size(), 3u);
  EXPECT_NEAR(c.ping_to_map_s[1], 0.003, 1e-12);
  ASSERT_EQ(c.reaction_s.size(), 2u);
  EXPECT_NEAR(c.reaction_s[0], 0.0045, 1e-12);
  EXPECT_NEAR(c.map_to_path_s[0], 0.002, 1e-12);
  EXPECT_NEAR(c.path_to_command_s[0], 0.0005, 1e-12);
  EXPECT_NEAR(c.reaction_s[1], 0.0031, 1e-12);
}

}  // namespace
}  // namespace taut::analysis

// Every shipped system description and mission loads, and each system's machines expand to
// their processes.
namespace taut {
namespace {
TEST(ShippedFiles, SystemsAndMissionsLoad) {
  namespace fs = std::filesystem;
  int systems = 0, missions = 0;
  for (const auto& e : fs::directory_iterator(std::string(TAUT_SOURCE_DIR) + "/deploy/systems")) {
    const auto s = launch::load_system(e.path().string());
    for (const auto& m : s.params.machines) {
      launch::LaunchOptions o;
      o.machine = m.name;
      EXPECT_EQ(launch::machine_children(s, o).size(),
                m.components.size() + (s.params.discovery.mode == "server" &&
                                               s.params.discovery.server_machine == m.name
                                           ? 1u
                                           : 0u))
          << e.path();
    }
    ++systems;
  }
  for (const auto& e : fs::directory_iterator(std::string(TAUT_SOURCE_DIR) + "/deploy/missions")) {
    const auto m = scenario::load_mission(e.path().string());
    EXPECT_FALSE(m.scenario.name.empty()) << e.path();
    ++missions;
  }
  EXPECT_GE(systems, 2);
  EXPECT_GE(missions, 7);
}
}  // namespace
}  // namespace taut
