// Component nodes without DDS (the logic the taut-* processes and `taut sim` share), and the
// shipped deploy/ files.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <string_view>

#include "common/analysis/chain_latency.hpp"
#include "common/launch/system.hpp"
#include "common/scenario/mission.hpp"
#include "common/status/schedule.hpp"
#include "common/util/data_path.hpp"
#include "components/autopilot/autopilot_node.hpp"
#include "components/common/polygon_msgs.hpp"
#include "components/modeller/modeller_node.hpp"
#include "components/planner/conversions.hpp"
#include "components/planner/planner_node.hpp"
#include "tests/support/msg_polygon.hpp"
#include "tests/support/process.hpp"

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

// The paper's own d_c (10 m, below 2 R_min at 1.5 m/s) is a deliberate setting: a Health note,
// with the mode left to say what the planner is doing; a goal that meets Remark 1 drops it.
TEST(PlannerNode, Remark1IsANoteNotAMode) {
  PlannerNode node(PlannerComponentParams{});
  runtime::Status st;
  node.start(st);
  std::vector<std::string> warnings;
  runtime::set_warning_sink([&](const std::string& w) { warnings.push_back(w); });
  msg::MissionGoal paper = goal_to(100, 0);
  paper.clearance_m(10);
  node.on_goal(paper);
  runtime::set_warning_sink(nullptr);
  node.on_state(state_at(0, 0, 0.1));
  Provenance source;
  EXPECT_EQ(node.step(st, 0.1, source).status(), msg::PATH_OK);
  EXPECT_EQ(st.mode(), "OK");
  ASSERT_EQ(st.notes().size(), 1u);
  EXPECT_NE(st.notes()[0].find("Remark 1"), std::string::npos) << st.notes()[0];
  EXPECT_EQ(warnings.size(), 1u) << "said once on stderr, when the goal arrives";
  node.on_goal(goal_to(100, 0));  // d_c 40 m
  node.step(st, 0.2, source);
  EXPECT_TRUE(st.notes().empty()) << st.notes()[0];
}

// A vessel closing from astern, already within d_c: no path keeps clear, stopping would be
// run down, so the planner evades at full speed, and Health counts it and says why.
TEST(PlannerNode, AnEvasionIsCountedAndNamedInHealth) {
  PlannerNode node(PlannerComponentParams{});
  runtime::Status st;
  node.start(st);
  msg::MissionGoal g = goal_to(300, 0);
  g.clearance_m(10);
  node.on_goal(g);
  msg::VehicleState s = state_at(0, 0, 10);
  s.ground_velocity_mps().x(1.0);
  s.u_mps(1.5);
  node.on_state(s);
  msg::Contact c;
  c.header().stamp_s(10);
  c.id("FERRY");
  c.position_m().x(-9);  // its centre 9 m astern, a 4 m disc: 5 m from the vehicle
  c.velocity_mps().x(1.6);
  c.radius_m(4);
  c.timeout_s(10);
  node.on_contact(st, c);
  Provenance source;
  const auto out = node.step(st, 10, source);
  EXPECT_EQ(out.status(), msg::PATH_ESCAPING) << out.reason();
  EXPECT_NE(out.reason().find("evading on course"), std::string::npos) << out.reason();
  EXPECT_GT(out.desired_speed_mps(), 1.0);
  EXPECT_EQ(st.mode(), "ESCAPING");
  bool counted = false, noted = false;
  for (const auto& [name, value] : st.counters())
    counted = counted || (name == "evasion_cycles" && value == 1);
  for (const auto& n : st.notes())
    noted = noted || n.find("evading on course") != std::string::npos;
  EXPECT_TRUE(counted);
  EXPECT_TRUE(noted);
  // The vessel gone, the note goes too; the count stays.
  c.position_m().x(-400);
  c.header().stamp_s(10.05);
  node.on_contact(st, c);
  node.step(st, 10.1, source);
  for (const auto& n : st.notes()) EXPECT_EQ(n.find("evading"), std::string::npos) << n;
}

