// One component, two bindings (docs/architecture.md): the same samples, handed to a component
// over real DDS (its shell's readers and writer, on a private domain) and to its node's cycle
// as `taut sim` calls it, give the same outputs, Health modes, counters, notes, and as many
// latencies of each kind. Each step writes its inputs, waits until the shell's readers acknowledged
// them, and then runs one cycle of each binding at the same sim time and for the same reason.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <optional>
#include <vector>

#include "common/clock/clock.hpp"
#include "common/dds/reader.hpp"
#include "common/dds/topics.hpp"
#include "common/dds/writer.hpp"
#include "common/scenario/scenario.hpp"
#include "components/autopilot/autopilot_component.hpp"
#include "components/modeller/modeller_component.hpp"
#include "components/planner/planner_component.hpp"
#include "components/sonar/sonar_component.hpp"
#include "tests/component/dds_fixture.hpp"
#include "tests/support/msg_polygon.hpp"

namespace taut {
namespace {

using components::Provenance;
using runtime::Wake;

// Writes `sample` stamped as a shell would, and waits until every matched reader has it.
template <class T>
void send(dds::Writer<T>& w, T& sample, double stamp_s) {
  ASSERT_TRUE(w.write(sample, stamp_s, stamp_s, stamp_s));
  ASSERT_TRUE(w.flush(5.0)) << "not acknowledged within 5 s";
}

template <class T>
void wait_matched(const T& endpoint) {
  ASSERT_TRUE(test::wait_until([&] { return endpoint.counters().matched.load() > 0; }, 10.0))
      << endpoint.counters().topic << ": not matched within 10 s";
}

// The sample the shell published at this step, if any (it is written before cycle() returns,
// so waiting is for the transport only); none expected: none within 0.2 s.
template <class T>
std::optional<T> received(dds::Reader<T>& r, bool expected) {
  std::vector<T> got;
  test::wait_until([&] { return r.take(got, 0.0) > 0 || !got.empty(); }, expected ? 5.0 : 0.2);
  if (got.empty()) return std::nullopt;
  EXPECT_EQ(got.size(), 1u) << "more than one sample from one cycle";
  return got.back();
}

// What the two bindings must agree on, stamps and wall-clock figures aside.
template <class T>
T without_stamps(T s) {
  s.header(msg::SampleHeader{});
  return s;
}
msg::PlannedPath without_stamps(msg::PlannedPath p) {
  p.header(msg::SampleHeader{});
  p.planning_time_s(0.0);  // wall time of this cycle
  return p;
}

// The stamps the shell wrote where the node named a source: the ping and the state it derives
// from (a stamp it has none of is the moment of writing, which only the shell's clock knows).
template <class T>
void expect_provenance(const T& over_dds, const Provenance& from, int step) {
  if (from.ping_s) {
    EXPECT_EQ(over_dds.header().source_stamp_s(), *from.ping_s) << "step " << step;
  }
  if (from.nav_s) {
    EXPECT_EQ(over_dds.header().nav_stamp_s(), *from.nav_s) << "step " << step;
  }
}

void expect_same_status(const runtime::Status& dds, const runtime::Status& sim, int step) {
  EXPECT_EQ(dds.mode(), sim.mode()) << "step " << step;
  EXPECT_EQ(dds.counters(), sim.counters()) << "step " << step;
  EXPECT_EQ(dds.notes(), sim.notes()) << "step " << step;
  EXPECT_EQ(dds.degraded(), sim.degraded()) << "step " << step;
  // The same latencies and ages, as many of each; their values end at the moment of
  // writing, which the DDS binding takes from the executor's clock and the other from `now`.
  const auto a = dds.latencies(), b = sim.latencies();
  ASSERT_EQ(a.size(), b.size()) << "step " << step;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].name, b[i].name) << "step " << step;
    EXPECT_EQ(a[i].age, b[i].age) << a[i].name << ", step " << step;
    EXPECT_EQ(a[i].count, b[i].count) << a[i].name << ", step " << step;
  }
}

msg::MissionGoal goal_to(double x, double y) {
  msg::MissionGoal g;
  g.goal_m().x(x);
  g.goal_m().y(y);
  g.goal_tolerance_m(5);
  g.desired_speed_mps(1.5);
  g.clearance_m(12);
  return g;
}

msg::VehicleState state_at(double x, double y, double u) {
  msg::VehicleState s;
  s.nav().x_m(x);
  s.nav().y_m(y);
  s.truth().x_m(x);
  s.truth().y_m(y);
  s.u_mps(u);
  s.ground_velocity_mps().x(u);
  return s;
}

using test::polygon_of;

