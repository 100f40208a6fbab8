// Config loading: every kind of bad input gives one exact line naming file, line, key and
// what was expected; the example config loads back to the defaults.
#include <gtest/gtest.h>

#include <cctype>

#include "common/config/config.hpp"
#include "common/launch/system.hpp"

namespace {
using taut::config::ConfigError;

struct Noise {
  double sigma_m = 0.5;
  bool enabled = true;
  template <class V>
  void describe(V& v) {
    v.number("sigma_m", sigma_m, 0.0, 10.0, "position noise");
    v.flag("enabled", enabled, "add noise");
  }
};

struct Point {
  std::string name = "p";
  std::vector<double> xy_m{0.0, 0.0};
  template <class V>
  void describe(V& v) {
    v.text("name", name, "point name");
    v.numbers("xy_m", xy_m, 2, 2, -1e6, 1e6, "north, east");
  }
};

struct Params {
  double rate_hz = 15.0;
  int beams = 256;
  std::string mode = "pid";
  double min_range_m = 1.0;
  double max_range_m = 100.0;
  Noise noise;
  std::vector<Point> points{Point{}};
  template <class V>
  void describe(V& v) {
    v.number("rate_hz", rate_hz, 0.1, 50.0, "ping rate");
    v.integer("beams", beams, 1, 4096, "beam count");
    v.choice("mode", mode, {"pid", "ism"}, "controller");
    v.number("min_range_m", min_range_m, 0.0, 1000.0, "");
    v.number("max_range_m", max_range_m, 0.0, 1000.0, "");
    v.section("noise", noise, "noise model");
    v.list("points", points, 1, "waypoints");
  }
  void validate(taut::config::Checker& c) const {
    c.require(max_range_m > min_range_m, "max_range_m", "must be greater than min_range_m");
  }
};

const char* kGood = R"(rate_hz: 10
beams: 128
mode: ism
min_range_m: 2
max_range_m: 90
noise:
  sigma_m: 0.25
  enabled: false
points:
  - name: a
    xy_m: [1, 2]
  - name: b
    xy_m: [3.5, -4]
)";

std::string first_problem(const std::string& yaml) {
  try {
    taut::config::load_string<Params>(yaml, "cfg.yaml");
  } catch (const ConfigError& e) {
    return e.problems().at(0);
  }
  return "(no error)";
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  if (at == std::string::npos) throw std::logic_error("test bug: no " + from);
  return s.replace(at, from.size(), to);
}

TEST(Config, LoadsEveryKind) {
  const Params p = taut::config::load_string<Params>(kGood, "cfg.yaml");
  EXPECT_EQ(p.rate_hz, 10.0);
  EXPECT_EQ(p.beams, 128);
  EXPECT_EQ(p.mode, "ism");
  EXPECT_EQ(p.noise.sigma_m, 0.25);
  EXPECT_FALSE(p.noise.enabled);
  ASSERT_EQ(p.points.size(), 2u);
  EXPECT_EQ(p.points[1].name, "b");
  EXPECT_EQ(p.points[1].xy_m, (std::vector<double>{3.5, -4.0}));
}

struct BadCase {
  const char* what;
  std::string yaml;
  std::string error;
};

void PrintTo(const BadCase& c, std::ostream* os) { *os << c.what; }

class ConfigErrors : public ::testing::TestWithParam<BadCase> {};

TEST_P(ConfigErrors, ExactMessage) { EXPECT_EQ(first_problem(GetParam().yaml), GetParam().error); }

