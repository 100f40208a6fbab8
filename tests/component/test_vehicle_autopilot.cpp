// taut-vehicle and taut-autopilot as real processes over DDS, driven by this test acting as
// the planner: a heading schedule is followed; a SIGKILLed autopilot leaves the vehicle
// neutral within the command timeout; withheld paths drive the autopilot into its safe modes
// and back. Everything runs time-warped, with every time below in sim seconds.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <map>
#include <numbers>
#include <set>
#include <thread>

#include "common/clock/clock.hpp"
#include "common/dds/reader.hpp"
#include "common/dds/writer.hpp"
#include "dds_fixture.hpp"

namespace taut {
namespace {
using test::Process;
constexpr double kDeg = std::numbers::pi / 180.0;

double wrap(double a) { return std::remainder(a, 2.0 * std::numbers::pi); }

// The test as the planner: publishes PlannedPath at 15 Hz of sim time with the heading the
// schedule gives, and collects what the two processes publish.
class Rig {
 public:
  explicit Rig(int domain_offset, double warp = 4.0, const std::string& autopilot_config = "")
      : domain_(test::private_domain(domain_offset)),
        warp_(warp),
        epoch_(test::epoch_now()),
        clock_(warp, epoch_),
        participant_(test::test_participant(domain_, warp)),
        paths_(*participant_, dds::topics::kPlannedPath),
        states_(*participant_, dds::topics::kVehicleState),
        commands_(*participant_, dds::topics::kActuatorCommand) {
    vehicle_ = start("taut-vehicle", "");
    autopilot_ = start("taut-autopilot", autopilot_config);
  }

  std::unique_ptr<Process> start(const std::string& name, const std::string& config) {
    std::vector<std::string> argv{
        test::bin(name),       "--domain", std::to_string(domain_), "--warp",
        std::to_string(warp_), "--epoch",  std::to_string(epoch_)};
    if (!config.empty()) {
      argv.push_back("--config");
      argv.push_back(config);
    }
    return std::make_unique<Process>(argv);
  }

  double now() const { return clock_.now(); }

  // Runs until `done` holds or `timeout_s` (sim) passes, publishing a path every 1/15 s
  // while `publishing`; returns whether `done` held.
  template <class Done>
  bool run(double timeout_s, const Done& done) {
    const double until = now() + timeout_s;
    while (now() < until) {
      if (publishing && now() >= next_path_) {
        msg::PlannedPath p;
        p.status(msg::PATH_OK);
        p.desired_heading_rad(heading);
        p.desired_speed_mps(1.5);
        paths_.write(p, now(), frozen_ping_s >= 0 ? frozen_ping_s : now(), now());
        next_path_ = now() + 1.0 / 15.0;
      }
      states_.take(states, now());
      commands_.take(commands, now());
      if (done()) return true;
      std::this_thread::sleep_until(clock_.to_wall(std::min(next_path_, now() + 0.02)));
    }
    return false;
  }

  Process& vehicle() { return *vehicle_; }
  Process& autopilot() { return *autopilot_; }
  dds::Participant& participant() { return *participant_; }

  double heading = 0.0;
  bool publishing = true;
  double frozen_ping_s = -1.0;  // >= 0: the paths' source ping stays this (a silent sonar)
  std::vector<msg::VehicleState> states;
  std::vector<msg::ActuatorCommand> commands;

