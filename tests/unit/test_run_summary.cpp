// A run's summary from its recorded samples: faults that the samples show are reported, and
// nothing is computed from what a recording lacks.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "common/status/counters.hpp"
#include "common/summaries/run_analysis.hpp"

namespace taut::analysis {
namespace {

scenario::Mission straight_mission() {
  scenario::Mission m;
  m.params.name = "straight";
  m.params.clearance_m = 10;
  m.scenario.start = geometry::Point(0, 0);
  m.scenario.goal = geometry::Point(100, 0);
  return m;
}

// States every 0.1 s at 1.5 m/s along x from the goal's publication at t = 10 s.
RunData flown(int states) {
  RunData d;
  d.meta = {{"outcome", "goal_reached"}, {"runner", "run"},      {"goal_sim_s", "10"},
            {"end_sim_s", "80"},         {"goal_wall_s", "100"}, {"end_wall_s", "170"}};
  for (int i = 0; i < states; ++i) {
    msg::VehicleState s;
    s.header().stamp_s(10 + 0.1 * i);
    s.truth().x_m(0.15 * i);
    s.nav().x_m(0.15 * i);
    d.states.push_back(s);
  }
  return d;
}

TEST(RunSummary, AFlightWithoutJumpsPasses) {
  const RunSummary s = summarize_run(flown(500), straight_mission(), Budget{});
  EXPECT_EQ(s.outcome, "goal_reached");
  EXPECT_TRUE(s.complete);
  EXPECT_EQ(s.track_jumps, 0u);
  EXPECT_NEAR(s.path_length_m, 0.15 * 499, 1e-9);
  EXPECT_DOUBLE_EQ(s.travel_time_s, 70);
  EXPECT_TRUE(s.verdict.pass) << (s.verdict.failures.empty() ? "" : s.verdict.failures[0]);
}

// What the components' Health counts and the recording has none of is missing: the goal the
// planner received when the recorder never matched its writer, and a writer of a component
// the recording never saw. (Secure runs recorded no goal and said nothing was missing.)
TEST(RunSummary, WhatComponentsCountAndTheRecordingLacksIsMissing) {
  const std::string planner(24, 'a'), autopilot(24, 'b');
  RunData d = flown(500);
  auto health = [&](const std::string& name, const std::string& topic, bool writer,
                    std::uint64_t samples) {
    msg::Health h;
    h.component_name(name);
    msg::TopicHealth t;
    t.topic(topic);
    t.is_writer(writer);
    t.samples(samples);
    h.topics().push_back(t);
    d.health.push_back(h);
    d.health_rx.push_back(150);
    d.health_writer.push_back((name == "taut-planner" ? planner : autopilot) + "00000102");
  };
  // Counted from each participant's first Health in the file.
  health("taut-planner", "taut/mission_goal", false, 0);
  health("taut-autopilot", "taut/actuator_command", true, 100);
  health("taut-planner", "taut/mission_goal", false, 1);
  health("taut-autopilot", "taut/actuator_command", true, 800);
  d.streams["taut/vehicle_state"][std::string(24, 'c') + "00000102"] = {};
  d.samples_per_topic["taut/vehicle_state"] = 500;
  RunSummary s = summarize_run(d, straight_mission(), Budget{});
  EXPECT_EQ(s.samples_unrecorded, 701u);
  ASSERT_EQ(s.unrecorded.size(), 2u);
  EXPECT_FALSE(s.verdict.pass);
  const std::string text = summary_text(s);
  EXPECT_NE(text.find("not in the recording: taut/mission_goal: 1 received by taut-planner, none "
                      "recorded"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("taut/actuator_command: 700 written by taut-autopilot, whose writer the "
                      "recording never saw"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("data samples missing from the recording: 701"), std::string::npos) << text;
  // Recorded (the goal from any writer; the commands from the autopilot's participant): nothing.
  d.streams["taut/mission_goal"][std::string(24, 'd') + "00000103"] = {};
  d.streams["taut/actuator_command"][autopilot + "00000203"] = {};
  d.samples_per_topic["taut/mission_goal"] = 1;
  d.samples_per_topic["taut/actuator_command"] = 700;
  s = summarize_run(d, straight_mission(), Budget{});
  EXPECT_EQ(s.samples_unrecorded, 0u);
  EXPECT_TRUE(s.verdict.pass) << (s.verdict.failures.empty() ? "" : s.verdict.failures[0]);
  RunData baseline = flown(500);
  baseline.health = {d.health[2]};
  baseline.health_rx = {150};
  baseline.health_writer = {d.health_writer[2]};
  EXPECT_EQ(summarize_run(baseline, straight_mission(), Budget{}).samples_unrecorded, 0u);
}

// The live view's bridge is a viewer: its restarts are listed, a component's fail the run.
TEST(RunSummary, TheBridgesRestartsAreListedAndNeverFailTheRun) {
  RunData d = flown(500);
  d.meta["restarts.bridge"] = "3";
  d.meta["restarts.taut-planner"] = "0";
  RunSummary s = summarize_run(d, straight_mission(), Budget{});
  EXPECT_EQ(s.restarts["bridge"], 3u);
  EXPECT_TRUE(s.verdict.pass) << (s.verdict.failures.empty() ? "" : s.verdict.failures[0]);
  EXPECT_NE(summary_text(s).find("restarts: bridge 3"), std::string::npos) << summary_text(s);
  d.meta["restarts.taut-planner"] = "1";
  s = summarize_run(d, straight_mission(), Budget{});
  EXPECT_FALSE(s.verdict.pass);
}

// A restarted vehicle simulator starts again at the scenario's start: the track jumps, the
// run fails and says so, and the jump is not counted as path.
TEST(RunSummary, ATrueTrackThatJumpsFailsTheRun) {
  RunData d = flown(500);
  for (std::size_t i = 300; i < d.states.size(); ++i) {
    d.states[i].truth().x_m(d.states[i].truth().x_m() - 45.0);
  }
  const RunSummary s = summarize_run(d, straight_mission(), Budget{});
  EXPECT_EQ(s.track_jumps, 1u);
  EXPECT_NEAR(s.worst_jump_m, 45.0 - 0.15, 1e-9);
  EXPECT_NEAR(s.path_length_m, 0.15 * 498, 1e-9);
  EXPECT_FALSE(s.verdict.pass);
  ASSERT_FALSE(s.verdict.failures.empty());
  EXPECT_NE(s.verdict.failures.back().find("the true position jumped 1 times (worst 44.9 m"),
            std::string::npos)
      << s.verdict.failures.back();
}

// A runner killed mid-flight leaves no end: the summary says incomplete and computes no
// travel time (once it printed "travel time -4.8 s").
TEST(RunSummary, ARecordingWithoutItsEndIsIncomplete) {
  RunData d = flown(200);
  d.meta.erase("end_sim_s");
  d.meta.erase("end_wall_s");
  d.meta.erase("outcome");
  const RunSummary s = summarize_run(d, straight_mission(), Budget{});
  EXPECT_FALSE(s.complete);
  EXPECT_EQ(s.outcome, "incomplete");
  EXPECT_EQ(s.travel_time_s, 0);
  EXPECT_FALSE(s.verdict.pass);
  EXPECT_EQ(summary_json(s).find("travel_time_s"), std::string::npos) << summary_json(s);
  EXPECT_NE(summary_text(s).find("incomplete recording: no travel time"), std::string::npos)
      << summary_text(s);
}

msg::Health autopilot_health(std::uint32_t pid, std::uint64_t safe_holds) {
  msg::Health h;
  h.component_name("taut-autopilot");
  h.pid(pid);
  msg::Counter c;
  c.name(std::string(runtime::to_string(runtime::Counter::kSafeHoldEntries)));
  c.value(safe_holds);
  h.counters().push_back(c);
  return h;
}

// Each process counts from its own start. A restarted autopilot's counters begin again at 0,
// so the summary adds them up per process (by pid): the first one's entries during the mission
// (3, less the 1 from before the goal) and the second one's 2.
TEST(RunSummary, CountersOfARestartedProcessAddUpOverItsLifetimes) {
  RunData d = flown(500);
  const std::pair<std::uint32_t, std::uint64_t> samples[] = {
      {100, 1}, {100, 1}, {100, 3}, {200, 0}, {200, 2}};
  const double rx[] = {99, 101, 120, 125, 160};
  for (std::size_t i = 0; i < std::size(samples); ++i) {
    d.health.push_back(autopilot_health(samples[i].first, samples[i].second));
    d.health_rx.push_back(rx[i]);
  }
  const RunSummary s = summarize_run(d, straight_mission(), Budget{});
  EXPECT_EQ(s.safe_hold_entries, 4u);
  EXPECT_FALSE(s.verdict.pass);
}

TEST(RunSummary, WithoutObstaclesTheClearanceIsNoneNotAHugeNumber) {
  const RunSummary s = summarize_run(flown(500), straight_mission(), Budget{});
  EXPECT_FALSE(std::isfinite(s.min_clearance_m));
  EXPECT_TRUE(s.clearance_ok);
  EXPECT_NE(summary_text(s).find("minimum clearance: no obstacles"), std::string::npos)
      << summary_text(s);
  EXPECT_EQ(summary_text(s).find("1000000000"), std::string::npos);
  EXPECT_NE(summary_json(s).find("\"min_clearance_m\":null"), std::string::npos) << summary_json(s);
}

// The plain distance from (x, y) to the box [x0, x1] x [y0, y1] (no Boost.Geometry).
double to_box(double x, double y, double x0, double x1, double y0, double y1) {
  const double dx = std::max({x0 - x, 0.0, x - x1}), dy = std::max({y0 - y, 0.0, y - y1});
  return std::hypot(dx, dy);
}

TEST(RunSummary, EachMovingObstaclesClosestApproachAndItsTime) {
  scenario::Mission m = straight_mission();
  // FERRY closes on the track from the east at 0.1 m/s; BUOY drifts far off, north-west.
  scenario::Obstacle ferry;
  ferry.name = "FERRY";
  ferry.shape = geometry::make_polygon(
      std::vector<std::array<double, 2>>{{60, 8}, {62, 8}, {62, 10}, {60, 10}});
  ferry.motion.moving = true;
  ferry.motion.velocity_mps = {0.0, -0.1};
  scenario::Obstacle buoy = ferry;
  buoy.name = "BUOY";
  buoy.shape = geometry::make_polygon(
      std::vector<std::array<double, 2>>{{200, -50}, {201, -50}, {201, -49}, {200, -49}});
  buoy.motion.velocity_mps = {0.05, -0.05};
  m.scenario.obstacles = {ferry, buoy};
  const RunSummary s = summarize_run(flown(500), m, Budget{});
  ASSERT_EQ(s.moving_cpa.size(), 2u);
  // The oracle: the vehicle (1.5 m/s along x from t = 10 s) and FERRY sampled every 1 ms.
  double best = 1e18, at = 0;
  for (double t = 10; t <= 59.9; t += 0.001) {
    const double x = 1.5 * (t - 10), dy = -0.1 * t;
    const double d = to_box(x, 0, 60, 62, 8 + dy, 10 + dy);
    if (d < best) best = d, at = t - 10;
  }
  EXPECT_EQ(s.moving_cpa[0].name, "FERRY");
  EXPECT_NEAR(s.moving_cpa[0].cpa_m, best, 0.02);  // the states are 0.1 s apart
  EXPECT_NEAR(s.moving_cpa[0].at_s, at, 0.1);
  EXPECT_GT(s.moving_cpa[1].cpa_m, 100.0);
  EXPECT_DOUBLE_EQ(s.min_clearance_m, s.moving_cpa[0].cpa_m);
  const std::string text = summary_text(s);
  char line[96];
  std::snprintf(line, sizeof line, "moving obstacle FERRY: closest approach %.2f m at %.1f s",
                s.moving_cpa[0].cpa_m, s.moving_cpa[0].at_s);
  EXPECT_NE(text.find(line), std::string::npos) << text;
  EXPECT_NE(summary_json(s).find("\"moving_obstacles\":[{\"name\":\"FERRY\",\"cpa_m\":"),
            std::string::npos)
      << summary_json(s);
}

}  // namespace
}  // namespace taut::analysis
