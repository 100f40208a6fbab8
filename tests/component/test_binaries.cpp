// Every component binary: self-documentation, config validation with exact errors, and a
// run on its example config alone on a domain: Health published, no error, clean stop.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>

#include "common/dds/reader.hpp"
#include "dds_fixture.hpp"

namespace taut {
namespace {
using test::Process;

const std::vector<std::string> kComponents = {"taut-sonar", "taut-modeller", "taut-planner",
                                              "taut-autopilot", "taut-vehicle"};

TEST(Binaries, ExampleConfigValidatesAndHelpDocumentsFlags) {
  for (const auto& c : kComponents) {
    SCOPED_TRACE(c);
    const auto example = test::run({test::bin(c), "--print-example-config"});
    ASSERT_EQ(example.code, 0) << example.err;
    const std::string path = test::write_temp(c + ".yaml", example.out);
    const auto valid = test::run({test::bin(c), "--validate-config", path});
    EXPECT_EQ(valid.code, 0) << valid.err;
    EXPECT_EQ(valid.out, path + ": valid " + c + " config\n");
    const auto help = test::run({test::bin(c), "--help"});
    EXPECT_EQ(help.code, 0);
    for (const char* flag : {"--config", "--domain", "--validate-config", "--print-example-config",
                             "--print-interface", "--help", "--warp"}) {
      EXPECT_NE(help.out.find(flag), std::string::npos) << flag;
    }
    const auto iface = test::run({test::bin(c), "--print-interface"});
    EXPECT_EQ(iface.code, 0);
    EXPECT_NE(iface.out.find("topic: taut/health"), std::string::npos) << iface.out;
    std::filesystem::remove(path);
  }
}

// Every `taut` command and command group answers --help on stdout with exit 0.
TEST(Binaries, EveryTautCommandAnswersHelp) {
  const std::vector<std::vector<std::string>> commands = {{"topic"},
                                                          {"topic", "list"},
                                                          {"topic", "echo"},
                                                          {"topic", "hz"},
                                                          {"health"},
                                                          {"run"},
                                                          {"sim"},
                                                          {"soak"},
                                                          {"plot"},
                                                          {"export"},
                                                          {"replay"},
                                                          {"launch"},
                                                          {"plan"},
                                                          {"scenario"},
                                                          {"scenario", "random"},
                                                          {"goal"},
                                                          {"security"},
                                                          {"security", "init"},
                                                          {"security", "issue"},
                                                          {"security", "check"}};
  for (const auto& c : commands) {
    std::vector<std::string> argv{test::bin("taut")};
    argv.insert(argv.end(), c.begin(), c.end());
    argv.push_back("--help");
    const auto r = test::run(argv);
    SCOPED_TRACE(c.size() > 1 ? c[0] + " " + c[1] : c[0]);
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("usage: taut " + c[0]), std::string::npos) << r.out;
  }
}

TEST(Binaries, BadConfigIsRefusedWithTheExactError) {
  const std::string bad = test::write_temp(
      "bad.yaml", test::edited_example("taut-planner", "rate_hz: 15", "rate_hz: fast"));
  const auto r = test::run({test::bin("taut-planner"), "--config", bad, "--domain",
                            std::to_string(test::private_domain(10))});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, bad + ":2: rate_hz: expected a number in [1, 100], got 'fast'\n");
  // The binary's own example config plus one misspelt key.
  const std::string example = test::run({test::bin("taut-vehicle"), "--print-example-config"}).out;
  const auto example_lines = std::count(example.begin(), example.end(), '\n');
  const std::string unknown = test::write_temp("unknown.yaml", example + "rate: 3\n");
  const auto u = test::run({test::bin("taut-vehicle"), "--validate-config", unknown});
  EXPECT_EQ(u.code, 2);
  EXPECT_EQ(
      u.err,
      unknown + ":" + std::to_string(example_lines + 1) +
          ": rate: unknown key (did you mean 'rate_hz'?); known keys here: rate_hz, "
          "step_s, command_timeout_s, depth_m, start, current, navigation, judge, checkpoint, "
          "contacts\n");
  const std::string missing = test::write_temp("missing.yaml", "{}\n");
  const auto m = test::run({test::bin("taut-sonar"), "--config", missing});
  EXPECT_EQ(m.code, 2);
  EXPECT_EQ(m.err, missing + ":1: rate_hz: missing key; expected a number in [0.1, 100]\n" +
                       missing + ":1: rate_limit: missing key; expected one of: warn, enforce\n" +
                       missing + ":1: scenario: missing key; expected a string\n" + missing +
                       ":1: max_state_age_s: missing key; expected a number in [0.01, 10]\n" +
                       missing + ":1: sonar: missing key; expected a mapping\n");
  const auto arg = test::run({test::bin("taut-sonar"), "--domian", "3"});
  EXPECT_EQ(arg.code, 2);
  EXPECT_EQ(arg.err,
            "taut-sonar: unknown option --domian (did you mean --domain?)\n"
            "try 'taut-sonar --help'\n");
  for (const auto& f : {bad, unknown, missing}) std::filesystem::remove(f);
}