TEST(Status, NotesAreKeyedReplacedAndRemoved) {
  runtime::Status st;
  st.set_note("a", "first");
  st.set_note("b", "second");
  st.set_note("a", "first, again");
  EXPECT_EQ(st.notes(), (std::vector<std::string>{"first, again", "second"}));
  st.set_note("a", "");
  EXPECT_EQ(st.notes(), (std::vector<std::string>{"second"}));
}

// Counters are named on the wire: every enumerator has its own name.
TEST(Status, EveryCounterHasItsOwnWireName) {
  std::set<std::string_view> names;
  const int n = static_cast<int>(runtime::Counter::kInfeasibleCycles) + 1;
  for (int i = 0; i < n; ++i) {
    const auto name = runtime::to_string(static_cast<runtime::Counter>(i));
    EXPECT_NE(name, "unknown") << i;
    EXPECT_TRUE(names.insert(name).second) << name;
  }
  runtime::Status st;
  st.set_counter(runtime::Counter::kFrames, 7);
  struct Wire {
    std::string n;
    std::uint64_t v;
    const std::string& name() const { return n; }
    std::uint64_t value() const { return v; }
  };
  struct Sample {
    std::vector<Wire> c;
    const std::vector<Wire>& counters() const { return c; }
  } sample;
  for (const auto& [name, value] : st.counters()) sample.c.push_back({name, value});
  EXPECT_EQ(runtime::find_counter(sample, runtime::Counter::kFrames), 7u);
  EXPECT_FALSE(runtime::find_counter(sample, runtime::Counter::kResumes));
}

msg::SonarImage quiet_ping(double t) {
  msg::SonarImage img;
  img.header().stamp_s(t);
  img.ping_stamp_s(t);
  img.beam_count(4);
  img.bin_count(10);
  img.beam_angles_rad({-0.6f, -0.2f, 0.2f, 0.6f});
  img.fov_horizontal_rad(1.6);
  img.range_min_m(1);
  img.range_resolution_m(9.9);
  img.range_max_m(100);
  img.intensity(std::vector<std::uint8_t>(40, 0));
  return img;
}