INSTANTIATE_TEST_SUITE_P(
    All, ConfigErrors,
    ::testing::Values(
        BadCase{"unknown key", replace(kGood, "beams: 128", "beams: 128\nrate_h: 3"),
                "cfg.yaml:3: rate_h: unknown key (did you mean 'rate_hz'?); known keys here: "
                "rate_hz, beams, mode, min_range_m, max_range_m, noise, points"},
        BadCase{"wrong type", replace(kGood, "rate_hz: 10", "rate_hz: fast"),
                "cfg.yaml:1: rate_hz: expected a number in [0.1, 50], got 'fast'"},
        BadCase{"out of range", replace(kGood, "rate_hz: 10", "rate_hz: 51"),
                "cfg.yaml:1: rate_hz: expected a number in [0.1, 50], got '51'"},
        BadCase{"not an integer", replace(kGood, "beams: 128", "beams: 12.5"),
                "cfg.yaml:2: beams: expected an integer in [1, 4096], got '12.5'"},
        BadCase{"missing key", replace(kGood, "beams: 128\n", ""),
                "cfg.yaml:1: beams: missing key; expected an integer in [1, 4096]"},
        BadCase{"nested missing", replace(kGood, "  enabled: false\n", ""),
                "cfg.yaml:7: noise.enabled: missing key; expected true or false"},
        BadCase{"nested wrong type", replace(kGood, "enabled: false", "enabled: maybe"),
                "cfg.yaml:8: noise.enabled: expected true or false, got 'maybe'"},
        BadCase{"bad choice", replace(kGood, "mode: ism", "mode: lqr"),
                "cfg.yaml:3: mode: expected one of: pid, ism, got 'lqr'"},
        BadCase{"list item", replace(kGood, "xy_m: [3.5, -4]", "xy_m: [3.5]"),
                "cfg.yaml:13: points[1].xy_m: expected a list of 2 numbers, each number in "
                "[-1000000, 1000000], got a list"},
        BadCase{"section not a map",
                replace(kGood, "noise:\n  sigma_m: 0.25\n  enabled: false", "noise: 3"),
                "cfg.yaml:6: noise: expected a mapping, got '3'"},
        BadCase{"cross-field", replace(kGood, "max_range_m: 90", "max_range_m: 1"),
                "cfg.yaml:5: max_range_m: must be greater than min_range_m"},
        BadCase{"duplicate key", replace(kGood, "beams: 128", "beams: 128\nrate_hz: 50"),
                "cfg.yaml:3: rate_hz: duplicate key (first at line 1)"},
        BadCase{"empty value", replace(kGood, "beams: 128", "beams:"),
                "cfg.yaml:2: beams: expected an integer in [1, 4096], got nothing"},
        BadCase{"syntax", "rate_hz: [1,\nbeams: 2\n",
                "cfg.yaml:3:1: YAML syntax error: end of sequence flow not found"},
        BadCase{"empty", "", "cfg.yaml:1: expected a mapping of keys, got an empty document"},
        BadCase{"not a map", "- 1\n- 2\n",
                "cfg.yaml:1: expected a mapping of keys at the top level"}),
    [](const ::testing::TestParamInfo<BadCase>& p) {
      std::string name = p.param.what;
      for (char& c : name) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
      return name;
    });

TEST(Config, ReportsEveryProblemAtOnce) {
  std::string yaml = replace(kGood, "rate_hz: 10", "rate_hz: x");
  yaml = replace(yaml, "beams: 128", "beams: 0");
  try {
    taut::config::load_string<Params>(yaml, "cfg.yaml");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.problems().size(), 2u);
  }
}

TEST(Config, ExampleLoadsBackToDefaults) {
  const std::string example = taut::config::example_yaml<Params>();
  const Params p = taut::config::load_string<Params>(example, "example.yaml");
  const Params d;
  EXPECT_EQ(p.rate_hz, d.rate_hz);
  EXPECT_EQ(p.beams, d.beams);
  EXPECT_EQ(p.mode, d.mode);
  EXPECT_EQ(p.noise.sigma_m, d.noise.sigma_m);
  ASSERT_EQ(p.points.size(), 1u);
  EXPECT_EQ(p.points[0].xy_m, d.points[0].xy_m);
  EXPECT_NE(example.find("rate_hz: 15  # ping rate; a number in [0.1, 50]"), std::string::npos)
      << example;
}

TEST(Config, MissingFileNamesIt) {
  try {
    taut::config::load_file<Params>("/nonexistent/taut.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              "/nonexistent/taut.yaml: cannot read it: No such file or directory");
  }
}

}  // namespace

namespace {

// Security with the discovery server is refused, naming the key: Fast DDS 2.9's server cannot
// serve secure participants.
TEST(Config, ASecureSystemWithADiscoveryServerIsRefused) {
  taut::launch::SystemParams sp;
  sp.security = "security";
  sp.discovery.mode = taut::launch::Discovery::kServer;
  sp.discovery.server_machine = sp.machines[0].name;
  try {
    taut::config::load_string<taut::launch::SystemParams>(taut::config::example_yaml(sp),
                                                          "system.yaml");
    ADD_FAILURE() << "accepted";
  } catch (const taut::config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "security: Fast DDS 2.9's discovery server cannot serve secure participants"),
              std::string::npos)
        << e.what();
  }
  sp.discovery.mode = taut::launch::Discovery::kSimple;
  EXPECT_NO_THROW(taut::config::load_string<taut::launch::SystemParams>(
      taut::config::example_yaml(sp), "system.yaml"));
}

