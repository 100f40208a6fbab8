// Deadlines and liveliness across processes, with the QoS of deploy/qos/taut_qos.xml.
// The measured detection times are printed (and recorded as test properties) for the notes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "common/dds/reader.hpp"
#include "dds_fixture.hpp"

namespace taut {
namespace {
using test::Process;
using Clock = std::chrono::steady_clock;

// The misses a reader should report for the inter-arrival gaps it saw: floor(gap / deadline)
// for each gap, give or take `slack` seconds of timer granularity.
struct ExpectedMisses {
  std::uint64_t low = 0, high = 0;
  double max_gap_s = 0.0;
};
ExpectedMisses expected_misses(const std::vector<dds::SampleMeta>& meta, double deadline_s,
                               double slack_s = 0.003) {
  ExpectedMisses e;
  for (std::size_t i = 1; i < meta.size(); ++i) {
    const double gap = meta[i].reception_wall_s - meta[i - 1].reception_wall_s;
    e.max_gap_s = std::max(e.max_gap_s, gap);
    e.low += static_cast<std::uint64_t>(std::floor(std::max(0.0, gap - slack_s) / deadline_s));
    e.high += static_cast<std::uint64_t>(std::floor((gap + slack_s) / deadline_s));
  }
  return e;
}

TEST(Deadline, OnTimeWritersReportNoFalseMisses) {
  // A miss is only reported for a real gap between arrivals longer than the deadline. On a
  // quiet machine there is none; on a loaded one the scheduler may make a real one, and the
  // count must then match it, neither more nor less.
  const int domain = test::private_domain(3);
  auto p = test::test_participant(domain);
  dds::Reader<msg::PlannedPath> path(*p, dds::topics::kPlannedPath);         // 15 Hz, 100 ms
  dds::Reader<msg::ActuatorCommand> cmd(*p, dds::topics::kActuatorCommand);  // 20 Hz, 75 ms
  Process a({test::bin("taut-test-peer"), "stream", "--domain", std::to_string(domain), "--topic",
             "taut/planned_path", "--rate", "15"});
  Process b({test::bin("taut-test-peer"), "stream", "--domain", std::to_string(domain), "--topic",
             "taut/actuator_command", "--rate", "20"});
  std::vector<msg::PlannedPath> paths;
  std::vector<msg::ActuatorCommand> cmds;
  std::vector<dds::SampleMeta> path_meta, cmd_meta;
  ASSERT_TRUE(test::wait_until(
      [&] {
        path.take(paths, 0.0, &path_meta);
        cmd.take(cmds, 0.0, &cmd_meta);
        return paths.size() >= 45 && cmds.size() >= 60;  // 3 s of each
      },
      20.0));
  // Counters first, then the arrivals they must explain: the last arrival is then recent.
  const auto path_misses = path.counters().deadline_misses.load();
  const auto cmd_misses = cmd.counters().deadline_misses.load();
  const auto pe = expected_misses(path_meta, 0.100);
  const auto ce = expected_misses(cmd_meta, 0.075);
  std::printf(
      "[ measure ] on-time writers: largest gap between arrivals %.1f ms at 15 Hz, "
      "%.1f ms at 20 Hz; misses %llu and %llu\n",
      pe.max_gap_s * 1e3, ce.max_gap_s * 1e3, static_cast<unsigned long long>(path_misses),
      static_cast<unsigned long long>(cmd_misses));
  EXPECT_GE(path_misses, pe.low);
  EXPECT_LE(path_misses, pe.high) << "false misses at 15 Hz; largest gap " << pe.max_gap_s;
  EXPECT_GE(cmd_misses, ce.low);
  EXPECT_LE(cmd_misses, ce.high) << "false misses at 20 Hz; largest gap " << ce.max_gap_s;
  EXPECT_EQ(path.counters().liveliness_changes, 0u);
  // The reader's longest gap, which Health carries, is the same arrivals' longest gap.
  EXPECT_NEAR(path.counters().max_gap_s, pe.max_gap_s, 1e-9);
  EXPECT_NEAR(cmd.counters().max_gap_s, ce.max_gap_s, 1e-9);
}

TEST(Deadline, StalledWriterIsCountedAndLosesLiveliness) {
  const int domain = test::private_domain(4);
  auto p = test::test_participant(domain);
  dds::Reader<msg::VehicleState> state(*p, dds::topics::kVehicleState);  // 75 ms, lease 500 ms
  Process peer({test::bin("taut-test-peer"), "stream", "--domain", std::to_string(domain),
                "--topic", "taut/vehicle_state", "--rate", "20", "--stall-after", "40"});
  std::vector<msg::VehicleState> got;
  std::vector<dds::SampleMeta> meta;
  Clock::time_point last_arrival;
  auto poll = [&] {
    if (state.take(got, 0.0, &meta) > 0) last_arrival = Clock::now();
  };
  // The on-time part (40 samples, some written before the match): the misses so far are
  // only those real gaps explain.
  ASSERT_TRUE(test::wait_until(
      [&] {
        poll();
        return peer.out().find("stalled after 40") != std::string::npos;
      },
      20.0))
      << peer.err();
  poll();
  const auto before = state.counters().deadline_misses.load();
  const auto explained = expected_misses(meta, 0.075);
  EXPECT_LE(before, explained.high)
      << "misses while the writer was on time; largest gap " << explained.max_gap_s;
  ASSERT_TRUE(test::wait_until(
      [&] {
        poll();
        return state.counters().deadline_misses > before;
      },
      5.0));
  const double miss_after = test::since(last_arrival);
  EXPECT_LE(got.size(), 40u) << "a sample after the stall";
  ASSERT_TRUE(test::wait_until([&] { return state.counters().liveliness_changes > 0; }, 5.0));
  const double lost_after = test::since(last_arrival);
  std::printf(
      "stalled writer: first deadline miss %.0f ms, liveliness lost %.0f ms after the "
      "last sample (deadline 75 ms, lease 500 ms)\n",
      miss_after * 1e3, lost_after * 1e3);
  ::testing::Test::RecordProperty("deadline_miss_ms", static_cast<int>(miss_after * 1e3));
  ::testing::Test::RecordProperty("liveliness_lost_ms", static_cast<int>(lost_after * 1e3));
  EXPECT_LT(miss_after, 0.5);
  EXPECT_GT(lost_after, 0.3) << "liveliness lost before the lease could expire";
  EXPECT_LT(lost_after, 1.5);
  // The timer re-arms every period while nothing comes.
  const auto misses = state.counters().deadline_misses.load();
  ASSERT_TRUE(
      test::wait_until([&] { return state.counters().deadline_misses >= misses + 3; }, 2.0));
  EXPECT_EQ(state.counters().alive_writers, 0u);
}

TEST(Liveliness, KilledWriterIsNoticedWithinTheLease) {
  const int domain = test::private_domain(5);
  auto p = test::test_participant(domain);
  auto state_reader =
      std::make_unique<dds::Reader<msg::VehicleState>>(*p, dds::topics::kVehicleState);
  auto& state = *state_reader;
  const auto shm_before = test::shm_files();
  Process peer({test::bin("taut-test-peer"), "stream", "--domain", std::to_string(domain),
                "--topic", "taut/vehicle_state", "--rate", "20"});
  std::vector<msg::VehicleState> got;
  ASSERT_TRUE(test::wait_until(
      [&] {
        state.take(got, 0.0);
        return got.size() >= 10;
      },
      20.0));
  EXPECT_EQ(state.counters().alive_writers, 1u);
  const auto killed = Clock::now();
  peer.signal(SIGKILL);
  ASSERT_TRUE(test::wait_until([&] { return state.counters().liveliness_changes > 0; }, 5.0));
  const double lost_after = test::since(killed);
  ASSERT_TRUE(test::wait_until([&] { return state.counters().matched == 0; }, 10.0));
  const double unmatched_after = test::since(killed);
  std::printf(
      "SIGKILLed writer: liveliness lost %.0f ms, writer dropped %.0f ms after the kill "
      "(lease 500 ms, participant lease 3 s)\n",
      lost_after * 1e3, unmatched_after * 1e3);
  ::testing::Test::RecordProperty("kill_liveliness_ms", static_cast<int>(lost_after * 1e3));
  ::testing::Test::RecordProperty("kill_unmatched_ms", static_cast<int>(unmatched_after * 1e3));
  EXPECT_LT(lost_after, 1.5);
  EXPECT_LT(unmatched_after, 6.0);
  EXPECT_EQ(state.counters().alive_writers, 0u);
  // A killed process cannot delete its shared-memory segments; ours are still in use.
  state_reader.reset();
  p.reset();
  test::remove_shm_files_except(shm_before);
}

}  // namespace
}  // namespace taut