 private:
  int domain_;
  double warp_;
  double epoch_;
  runtime::Clock clock_;
  std::unique_ptr<dds::Participant> participant_;
  dds::Writer<msg::PlannedPath> paths_;
  dds::Reader<msg::VehicleState> states_;
  dds::Reader<msg::ActuatorCommand> commands_;
  std::unique_ptr<Process> vehicle_, autopilot_;
  double next_path_ = 0.0;
};

std::string describe(const Rig& rig) {
  if (rig.states.empty()) return "no VehicleState";
  const auto& s = rig.states.back();
  return "rudder " + std::to_string(s.rudder_rad()) + " rad, thrust " +
         std::to_string(s.thrust_n()) + " N, u " + std::to_string(s.u_mps()) + " m/s, " +
         std::to_string(rig.commands.size()) + " commands, last mode " +
         (rig.commands.empty() ? "-"
                               : std::to_string(static_cast<int>(rig.commands.back().mode())));
}

TEST(VehicleAutopilot, FollowHeadingScheduleOverDds) {
  Rig rig(20, 8.0);
  const auto heading_now = [&] { return rig.states.back().nav().psi_rad(); };
  ASSERT_TRUE(
      rig.run(40.0, [&] { return !rig.states.empty() && rig.states.back().u_mps() > 1.45; }))
      << rig.vehicle().err() << rig.autopilot().err();
  for (double target_deg : {90.0, -45.0, 180.0}) {
    rig.heading = target_deg * kDeg;
    const double t0 = rig.now();
    // Reached within 1 deg, and held there for 3 s with the vehicle at speed.
    double settled_at = -1.0;
    const bool held = rig.run(90.0, [&] {
      if (rig.states.empty()) return false;
      const double err = std::abs(wrap(heading_now() - rig.heading));
      if (err > 1.0 * kDeg)
        settled_at = -1.0;
      else if (settled_at < 0)
        settled_at = rig.now();
      return settled_at > 0 && rig.now() - settled_at > 3.0;
    });
    ASSERT_TRUE(held) << "heading " << target_deg << " deg not held; at " << heading_now() / kDeg
                      << " deg";
    std::printf("[ measure ] heading %6.1f deg reached within 1 deg after %.1f s (sim)\n",
                target_deg, settled_at - t0);
    EXPECT_EQ(rig.commands.back().mode(), msg::AUTOPILOT_TRACKING);
    EXPECT_NEAR(rig.states.back().u_mps(), 1.5, 0.05);
  }
  // The commands carry the path's stamp as their source: data age is traceable.
  EXPECT_GT(rig.commands.back().header().source_stamp_s(), 0.0);
  EXPECT_LE(rig.commands.back().header().source_stamp_s(), rig.commands.back().header().stamp_s());
}

TEST(VehicleAutopilot, KilledAutopilotLeavesTheVehicleNeutralWithinTheTimeout) {
  Rig rig(21);
  ASSERT_TRUE(
      rig.run(40.0, [&] { return !rig.states.empty() && rig.states.back().thrust_n() > 3.0; }))
      << describe(rig) << rig.vehicle().err() << rig.autopilot().err();
  rig.heading = 60 * kDeg;  // turning, so the rudder is off centre when the autopilot dies
  rig.run(3.0, [] { return false; });  // 3 s into the turn
  ASSERT_NE(rig.states.back().rudder_rad(), 0.0) << "the rudder is centred under control";
  const double thrust_before = rig.states.back().thrust_n();
  rig.autopilot().signal(SIGKILL);
  const double killed_at = rig.now();
  rig.states.clear();
  // Neutral: the rudder back at 0 and the propeller's thrust decaying toward 0 (1 s lag).
  double neutral_at = -1.0;
  ASSERT_TRUE(rig.run(10.0,
                      [&] {
                        if (rig.states.empty()) return false;
                        const auto& s = rig.states.back();
                        if (neutral_at < 0 && s.rudder_rad() == 0.0) neutral_at = rig.now();
                        return neutral_at > 0 && s.thrust_n() < 0.5 * thrust_before;
                      }))
      << "never neutral: " << describe(rig) << rig.vehicle().err();
  const double timeout = 0.5;  // taut-vehicle's default command_timeout_s
  std::printf(
      "[ measure ] autopilot SIGKILLed: vehicle rudder neutral after %.2f s (sim), "
      "command timeout %.1f s\n",
      neutral_at - killed_at, timeout);
  EXPECT_GT(neutral_at - killed_at, timeout - 0.1) << "neutral before the timeout";
  EXPECT_LT(neutral_at - killed_at, timeout + 0.5);
  // Counted in the vehicle's Health.
  dds::Reader<msg::Health> health(rig.participant(), dds::topics::kHealth);
  std::vector<msg::Health> hs;
  ASSERT_TRUE(rig.run(10.0, [&] {
    health.take(hs, rig.now());
    for (const auto& h : hs) {
      if (h.component_name() != "taut-vehicle" || h.mode() != "STALE_COMMAND") continue;
      if (runtime::find_counter(h, runtime::Counter::kStaleCommands) == 1u)
        return h.state() == msg::STATE_DEGRADED;
    }
    return false;
  })) << "the vehicle's Health does not report the stale command";
}

TEST(VehicleAutopilot, WithheldPathsDriveTheSafeModesAndBack) {
  const std::string config =
      test::write_temp("autopilot-safe.yaml",
                       test::edited_example("taut-autopilot", "safe_hold_s: 10", "safe_hold_s: 3"));
  Rig rig(22, 4.0, config);
  dds::Reader<msg::Health> health(rig.participant(), dds::topics::kHealth);
  ASSERT_TRUE(rig.run(40.0, [&] {
    return !rig.commands.empty() && rig.commands.back().mode() == msg::AUTOPILOT_TRACKING;
  })) << rig.autopilot().err();
  rig.publishing = false;
  const double stopped = rig.now();
  ASSERT_TRUE(rig.run(5.0, [&] { return rig.commands.back().mode() == msg::AUTOPILOT_SAFE_HOLD; }));
  const double hold_after = rig.now() - stopped;
  EXPECT_NEAR(rig.commands.back().speed_ref_mps(), 0.8, 1e-9);
  ASSERT_TRUE(rig.run(8.0, [&] { return rig.commands.back().mode() == msg::AUTOPILOT_SAFE_STOP; }));
  const double stop_after = rig.now() - stopped;
  EXPECT_EQ(rig.commands.back().thrust_n(), 0.0);
  rig.publishing = true;
  const double resumed = rig.now();
  ASSERT_TRUE(rig.run(5.0, [&] { return rig.commands.back().mode() == msg::AUTOPILOT_TRACKING; }));
  std::printf(
      "[ measure ] paths withheld: SAFE_HOLD after %.2f s, SAFE_STOP after %.2f s, "
      "TRACKING again %.2f s after paths resumed (sim)\n",
      hold_after, stop_after, rig.now() - resumed);
  EXPECT_LT(hold_after, 0.6);  // 3 missed deadlines of 0.1 s, plus a cycle and transport
  EXPECT_NEAR(stop_after, hold_after + 3.0, 0.3);
  // The autopilot's Health says so.
  std::vector<msg::Health> hs;
  auto counter = [&](runtime::Counter c) { return test::health_counter(hs, "taut-autopilot", c); };
  ASSERT_TRUE(rig.run(5.0, [&] {
    health.take(hs, rig.now());
    return counter(runtime::Counter::kResumes) == 1;
  }));
  EXPECT_EQ(counter(runtime::Counter::kSafeHoldEntries), 1);
  EXPECT_EQ(counter(runtime::Counter::kSafeStopEntries), 1);
  std::filesystem::remove(config);
}

// The sonar goes silent: the planner plans on through the last map, so paths keep coming but
// their ping ages. The autopilot's fail-safe takes them as stale once the ping is older than
// max_data_age_s (1 s): the same timing as when it ran on a clock.
TEST(VehicleAutopilot, PathsFromASilentSonarAgeIntoSafeHold) {
  Rig rig(23);
  ASSERT_TRUE(rig.run(40.0, [&] {
    return !rig.commands.empty() && rig.commands.back().mode() == msg::AUTOPILOT_TRACKING;
  })) << rig.autopilot().err();
  rig.frozen_ping_s = rig.now();
  ASSERT_TRUE(rig.run(5.0, [&] { return rig.commands.back().mode() == msg::AUTOPILOT_SAFE_HOLD; }));
  const double hold_after = rig.now() - rig.frozen_ping_s;
  std::printf("[ measure ] ping frozen: SAFE_HOLD after %.2f s (sim), max_data_age_s 1.0\n",
              hold_after);
  EXPECT_GT(hold_after, 1.0);
  EXPECT_LT(hold_after, 1.3);  // a path or state period, and transport
}

// The test as the vehicle and the planner, the autopilot alone: states at 20 Hz, and a path
// (from a map, with its own ping) half a state period after every other state. Each path is
// commanded before the next state is written (by the stamps: the autopilot published it
// first); each state is commanded too. Before, both waited for the autopilot's 20 Hz tick.
TEST(Autopilot, EachFreshPathAndStateIsCommandedAtOnce) {
  constexpr double kWarp = 0.5;  // half a state period is 50 ms of wall time
  const int domain = test::private_domain(27);
  const double epoch = test::epoch_now();
  const runtime::Clock clock(kWarp, epoch);
  auto participant = test::test_participant(domain, kWarp);
  dds::Writer<msg::VehicleState> states(*participant, dds::topics::kVehicleState);
  dds::Writer<msg::PlannedPath> paths(*participant, dds::topics::kPlannedPath);
  dds::Reader<msg::ActuatorCommand> commands(*participant, dds::topics::kActuatorCommand);
  Process autopilot({test::bin("taut-autopilot"), "--domain", std::to_string(domain), "--warp",
                     std::to_string(kWarp), "--epoch", std::to_string(epoch)});
  msg::VehicleState st;
  st.u_mps(1.5);
  std::vector<msg::ActuatorCommand> got;
  std::vector<double> state_stamps, ping_of_path, path_stamps;
  double next_state = clock.now();
  const double until = clock.now() + 30.0;
  bool tracking = false;
  for (int k = 0; clock.now() < until && path_stamps.size() < 80; ++k) {
    std::this_thread::sleep_until(clock.to_wall(next_state));
    commands.take(got, clock.now());
    tracking = tracking || (!got.empty() && got.back().mode() == msg::AUTOPILOT_TRACKING);
    const double now = clock.now();
    states.write(st, now, now, now);
    if (tracking) state_stamps.push_back(now);
    next_state += 0.05;
    if (k % 2 == 0 && tracking) {
      std::this_thread::sleep_until(clock.to_wall(next_state - 0.025));
      msg::PlannedPath p;
      p.status(msg::PATH_OK);
      p.desired_speed_mps(1.5);
      p.map_version(1);
      const double t = clock.now();
      ping_of_path.push_back(t - 0.01);
      path_stamps.push_back(t);
      paths.write(p, t, ping_of_path.back(), now);
    } else if (!tracking) {  // paths from no map until the autopilot tracks
      msg::PlannedPath p;
      p.status(msg::PATH_OK);
      p.desired_speed_mps(1.5);
      paths.write(p, now, now, now);
    }
  }
  ASSERT_GE(path_stamps.size(), 60u) << autopilot.err();
  // What came back after the last write.
  const double last = clock.now();
  while (clock.now() < last + 0.5) {
    commands.take(got, clock.now());
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  std::map<double, double> first_command_of_ping;  // ping -> stamp of its first command
  std::set<double> nav_used;
  for (const auto& c : got) {
    first_command_of_ping.emplace(c.header().source_stamp_s(), c.header().stamp_s());
    nav_used.insert(c.header().nav_stamp_s());
  }
  int late = 0, uncommanded = 0;
  for (std::size_t i = 0; i + 1 < path_stamps.size(); ++i) {
    const auto it = first_command_of_ping.find(ping_of_path[i]);
    if (it == first_command_of_ping.end()) {
      ++uncommanded;
      continue;
    }
    // The next state was written half a period after the path.
    const double next = *std::upper_bound(state_stamps.begin(), state_stamps.end(), path_stamps[i]);
    late += it->second >= next;
  }
  int states_uncommanded = 0;
  for (std::size_t i = 0; i + 1 < state_stamps.size(); ++i)
    states_uncommanded += !nav_used.count(state_stamps[i]);
  std::printf(
      "[ measure ] %zu paths: %d uncommanded, %d commanded only after the next state; %zu states, "
      "%d uncommanded\n",
      path_stamps.size(), uncommanded, late, state_stamps.size(), states_uncommanded);
  EXPECT_EQ(uncommanded, 0);
  EXPECT_LE(late, 1);  // one host stall of 50 ms of wall time is allowed for
  EXPECT_LE(states_uncommanded, 1);
}

}  // namespace
}  // namespace taut