// A map with one square obstacle across the way, grown by d_c; `bow_tie` adds a self-crossing
// C-obstacle further on (a map from another publisher: counted and named, flown on).
msg::ObstacleMap map_with_obstacle(std::uint32_t version, bool bow_tie) {
  msg::ObstacleMap m;
  m.map_version(version);
  m.clearance_m(12);
  msg::Obstacle o;
  o.shape(polygon_of({{40, -10}, {40, 10}, {60, 10}, {60, -10}}));
  m.obstacles().push_back(o);
  msg::CObstacle c;
  c.shape(polygon_of({{28, -22}, {28, 22}, {72, 22}, {72, -22}}));
  m.c_obstacles().push_back(c);
  if (bow_tie) {
    msg::CObstacle b;
    b.shape(polygon_of({{90, 30}, {100, 40}, {100, 30}, {90, 34}}));
    m.c_obstacles().push_back(b);
  }
  return m;
}

struct PlannerStep {
  double now;
  Wake wake;
  bool goal = false, state = false;
  std::optional<msg::ObstacleMap> map = std::nullopt;
};

TEST(Bindings, ThePlannerGivesTheSameOverDdsAndInProcess) {
  const int domain = test::private_domain(41);
  auto shell_side = test::test_participant(domain);
  auto peer = test::test_participant(domain);
  const runtime::Clock clock;
  runtime::Context ctx(*shell_side, clock);
  const components::PlannerComponentParams params;
  components::PlannerComponent shell(params);
  shell.configure(ctx);
  dds::Writer<msg::MissionGoal> goals(*peer, dds::topics::kMissionGoal);
  dds::Writer<msg::VehicleState> states(*peer, dds::topics::kVehicleState);
  dds::Writer<msg::ObstacleMap> maps(*peer, dds::topics::kObstacleMap);
  dds::Reader<msg::PlannedPath> paths(*peer, dds::topics::kPlannedPath);
  wait_matched(goals);
  wait_matched(states);
  wait_matched(maps);
  wait_matched(paths);

  components::PlannerNode node(params);
  runtime::Status st;
  node.start(st);
  expect_same_status(ctx, st, 0);

  const double t0 = 1000.0;
  const std::vector<PlannerStep> script = {
      {t0 + 0.0, Wake::kRate},               // no goal yet
      {t0 + 0.1, Wake::kInput, true},        // a goal, no map: nothing
      {t0 + 0.2, Wake::kRate, false, true},  // through unknown water
      {t0 + 0.3, Wake::kInput, false, true, map_with_obstacle(1, false)},  // around it
      {t0 + 0.4, Wake::kInput},                                            // a match event: nothing
      {t0 + 0.5, Wake::kRate, false, true},                                // maps stopped: MAP_LATE
      {t0 + 0.6, Wake::kInput, false, false, map_with_obstacle(2, true)},  // counted and named
      {t0 + 0.7, Wake::kRate, false, true},
  };
  int k = 0;
  double x = 0.0;
  for (const auto& step : script) {
    ++k;
    components::PlannerNode::Inputs in;
    if (step.goal) {
      msg::MissionGoal g = goal_to(120, 0);
      send(goals, g, step.now);
      in.goal = g;
    }
    if (step.state) {
      msg::VehicleState s = state_at(x += 1.5, 0, 1.5);
      send(states, s, step.now);
      in.state = s;
    }
    if (step.map) {
      msg::ObstacleMap m = *step.map;
      send(maps, m, step.now);
      in.map = m;
    }
    ctx.set_wake(step.wake);
    const bool shell_took = shell.cycle(ctx, step.now);
    std::optional<msg::PlannedPath> direct;
    Provenance from;
    const bool node_took = node.cycle(st, step.now, step.wake, std::move(in),
                                      [&](msg::PlannedPath& p, const Provenance& f) {
                                        direct = p;
                                        from = f;
                                        return step.now;
                                      });
    EXPECT_EQ(shell_took, node_took) << "step " << k;
    const auto over_dds = received(paths, direct.has_value());
    ASSERT_EQ(over_dds.has_value(), direct.has_value()) << "step " << k;
    if (direct) {
      EXPECT_EQ(without_stamps(*over_dds), without_stamps(*direct))
          << "step " << k << ": " << over_dds->reason() << " / " << direct->reason();
      expect_provenance(*over_dds, from, k);
    }
    expect_same_status(ctx, st, k);
  }
  // The script reached every case it was written for.
  EXPECT_EQ(st.counter(runtime::Counter::kInvalidMapShapes), 1u);
  EXPECT_EQ(st.counter(runtime::Counter::kMapLateCycles), 2u);
  const auto notes = st.notes();
  EXPECT_TRUE(std::any_of(notes.begin(), notes.end(), [](const std::string& n) {
    return n.find("map 2: ") != std::string::npos;
  })) << ::testing::PrintToString(notes);
}