// d_c is the mission's: the MissionGoal's value replaces the config's, 0 included (no growth;
// once a 0 was taken for "none given" and the config's d_c stayed).
TEST(ModellerNode, GrowsByTheGoalsClearanceZeroIncluded) {
  ModellerComponentParams p;
  p.modeller.clearance_m = 5;
  const geometry::Polygon square{{{200, 0}, {200, 10}, {210, 10}, {210, 0}, {200, 0}}};
  ModellerNode node(p, {square});
  runtime::Status st;
  node.start(st);
  node.on_state(state_at(0, 0, 0.0));
  node.on_state(state_at(0, 0, 1.0));
  auto grown_area = [&](double t) {
    msg::ObstacleMap m;
    EXPECT_TRUE(node.on_image(st, quiet_ping(t), m));
    double area = 0;
    for (const auto& c : m.c_obstacles()) area += geometry::bg::area(from_msg(c.shape()));
    return std::pair{m.clearance_m(), area};
  };
  const auto [config_dc, config_area] = grown_area(0.2);
  EXPECT_EQ(config_dc, 5);
  EXPECT_GT(config_area, 100 + 4 * 10 * 5);
  msg::MissionGoal g = goal_to(300, 0);
  g.clearance_m(0);
  node.on_goal(g);
  const auto [zero_dc, zero_area] = grown_area(0.4);
  EXPECT_EQ(zero_dc, 0);
  EXPECT_NEAR(zero_area, 100, 1e-6) << "d_c 0: the C-obstacle is the obstacle";
  g.clearance_m(12);
  node.on_goal(g);
  const auto [goal_dc, goal_area] = grown_area(0.6);
  EXPECT_EQ(goal_dc, 12);
  EXPECT_GT(goal_area, 100 + 4 * 10 * 12);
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
using test::polygon_of;

// A map whose C-obstacles are not polygons the geometry can trust (a bow tie from another
// publisher, a ring of 2 points) is named, the first bad shape given; taut-planner counts it.
TEST(PlannerMap, ShapesThatAreNotPolygonsAreNamed) {
  msg::ObstacleMap m;
  msg::CObstacle square;
  square.shape(polygon_of({{0, 0}, {10, 0}, {10, 10}, {0, 10}}));
  m.c_obstacles().push_back(square);
  m.known_area().push_back(polygon_of({{-50, -50}, {50, -50}, {50, 50}, {-50, 50}}));
  EXPECT_EQ(invalid_shapes(m), "");
  msg::CObstacle bow_tie;
  bow_tie.shape(polygon_of({{0, 0}, {10, 10}, {10, 0}, {0, 4}}));  // two lobes, one crossing
  m.c_obstacles().push_back(bow_tie);
  EXPECT_NE(invalid_shapes(m).find("c_obstacles[1].shape: Geometry has invalid self-intersections"),
            std::string::npos)
      << invalid_shapes(m);
  m.c_obstacles().pop_back();
  msg::CObstacle two_points;
  two_points.shape(polygon_of({{0, 0}, {1, 1}}));
  m.c_obstacles().push_back(two_points);
  EXPECT_EQ(invalid_shapes(m), "c_obstacles[1].shape: the outline has fewer than 3 points");
}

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
  node.on_map(st, map_of_ping(10.0, 10.01));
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
  EXPECT_EQ(st.mode(), "OK") << "a late map is a note, not a mode";
  const auto notes = st.notes();
  EXPECT_TRUE(std::any_of(notes.begin(), notes.end(), [](const std::string& n) {
    return n.find("no ObstacleMap for 0.49 s") != std::string::npos;
  })) << ::testing::PrintToString(notes);
  EXPECT_EQ(st.counter(runtime::Counter::kMapLateCycles), 1u);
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
                m.components.size() + (s.params.discovery.mode == launch::Discovery::kServer &&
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

// docs/install.md's service recipe: a shipped system file copied elsewhere still finds its
// configs, in share/taut; a path found nowhere is refused naming every place looked at.
TEST(ShippedFiles, ASystemFileCopiedElsewhereFindsTheShippedConfigs) {
  namespace fs = std::filesystem;
  const fs::path etc = fs::temp_directory_path() / ("taut-etc-" + std::to_string(::getpid()));
  fs::create_directories(etc);
  fs::copy_file(std::string(TAUT_SOURCE_DIR) + "/deploy/systems/local.yaml", etc / "system.yaml",
                fs::copy_options::overwrite_existing);
  const auto s = launch::load_system((etc / "system.yaml").string());
  launch::LaunchOptions o;
  o.machine = "local";
  const auto children = launch::machine_children(s, o);
  ASSERT_EQ(children.size(), 5u);
  const auto& argv = children[0].argv;
  const auto at = std::find(argv.begin(), argv.end(), "--config");
  ASSERT_NE(at, argv.end());
  const std::string config = *std::next(at);
  EXPECT_EQ(config,
            fs::path(util::data_dir() + "/config/vehicle.yaml").lexically_normal().string());
  EXPECT_TRUE(fs::exists(config));
  // One that is nowhere.
  std::string text = test::slurp((etc / "system.yaml").string());
  text.replace(text.find("../config/sonar.yaml"), 20, "../config/nope.yaml");
  std::ofstream(etc / "broken.yaml") << text;
  try {
    launch::load_system((etc / "broken.yaml").string());
    ADD_FAILURE() << "a missing config was taken";
  } catch (const config::ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("machines[0].components[1].config: '../config/nope.yaml' cannot read it"),
              std::string::npos)
        << what;
    EXPECT_NE(what.find((etc.parent_path() / "config/nope.yaml").string()), std::string::npos)
        << what;
    EXPECT_NE(what.find(util::data_dir() + "/config/nope.yaml"), std::string::npos) << what;
  }
  fs::remove_all(etc);
}
}  // namespace
}  // namespace taut