// A system file written through its own Params (`config::example_yaml`, as `taut run` writes
// system.yaml) loads back to the same Params, awkward strings included.
TEST(Config, ASystemFileWrittenFromItsParamsLoadsBackTheSame) {
  taut::launch::SystemParams sp;
  sp.name = "taut-run-fig6a";
  sp.domain = 42;
  sp.qos_file = "/opt/my \"qos\" dir/back\\slash: #1.xml";
  sp.warp = 2.5;
  sp.participant_profile = "taut.participant.lan";
  sp.security = "/etc/taut/security";
  sp.restart.backoff_max_s = 4;
  sp.machines[0].name = "vehicle-pc";
  sp.machines[0].components.clear();
  for (const char* c : {"vehicle", "planner"}) {
    taut::launch::ComponentEntry e;
    e.name = c;
    e.program = std::string("taut-") + c;
    e.config = std::string("config/") + c + ".yaml";
    e.args = "--log-level debug";
    e.nice = -5;
    e.rt_priority = 40;
    sp.machines[0].components.push_back(e);
  }
  const std::string text = taut::config::example_yaml(sp);
  const auto back = taut::config::load_string<taut::launch::SystemParams>(text, "system.yaml");
  EXPECT_EQ(back.name, sp.name);
  EXPECT_EQ(back.domain, 42);
  EXPECT_EQ(back.qos_file, sp.qos_file);
  EXPECT_EQ(back.warp, 2.5);
  EXPECT_EQ(back.participant_profile, sp.participant_profile);
  EXPECT_EQ(back.security, sp.security);
  EXPECT_EQ(back.restart.backoff_max_s, 4);
  EXPECT_EQ(back.restart.max_restarts, sp.restart.max_restarts);
  EXPECT_EQ(back.discovery.mode, taut::launch::Discovery::kSimple);
  ASSERT_EQ(back.machines.size(), 1u);
  EXPECT_EQ(back.machines[0].name, "vehicle-pc");
  ASSERT_EQ(back.machines[0].components.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    const auto& a = sp.machines[0].components[i];
    const auto& b = back.machines[0].components[i];
    EXPECT_EQ(b.name, a.name);
    EXPECT_EQ(b.program, a.program);
    EXPECT_EQ(b.config, a.config);
    EXPECT_EQ(b.args, a.args);
    EXPECT_EQ(b.restart, a.restart);
    EXPECT_EQ(b.nice, -5);
    EXPECT_EQ(b.rt_priority, 40);
  }
}

}  // namespace

namespace {

// A choice held as an enum: parsed once at load by its name, a bad name refused with the
// file, line and key and the names it may take, and printed back by its name.
enum class Colour { kRed, kGreen };
struct Paint {
  Colour colour = Colour::kGreen;
  template <class V>
  void describe(V& v) {
    v.choice("colour", colour, {{"red", Colour::kRed}, {"green", Colour::kGreen}}, "the colour");
  }
};

TEST(Config, AnEnumChoiceLoadsByNameRefusesOthersAndPrintsItsName) {
  EXPECT_EQ(taut::config::load_string<Paint>("colour: red\n", "paint.yaml").colour, Colour::kRed);
  try {
    taut::config::load_string<Paint>("\ncolour: blue\n", "paint.yaml");
    ADD_FAILURE() << "blue was accepted";
  } catch (const taut::config::ConfigError& e) {
    ASSERT_EQ(e.problems().size(), 1u);
    EXPECT_EQ(e.problems()[0], "paint.yaml:2: colour: expected one of: red, green, got 'blue'");
  }
  Paint p;
  EXPECT_NE(taut::config::example_yaml(p).find("colour: green"), std::string::npos);
  p.colour = Colour::kRed;
  EXPECT_EQ(taut::config::load_string<Paint>(taut::config::example_yaml(p), "back.yaml").colour,
            Colour::kRed);
}

}  // namespace