struct AutopilotStep {
  double now;
  Wake wake;
  bool goal = false, state = false, path = false;
};

msg::PlannedPath path_ahead(double ping_s) {
  msg::PlannedPath p;
  p.status(msg::PATH_OK);
  p.desired_speed_mps(1.5);
  p.desired_heading_rad(0.1);
  p.goal_m().x(120);
  p.map_version(3);
  p.header().source_stamp_s(ping_s);
  return p;
}

TEST(Bindings, TheAutopilotGivesTheSameOverDdsAndInProcess) {
  const int domain = test::private_domain(42);
  auto shell_side = test::test_participant(domain);
  auto peer = test::test_participant(domain);
  const runtime::Clock clock;
  runtime::Context ctx(*shell_side, clock);
  const components::AutopilotComponentParams params;
  components::AutopilotComponent shell(params);
  shell.configure(ctx);
  dds::Writer<msg::MissionGoal> goals(*peer, dds::topics::kMissionGoal);
  dds::Writer<msg::VehicleState> states(*peer, dds::topics::kVehicleState);
  dds::Writer<msg::PlannedPath> paths(*peer, dds::topics::kPlannedPath);
  dds::Reader<msg::ActuatorCommand> commands(*peer, dds::topics::kActuatorCommand);
  wait_matched(goals);
  wait_matched(states);
  wait_matched(paths);
  wait_matched(commands);

  components::AutopilotNode node(params);
  runtime::Status st;
  node.start(st);
  expect_same_status(ctx, st, 0);

  // States at 20 Hz with paths, then the paths stop (the safe modes), then states stop too
  // (the rate keeps the fail-safe's clock), then both come back.
  std::vector<AutopilotStep> script = {{1000.0, Wake::kRate, true}};
  double t = 1000.0;
  for (int i = 0; i < 20; ++i) script.push_back({t += 0.05, Wake::kInput, false, true, i % 2 == 0});
  for (int i = 0; i < 40; ++i) script.push_back({t += 0.05, Wake::kInput, false, true, false});
  for (int i = 0; i < 20; ++i) script.push_back({t += 0.1, Wake::kRate});
  script.push_back({t += 0.01, Wake::kInput});  // a match event: nothing
  for (int i = 0; i < 30; ++i) script.push_back({t += 0.05, Wake::kInput, false, true, true});

  int k = 0;
  double x = 0.0;
  std::vector<std::string> modes;  // each mode as it came
  for (const auto& step : script) {
    ++k;
    components::AutopilotNode::Inputs in;
    if (step.goal) {
      msg::MissionGoal g = goal_to(120, 0);
      send(goals, g, step.now);
      in.goal = g;
    }
    if (step.state) {
      msg::VehicleState s = state_at(x += 0.075, 0, 1.5);
      send(states, s, step.now);
      in.states.push_back(s);
    }
    if (step.path) {
      msg::PlannedPath p = path_ahead(step.now - 0.03);
      ASSERT_TRUE(paths.write(p, step.now, step.now - 0.03, step.now));
      ASSERT_TRUE(paths.flush(5.0));
      in.paths.push_back(p);
    }
    ctx.set_wake(step.wake);
    const bool shell_took = shell.cycle(ctx, step.now);
    std::optional<msg::ActuatorCommand> direct;
    Provenance from;
    const bool node_took =
        node.cycle(st, step.now, step.wake, in, [&](msg::ActuatorCommand& c, const Provenance& f) {
          direct = c;
          from = f;
          return step.now;
        });
    EXPECT_EQ(shell_took, node_took) << "step " << k;
    const auto over_dds = received(commands, direct.has_value());
    ASSERT_EQ(over_dds.has_value(), direct.has_value()) << "step " << k;
    if (direct) {
      EXPECT_EQ(without_stamps(*over_dds), without_stamps(*direct)) << "step " << k;
      expect_provenance(*over_dds, from, k);
    }
    expect_same_status(ctx, st, k);
    if (modes.empty() || st.mode() != modes.back()) modes.push_back(st.mode());
  }
  // The script took the autopilot through its modes: tracking, a safe mode, and back.
  const auto tracking = std::find(modes.begin(), modes.end(), "TRACKING");
  const auto safe = std::find_if(tracking, modes.end(),
                                 [](const std::string& m) { return m.rfind("SAFE_", 0) == 0; });
  EXPECT_TRUE(safe != modes.end() && modes.back() == "TRACKING") << ::testing::PrintToString(modes);
}