// `taut export --mcap`: a missing recording is named, and --mcap does not mix with one topic's
// options.
TEST(Binaries, ExportToMcapRefusesBadUse) {
  const auto missing = test::run(
      {test::bin("taut"), "export", "/nonexistent-run", "--mcap", "/tmp/taut-unused.mcap"});
  EXPECT_EQ(missing.code, 2);
  EXPECT_EQ(missing.err, "taut export: /nonexistent-run/recording.sqlite: no such file\n");
  const auto mixed = test::run({test::bin("taut"), "export", "/nonexistent-run", "--mcap",
                                "/tmp/taut-unused.mcap", "--topic", "taut/health"});
  EXPECT_EQ(mixed.code, 2);
  EXPECT_NE(mixed.err.find("--mcap writes every topic"), std::string::npos) << mixed.err;
  EXPECT_FALSE(std::filesystem::exists("/tmp/taut-unused.mcap"));
}

TEST(Binaries, PlanRefusesAStartOrGoalInsideAnObstacleOrOutOfBounds) {
  const std::string fig6a = std::string(TAUT_SOURCE_DIR) + "/deploy/scenarios/fig6a.yaml";
  const auto inside = test::run({test::bin("taut"), "plan", "--scenario", fig6a, "--to", "90,-15"});
  EXPECT_EQ(inside.code, 2);
  EXPECT_EQ(inside.err,
            "taut plan: --to: the goal (90, -15) lies inside obstacle 'OB1' of fig6a\n");
  const auto far = test::run({test::bin("taut"), "plan", "--scenario", fig6a, "--from", "2e6,0"});
  EXPECT_EQ(far.code, 2);
  EXPECT_EQ(far.err,
            "taut plan: --from: the start (2e+06, 0) is out of bounds (each coordinate within "
            "+-1e+06 m, as in scenario files)\n");
  // Within d_c of an obstacle but outside it: planned, with the way out first.
  const auto near = test::run({test::bin("taut"), "plan", "--scenario", fig6a, "--from", "67,-15"});
  EXPECT_EQ(near.code, 0) << near.err;
  EXPECT_NE(near.out.find("ESCAPING"), std::string::npos) << near.out;
}

TEST(Binaries, EachRunsAloneOnItsExampleConfigAndStopsCleanly) {
  const auto shm_before = test::shm_files();
  for (const auto& c : kComponents) {
    SCOPED_TRACE(c);
    const int domain = test::private_domain(11);
    const std::string config =
        test::write_temp(c + ".yaml", test::run({test::bin(c), "--print-example-config"}).out);
    std::vector<msg::Health> health;
    {
      auto p = test::test_participant(domain);
      dds::Reader<msg::Health> reader(*p, dds::topics::kHealth);
      Process proc({test::bin(c), "--config", config, "--domain", std::to_string(domain)});
      // Two Health samples while ACTIVE, a second apart: it runs, and keeps running.
      ASSERT_TRUE(test::wait_until(
          [&] {
            reader.take(health, 0.0);
            return std::count_if(health.begin(), health.end(), [](const msg::Health& h) {
                     return h.state() == msg::STATE_ACTIVE;
                   }) >= 2;
          },
          15.0))
          << proc.err();
      const auto t0 = std::chrono::steady_clock::now();
      proc.signal(SIGINT);
      const int code = proc.wait(5.0);
      const double stop_s = test::since(t0);
      EXPECT_EQ(code, 0) << proc.err();
      EXPECT_LT(stop_s, 1.0) << "SIGINT took " << stop_s << " s";
      std::printf("%s stopped %.0f ms after SIGINT\n", c.c_str(), stop_s * 1e3);
      test::wait_until(
          [&] {
            reader.take(health, 0.0);
            return !health.empty() && health.back().state() == msg::STATE_FINALIZED;
          },
          2.0);
      ASSERT_FALSE(health.empty());
      EXPECT_EQ(health.back().state(), msg::STATE_FINALIZED) << "no last Health on the way out";
      for (const auto& h : health) {
        EXPECT_EQ(h.component_name(), c);
        EXPECT_EQ(h.errors(), 0u) << h.last_error();
        for (const auto& t : h.topics()) {
          EXPECT_EQ(t.deadline_misses(), 0u) << t.topic();
          EXPECT_EQ(t.rejected(), 0u) << t.topic();
        }
      }
      EXPECT_EQ(proc.err().find("Error"), std::string::npos) << proc.err();
    }
    std::filesystem::remove(config);
  }
  // Every entity deleted: no shared-memory file of theirs (nor of ours) is left behind.
  const auto left = test::left_shm_files(shm_before);
  EXPECT_TRUE(left.empty()) << "left in /dev/shm: " << left.front();
}

TEST(Binaries, TimeWarpScalesEveryRate) {
  // Health is 1 Hz of sim time: at warp 4 it comes at 4 Hz of wall time. Health is transient
  // local, so the reader may get the last one written before it joined at once, beside the
  // first live one (an interval of 0.3 ms, seen in CI): over 6 s that adds at most 1/6 Hz.
  const std::string domain = std::to_string(test::private_domain(13));
  Process proc({test::bin("taut-vehicle"), "--domain", domain, "--warp", "4"});
  const auto r = test::run({test::bin("taut"), "topic", "hz", "taut/health", "--domain", domain,
                            "--count", "6", "--timeout", "15"},
                           30.0);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto at = r.out.rfind("average rate: ");
  ASSERT_NE(at, std::string::npos) << r.out;
  EXPECT_NEAR(std::stod(r.out.substr(at + 14)), 4.0, 0.3) << r.out;
  proc.signal(SIGTERM);
  EXPECT_EQ(proc.wait(5.0), 0);
}

}  // namespace
}  // namespace taut
