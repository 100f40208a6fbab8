// Hostile and careless input to every binary: options that are not numbers or out of range,
// files that are not files (FIFO, device, directory), too large, of two documents or of
// thousands of unknown keys, configs whose values contradict each other, names that are
// paths. Each case must end in exit 2 within a few seconds with a message naming the option,
// or the file (and line and key), and what was expected; none aborts or hangs.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "tests/component/dds_fixture.hpp"
#include "tests/support/process.hpp"

namespace taut::test {
namespace {

namespace fs = std::filesystem;

struct Case {
  std::vector<std::string> argv;  // argv[0]: a program in the build's bin/
  std::string expected;           // in stderr
};

class HostileInputs : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("taut-hostile-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "a-directory");
    ASSERT_EQ(::mkfifo(path("fifo.yaml").c_str(), 0600), 0);
    sonar_ = run({bin("taut-sonar"), "--print-example-config"}, 10).out;
    modeller_ = run({bin("taut-modeller"), "--print-example-config"}, 10).out;
    ASSERT_NE(sonar_.find("range_min_m: 1 "), std::string::npos) << sonar_;
    mission_ = slurp(std::string(TAUT_SOURCE_DIR) + "/deploy/missions/fig6a.yaml");
    ASSERT_NE(mission_.find("name: fig6a\n"), std::string::npos);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::string file(const std::string& name, const std::string& text) const {
    std::ofstream(path(name)) << text;
    return path(name);
  }
  static std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    if (at == std::string::npos) ADD_FAILURE() << "no '" << from << "' to replace";
    return at == std::string::npos ? text : text.replace(at, from.size(), to);
  }
  // The 1-based line of the first line of `text` that starts with `key` (after indentation).
  static std::string line_of(const std::string& text, const std::string& key) {
    std::istringstream in(text);
    int n = 0;
    for (std::string l; std::getline(in, l);) {
      ++n;
      const auto first = l.find_first_not_of(' ');
      if (first != std::string::npos && l.compare(first, key.size(), key) == 0)
        return std::to_string(n);
    }
    ADD_FAILURE() << "no line starting with '" << key << "'";
    return "?";
  }
  // Each case: exit 2 within 10 s (a hang is a failure, not a wait), the expected text.
  static void expect_refused(const std::vector<Case>& cases) {
    for (const auto& c : cases) {
      std::string cmd;
      for (const auto& a : c.argv) cmd += a + " ";
      SCOPED_TRACE(cmd);
      std::vector<std::string> argv = c.argv;
      argv[0] = bin(argv[0]);
      const auto t0 = std::chrono::steady_clock::now();
      const auto r = run(argv, 10);
      EXPECT_EQ(r.code, 2) << "stdout: " << r.out << "\nstderr: " << r.err;
      EXPECT_NE(r.err.find(c.expected), std::string::npos)
          << "expected '" << c.expected << "' in stderr: " << r.err;
      EXPECT_LT(since(t0), 10.0);
    }
  }