// The sonar pings the Fig. 6(a) world from a vehicle running past its first obstacle, and the
// modeller maps each frame: the images from the sonar's shell equal its node's, and the maps
// the modeller's shell makes of the sonar shell's frames, over DDS, equal its node's.
TEST(Bindings, TheSonarAndTheModellerGiveTheSameOverDdsAndInProcess) {
  const int domain = test::private_domain(43);
  auto shell_side = test::test_participant(domain);
  auto peer = test::test_participant(domain);
  const runtime::Clock clock;
  runtime::Context sonar_ctx(*shell_side, clock), modeller_ctx(*shell_side, clock);
  components::SonarComponentParams sp;
  sp.scenario = std::string(TAUT_SOURCE_DIR) + "/deploy/scenarios/fig6a.yaml";
  const components::ModellerComponentParams mp;
  components::SonarComponent sonar_shell(sp);
  components::ModellerComponent modeller_shell(mp);
  sonar_shell.configure(sonar_ctx);
  modeller_shell.configure(modeller_ctx);
  dds::Writer<msg::MissionGoal> goals(*peer, dds::topics::kMissionGoal);
  dds::Writer<msg::VehicleState> states(*peer, dds::topics::kVehicleState);
  dds::Reader<msg::SonarImage> images(*peer, dds::topics::kSonarImage);
  dds::Reader<msg::ObstacleMap> maps(*peer, dds::topics::kObstacleMap);
  wait_matched(goals);
  wait_matched(images);
  wait_matched(maps);
  ASSERT_TRUE(test::wait_until([&] { return states.counters().matched.load() >= 2; }, 10.0));

  std::vector<geometry::Polygon> world;
  for (const auto& o : scenario::load_scenario(sp.scenario).obstacles) world.push_back(o.shape);
  components::SonarNode sonar_node(sp, world);
  components::ModellerNode modeller_node(mp, {});
  runtime::Status sonar_st, modeller_st;
  sonar_node.start(sonar_st);
  modeller_node.start(modeller_st);
  expect_same_status(sonar_ctx, sonar_st, 0);
  expect_same_status(modeller_ctx, modeller_st, 0);

  msg::MissionGoal g = goal_to(300, 0);
  send(goals, g, 1000.0);
  std::size_t maps_made = 0, obstacles_seen = 0;
  for (int k = 1; k <= 30; ++k) {
    const double t = 1000.0 + 0.0667 * k;
    // A state, then a ping from it.
    msg::VehicleState s = state_at(40.0 + 1.5 * 0.0667 * k, 0, 1.5);
    send(states, s, t);
    components::SonarNode::Inputs to_sonar;
    to_sonar.state = s;
    const double ping = t + 0.01;
    std::optional<msg::SonarImage> frame;
    modeller_ctx.consume_trigger();
    sonar_shell.cycle(sonar_ctx, ping);
    sonar_node.cycle(sonar_st, ping, to_sonar, [&](msg::SonarImage& img, const Provenance&) {
      frame = img;
      return ping;
    });
    ASSERT_TRUE(frame) << "step " << k << ": no ping";
    const auto over_dds = received(images, true);
    ASSERT_TRUE(over_dds) << "step " << k;
    EXPECT_EQ(without_stamps(*over_dds), without_stamps(*frame)) << "step " << k;
    expect_same_status(sonar_ctx, sonar_st, k);
    // The modeller's shell has the sonar shell's frame when its reader wakes it; its node
    // gets the same frame, stamped as it went out.
    ASSERT_TRUE(test::wait_until([&] { return modeller_ctx.consume_trigger(); }, 5.0))
        << "step " << k << ": the frame did not reach the modeller's shell";
    components::ModellerNode::Inputs to_modeller;
    if (k == 1) to_modeller.goal = g;
    to_modeller.states.push_back(s);
    to_modeller.images.push_back(*over_dds);
    modeller_shell.cycle(modeller_ctx, ping + 0.005);
    std::vector<msg::ObstacleMap> direct;
    modeller_node.cycle(modeller_st, to_modeller, [&](msg::ObstacleMap& m, const Provenance&) {
      direct.push_back(m);
      return ping + 0.005;
    });
    std::vector<msg::ObstacleMap> got;
    test::wait_until([&] { return maps.take(got, 0.0) > 0 && got.size() >= direct.size(); }, 5.0);
    ASSERT_EQ(got.size(), direct.size()) << "step " << k;
    for (std::size_t i = 0; i < got.size(); ++i) {
      EXPECT_EQ(without_stamps(got[i]), without_stamps(direct[i])) << "step " << k;
      obstacles_seen = std::max(obstacles_seen, direct[i].obstacles().size());
    }
    maps_made += direct.size();
    expect_same_status(modeller_ctx, modeller_st, k);
  }
  EXPECT_EQ(maps_made, 30u);
  EXPECT_GT(obstacles_seen, 0u) << "the run past the obstacle mapped nothing";
}

}  // namespace
}  // namespace taut