  fs::path dir_;
  std::string sonar_, modeller_, mission_;
};

TEST_F(HostileInputs, OptionsOutOfTypeOrRangeNameTheOption) {
  const std::string mission = std::string(TAUT_SOURCE_DIR) + "/deploy/missions/fig6a.yaml";
  const std::string scenario = std::string(TAUT_SOURCE_DIR) + "/deploy/scenarios/fig6a.yaml";
  const std::string system = std::string(TAUT_SOURCE_DIR) + "/deploy/systems/local.yaml";
  const std::string number = "expected a number from";
  const std::string integer = "expected an integer from";
  expect_refused({
      {{"taut", "run", mission, "--warp", "abc"}, "option --warp: " + number},
      {{"taut", "run", mission, "--warp", "0"}, "option --warp: " + number},
      {{"taut", "run", mission, "--warp", "1e9"}, "option --warp: " + number},
      {{"taut", "run", mission, "--warp", "nan"}, "option --warp: " + number},
      {{"taut", "run", mission, "--timeout", "abc"}, "option --timeout: " + number},
      {{"taut", "run", mission, "--timeout", "-1"}, "option --timeout: " + number},
      {{"taut", "run", mission, "--domain", "4294967366"}, "option --domain: " + integer},
      {{"taut", "run", mission, "--domain", "-1"}, "option --domain: " + integer},
      {{"taut", "run", mission, "--domain", "233"}, "option --domain: " + integer},
      {{"taut", "run", mission, "--epoch", "1e300"}, "option --epoch: " + number},
      {{"taut", "run", mission, "--seed", "-5"}, "option --seed: " + integer},
      {{"taut", "run", mission, "--seed", "1.5"}, "option --seed: " + integer},
      {{"taut", "run", mission, "--nice", "50"}, "option --nice: " + integer},
      {{"taut", "run", mission, "--rt-priority", "99"}, "option --rt-priority: " + integer},
      {{"taut", "run", mission, "--start-timeout", "0"}, "option --start-timeout: " + number},
      {{"taut", "soak", "--minutes", "abc"}, "option --minutes: " + number},
      {{"taut", "soak", "--minutes", "0"}, "option --minutes: " + number},
      {{"taut", "launch", system, "--for", "abc"}, "option --for: " + number},
      {{"taut", "launch", system, "--for", "-1"}, "option --for: " + number},
      {{"taut", "launch", system, "--epoch", "abc"}, "option --epoch: " + number},
      {{"taut", "plan", "--scenario", scenario, "--clearance", "1e308"},
       "option --clearance: " + number},
      {{"taut", "plan", "--scenario", scenario, "--clearance", "inf"},
       "option --clearance: " + number},
      {{"taut", "plan", "--scenario", scenario, "--speed", "0"}, "option --speed: " + number},
      {{"taut", "goal", "--to", "1e308,0"}, "--to 1e308,0 is beyond the scenario bound"},
      {{"taut", "goal", "--to", "abc"}, "--to X,Y is required"},
      {{"taut", "goal", "--to", "10,0", "--speed", "-5"}, "option --speed: " + number},
      {{"taut", "goal", "--to", "10,0", "--clearance", "1e20"}, "option --clearance: " + number},
      {{"taut", "goal", "--to", "10,0", "--tolerance", "0"}, "option --tolerance: " + number},
      {{"taut", "goal", "--to", "10,0", "--current", "100,0"}, "--current: expected SPEED"},
      {{"taut", "sim", mission, "--batch", "-1"}, "option --batch: " + integer},
      {{"taut", "sim", mission, "--jobs", "0"}, "option --jobs: " + integer},
      {{"taut", "sim", mission, "--jobs", "1000"}, "option --jobs: " + integer},
      {{"taut", "topic", "echo", "taut/health", "--count", "-1"}, "option --count: " + integer},
      {{"taut", "topic", "echo", "taut/health", "--max-array", "abc"},
       "option --max-array: " + integer},
      {{"taut", "topic", "hz", "taut/health", "--window", "1"}, "option --window: " + integer},
      {{"taut", "health", "--wait", "abc"}, "option --wait: " + number},
      {{"taut", "scenario", "random", "--obstacles", "-3"}, "option --obstacles: " + integer},
      {{"taut", "scenario", "random", "--length", "0"}, "option --length: " + number},
      {{"taut", "replay", "/nonexistent", "--speed", "0"}, "option --speed: " + number},
      {{"taut-planner", "--warp", "abc"}, "option --warp: " + number},
      {{"taut-planner", "--domain", "999"}, "option --domain: " + integer},
      {{"taut-planner", "--run-for", "-1"}, "option --run-for: " + number},
      {{"taut-sonar", "--epoch", "abc"}, "option --epoch: " + number},
      {{"taut-vehicle", "--warp", "1e308"}, "option --warp: " + number},
  });
}

TEST_F(HostileInputs, FilesThatAreNotFilesOrTooLargeAreRefusedUnread) {
  std::string big(5u << 20, '#');
  const std::string huge = file("huge.yaml", big);
  expect_refused({
      {{"taut-sonar", "--validate-config", path("fifo.yaml")}, "fifo.yaml: is a FIFO"},
      {{"taut-sonar", "--validate-config", "/dev/zero"}, "/dev/zero: is a device"},
      {{"taut-modeller", "--validate-config", path("a-directory")}, "is a directory"},
      {{"taut-planner", "--validate-config", huge}, "above the limit of 4194304 bytes"},
      {{"taut-planner", "--validate-config", path("nowhere.yaml")}, "nowhere.yaml: cannot read"},
      {{"taut-vehicle", "--config", path("fifo.yaml")}, "fifo.yaml: is a FIFO"},
      {{"taut", "run", path("fifo.yaml")}, "fifo.yaml: is a FIFO"},
      {{"taut", "sim", "/dev/zero"}, "/dev/zero: is a device"},
      {{"taut", "launch", path("fifo.yaml")}, "fifo.yaml: is a FIFO"},
      {{"taut", "launch", path("a-directory")}, "is a directory"},
      {{"taut", "plan", "--scenario", path("fifo.yaml")}, "fifo.yaml: is a FIFO"},
      {{"taut", "plan", "--scenario", huge}, "above the limit"},
  });
}

TEST_F(HostileInputs, ContentsThatContradictOrOverflowNameFileLineAndKey) {
  const std::string two_docs = file("two.yaml", sonar_ + "---\nrate_hz: 1\n");
  std::string unknown = modeller_;
  for (int i = 0; i < 5000; ++i) unknown += "junk_key_" + std::to_string(i) + ": 1\n";
  const std::string many = file("unknown.yaml", unknown);
  const std::string ranges =
      file("ranges.yaml", replaced(replaced(sonar_, "range_min_m: 1 ", "range_min_m: 40 "),
                                   "range_max_m: 100 ", "range_max_m: 30 "));
  const std::string no_scenario =
      file("no-scenario.yaml", replaced(sonar_, "scenario: \"deploy/scenarios/fig6a.yaml\"",
                                        "scenario: \"deploy/scenarios/nowhere.yaml\""));
  const std::string no_known =
      file("no-known.yaml", replaced(modeller_, "known_obstacles_scenario: \"\"",
                                     "known_obstacles_scenario: \"nowhere/known.yaml\""));
  const std::string syntax = file("syntax.yaml", "rate_hz: [1, 2\nscenario: x\n");
  const std::string path_name =
      file("path-name.yaml", replaced(mission_, "name: fig6a\n", "name: \"../../x\"\n"));
  const std::string empty_name =
      file("empty-name.yaml", replaced(mission_, "name: fig6a\n", "name: \"\"\n"));
  const std::string dots = file("dots.yaml", replaced(mission_, "name: fig6a\n", "name: ..\n"));
  const std::string local = slurp(std::string(TAUT_SOURCE_DIR) + "/deploy/systems/local.yaml");
  const std::string no_qos =
      file("no-qos.yaml", replaced(local, "qos_file: \"\"", "qos_file: \"nowhere.xml\""));
  expect_refused({
      {{"taut", "launch", no_qos}, "no-qos.yaml:5: qos_file: 'nowhere.xml' cannot read it"},
      // Copied away from share/taut/systems, its ../config/ files are still found there: only
      // the QoS file is refused, naming where it was looked for.
      {{"taut", "launch", no_qos},
       "nowhere.xml' cannot read it: No such file or directory (looked at "},
      {{"taut-sonar", "--validate-config", two_docs}, ": a second YAML document: a file holds one"},
      {{"taut-modeller", "--validate-config", many}, "and 4980 more problems"},
      {{"taut-modeller", "--validate-config", many}, "junk_key_0: unknown key"},
      {{"taut-sonar", "--validate-config", ranges}, "sonar.range_min_m: must be below"},
      {{"taut-sonar", "--validate-config", no_scenario},
       no_scenario + ":" + line_of(sonar_, "scenario:") +
           ": scenario: 'deploy/scenarios/nowhere.yaml': no such file (looked in "},
      {{"taut-modeller", "--validate-config", no_known},
       no_known + ":" + line_of(modeller_, "known_obstacles_scenario:") +
           ": known_obstacles_scenario: 'nowhere/known.yaml': no such file (looked in "},
      {{"taut-sonar", "--validate-config", syntax}, "syntax.yaml:2:"},
      {{"taut", "run", path_name}, "path-name.yaml:4: name: '../../x': use only letters"},
      {{"taut", "sim", path_name}, "name: '../../x'"},
      {{"taut", "sim", empty_name}, "empty-name.yaml:4: name"},
      {{"taut", "sim", dots}, "dots.yaml:4: name"},
  });
  // Nothing was written outside the temp dir for the path-like name.
  EXPECT_FALSE(fs::exists(dir_.parent_path().parent_path() / "x"));
}

}  // namespace
}  // namespace taut::test

namespace taut::test {
namespace {

// Two missions on one domain cross-talk (each vehicle follows both planners): a run refuses a
// domain where a Taut system already flies, before it starts or writes anything.
// `--config COMPONENT=FILE` (taut sim and taut run): a component that does not exist, a file
// that is not there or not a file, and a file its component refuses, by line and key.
TEST_F(HostileInputs, ConfigFilesAreCheckedBeforeAnythingFlies) {
  const std::string mission = std::string(TAUT_SOURCE_DIR) + "/deploy/missions/fig6a.yaml";
  const std::string bad =
      file("bad-sonar.yaml", replaced(sonar_, "range_min_m: 1 ", "range_mn_m: 1 "));
  const std::string out = path("out");
  std::vector<Case> cases;
  cases.push_back({{"taut", "soak", "--mission", mission, "--out", out, "--config", "sonar=" + bad},
                   bad + ":12: sonar.range_mn_m: unknown key (did you mean 'range_min_m'?)"});
  for (const char* tool : {"sim", "run"}) {
    cases.push_back({{"taut", tool, mission, "--out", out, "--config", "radar=" + bad},
                     "--config: no component 'radar' (expected vehicle, sonar, modeller"});
    cases.push_back({{"taut", tool, mission, "--out", out, "--config", "sonar"},
                     "--config: expected COMPONENT=FILE, got 'sonar'"});
    cases.push_back(
        {{"taut", tool, mission, "--out", out, "--config", "sonar=" + bad + ",sonar=" + bad},
         "--config: sonar is given twice"});
    cases.push_back(
        {{"taut", tool, mission, "--out", out, "--config", "sonar=" + path("a-directory")},
         "--config sonar=" + path("a-directory") + ": "});
    cases.push_back({{"taut", tool, mission, "--out", out, "--config", "sonar=" + bad},
                     bad + ":12: sonar.range_mn_m: unknown key (did you mean 'range_min_m'?)"});
  }
  expect_refused(cases);
}

// The file is what the component flies: a sonar of 12 m range, from a --config file, sees the
// obstacles too late to keep the clearance it keeps with the shipped 100 m.
TEST_F(HostileInputs, AConfigFileIsWhatTheComponentFlies) {
  const std::string mission = std::string(TAUT_SOURCE_DIR) + "/deploy/missions/fig6a.yaml";
  const std::string shortsighted =
      file("short-sonar.yaml", replaced(sonar_, "range_max_m: 100 ", "range_max_m: 12 "));
  const auto near = run({bin("taut"), "sim", mission, "--no-plots", "--out", path("near"),
                         "--config", "sonar=" + shortsighted},
                        60);
  ASSERT_EQ(near.code, 0) << near.err;
  const auto normal = run({bin("taut"), "sim", mission, "--no-plots", "--out", path("normal")}, 60);
  ASSERT_EQ(normal.code, 0) << normal.err;
  EXPECT_NE(near.out.find("(required 9.00 m: VIOLATED)"), std::string::npos) << near.out;
  EXPECT_NE(normal.out.find("(required 9.00 m: ok)"), std::string::npos) << normal.out;
}

TEST(SameDomain, ARunRefusesADomainWhereAnotherSystemFlies) {
  Process planner({bin("taut-planner"), "--domain", "88"});
  const auto up = run(
      {bin("taut"), "health", "--domain", "88", "--wait", "15", "--expect", "taut-planner"}, 20);
  ASSERT_EQ(up.code, 0) << up.out << up.err << planner.err();
  const std::string out =
      (std::filesystem::temp_directory_path() / ("taut-same-domain-" + std::to_string(::getpid())))
          .string();
  const auto r =
      run({bin("taut"), "run", std::string(TAUT_SOURCE_DIR) + "/deploy/missions/fig6a.yaml",
           "--domain", "88", "--out", out},
          20);
  EXPECT_EQ(r.code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("DDS domain 88 is in use by another Taut system (taut-planner"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(out + "/config")) << "nothing is written for a refused run";
  std::filesystem::remove_all(out);
}

}  // namespace
}  // namespace taut::test

namespace taut::test {
namespace {

// Issue 33, item 8: a file named inside another file (a mission's or the sonar's `scenario`, the
// modeller's `known_obstacles_scenario`, the vehicle judge's `scenario`) that is missing, a
// directory or a device is named with the referring file, line and key; a system file naming
// a participant profile that the QoS file does not have is refused before anything starts.
TEST_F(HostileInputs, AFileNamedInAnotherIsNamedWithTheReferringFileLineAndKey) {
  const std::string to_dir = file(
      "to-dir.yaml",
      replaced(mission_, "scenario: deploy/scenarios/fig6a.yaml", "scenario: " + dir_.string()));
  const std::string to_device = file(
      "to-device.yaml",
      replaced(sonar_, "scenario: \"deploy/scenarios/fig6a.yaml\"", "scenario: \"/dev/null\""));
  const std::string known_dir =
      file("known-dir.yaml", replaced(modeller_, "known_obstacles_scenario: \"\"",
                                      "known_obstacles_scenario: \"" + dir_.string() + "\""));
  const std::string local = slurp(std::string(TAUT_SOURCE_DIR) + "/deploy/systems/local.yaml");
  ASSERT_NE(local.find("participant_profile:"), std::string::npos) << local;
  std::string no_profile = local;
  no_profile = std::regex_replace(no_profile, std::regex("participant_profile: [^\n]*"),
                                  "participant_profile: no.such.profile");
  no_profile = std::regex_replace(no_profile, std::regex("\\.\\./config/"),
                                  std::string(TAUT_SOURCE_DIR) + "/deploy/config/");
  const std::string profile_file = file("no-profile.yaml", no_profile);
  expect_refused({
      {{"taut", "sim", to_dir, "--out", path("out")},
       to_dir + ":" + line_of(mission_, "scenario:") + ": scenario: '" + dir_.string() +
           "' is a directory, not a file"},
      {{"taut-sonar", "--validate-config", to_device},
       to_device + ":" + line_of(sonar_, "scenario:") +
           ": scenario: '/dev/null' is a device, not a regular file"},
      {{"taut-modeller", "--validate-config", known_dir},
       known_dir + ":" + line_of(modeller_, "known_obstacles_scenario:") +
           ": known_obstacles_scenario: '" + dir_.string() + "' is a directory, not a file"},
      {{"taut", "launch", profile_file},
       profile_file + ":" + line_of(no_profile, "participant_profile:") +
           ": participant_profile: "},
      {{"taut", "launch", profile_file}, " has no participant profile 'no.such.profile'"},
  });
  // Refused before anything started.
  const auto r = run({bin("taut"), "launch", profile_file}, 10);
  EXPECT_EQ(r.out.find("started, pid"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace taut::test
