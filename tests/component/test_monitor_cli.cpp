// `taut topic list|echo|hz` and `taut health` observe running processes from another process.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "dds_fixture.hpp"

namespace taut {
namespace {
using test::Process;

class MonitorCli : public ::testing::Test {
 protected:
  void SetUp() override {
    domain_ = std::to_string(test::private_domain(12));
    vehicle_ = std::make_unique<Process>(
        std::vector<std::string>{test::bin("taut-vehicle"), "--domain", domain_});
    stream_ = std::make_unique<Process>(
        std::vector<std::string>{test::bin("taut-test-peer"), "stream", "--domain", domain_,
                                 "--topic", "taut/sonar_image", "--rate", "15"});
  }
  void TearDown() override {
    vehicle_->signal(SIGTERM);
    stream_->signal(SIGTERM);
    EXPECT_EQ(vehicle_->wait(5.0), 0);
    EXPECT_EQ(stream_->wait(5.0), 0);
  }
  test::RunResult taut(std::vector<std::string> args) {
    args.insert(args.begin(), test::bin("taut"));
    args.push_back("--domain");
    args.push_back(domain_);
    return test::run(args, 30.0);
  }
  std::string domain_;
  std::unique_ptr<Process> vehicle_, stream_;
};

TEST_F(MonitorCli, TopicListShowsTypesAndCounts) {
  // --expect waits for writers: a topic only read (actuator_command, here) is not "there".
  const auto only_read =
      taut({"topic", "list", "--expect", "taut/actuator_command", "--wait", "2"});
  EXPECT_EQ(only_read.code, 1) << only_read.out;
  EXPECT_NE(only_read.err.find("not all of 'taut/actuator_command' seen within 2 s"),
            std::string::npos)
      << only_read.err;
  // It is listed with its reader, once the vehicle's endpoints are all known.
  EXPECT_TRUE(std::regex_search(
      only_read.out, std::regex(R"(taut/actuator_command\s+taut::msg::ActuatorCommand\s+0\s+1)")))
      << only_read.out;
  const auto r = taut({"topic", "list", "--expect",
                       "taut/health,taut/sonar_image,taut/vehicle_state", "--wait", "15"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(std::regex_search(r.out, std::regex(R"(taut/health\s+taut::msg::Health\s+1\s+0)")))
      << r.out;
  EXPECT_TRUE(
      std::regex_search(r.out, std::regex(R"(taut/sonar_image\s+taut::msg::SonarImage\s+1)")))
      << r.out;
}

TEST_F(MonitorCli, EchoPrintsJsonLinesAndText) {
  const auto j =
      taut({"topic", "echo", "taut/health", "--json", "--count", "2", "--timeout", "15"});
  ASSERT_EQ(j.code, 0) << j.err;
  std::istringstream lines(j.out);
  std::string line;
  int n = 0;
  while (std::getline(lines, line)) {
    ++n;
    EXPECT_EQ(line.front(), '{');
    EXPECT_EQ(line.back(), '}');
    EXPECT_NE(line.find(R"("component_name":"taut-vehicle")"), std::string::npos) << line;
  }
  EXPECT_EQ(n, 2);
  const auto t = taut({"topic", "echo", "taut/sonar_image", "--count", "1", "--timeout", "15"});
  ASSERT_EQ(t.code, 0) << t.err;
  EXPECT_NE(t.out.find("beam_angles_rad: ["), std::string::npos) << t.out;
  EXPECT_NE(t.out.find("header:\n  seq: "), std::string::npos) << t.out;
}

TEST_F(MonitorCli, EchoOfAnAbsentTopicFailsClearly) {
  const auto r = taut({"topic", "echo", "taut/vehicle_stat", "--timeout", "1"});
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err,
            "taut topic echo: no writer of 'taut/vehicle_stat' found (did you mean "
            "taut/vehicle_state?)\n");
}

TEST_F(MonitorCli, HzMeasuresTheRate) {
  const auto r = taut({"topic", "hz", "taut/sonar_image", "--count", "3", "--timeout", "15"});
  ASSERT_EQ(r.code, 0) << r.err;
  std::smatch m;
  std::string last;
  std::string::const_iterator from = r.out.cbegin();
  const std::regex rate(
      R"(average rate: ([0-9.]+)\n\tmin: ([0-9.]+)s max: ([0-9.]+)s std dev: ([0-9.]+)s window: (\d+))");
  while (std::regex_search(from, r.out.cend(), m, rate)) {
    last = m[1];
    from = m.suffix().first;
  }
  ASSERT_FALSE(last.empty()) << r.out;
  EXPECT_NEAR(std::stod(last), 15.0, 1.5) << r.out;
}

TEST_F(MonitorCli, HealthTableListsTheComponent) {
  const auto r = taut({"health", "--expect", "taut-vehicle", "--wait", "15", "--topics"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(std::regex_search(r.out, std::regex(R"(taut-vehicle\s+\S+\s+\d+\s+ACTIVE)")))
      << r.out;
  EXPECT_NE(r.out.find("in     taut/actuator_command"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace taut

namespace taut {
namespace {

TEST(GoalCli, PublishesADurableMissionGoalForLateJoiners) {
  const std::string domain = std::to_string(test::private_domain(25));
  // The goal goes out once a reader has matched (this first one)...
  test::Process first({test::bin("taut"), "topic", "echo", "taut/mission_goal", "--count", "1",
                       "--timeout", "20", "--json", "--qos-profile", "taut.monitor.durable",
                       "--domain", domain});
  test::Process goal({test::bin("taut"), "goal", "--to", "120,-30", "--clearance", "12",
                      "--current", "0.5,90", "--mission", "by-hand", "--for", "20", "--domain",
                      domain});
  ASSERT_TRUE(
      test::wait_until([&] { return goal.out().find("published") != std::string::npos; }, 20.0))
      << goal.err();
  EXPECT_EQ(first.wait(20), 0) << first.err();
  EXPECT_NE(first.out().find(R"("mission_id":"by-hand")"), std::string::npos) << first.out();
  // ... and a reader that joins after it was written still receives it (transient local).
  // (taut topic echo's default for the goal is durable: the current goal shows at once.)
  const auto r = test::run({test::bin("taut"), "topic", "echo", "taut/mission_goal", "--count", "1",
                            "--timeout", "10", "--json", "--domain", domain},
                           30.0);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find(R"("mission_id":"by-hand")"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(R"("goal_m":{"x":120,"y":-30})"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(R"("clearance_m":12)"), std::string::npos) << r.out;
  goal.signal(SIGINT);
  EXPECT_EQ(goal.wait(5.0), 0);
  const auto bad = test::run({test::bin("taut"), "goal", "--to", "north", "--domain", domain});
  EXPECT_EQ(bad.code, 2);
  EXPECT_EQ(bad.err, "taut goal: --to X,Y is required, in metres (got 'north')\n");
}

// On a domain where nothing listens (or a secure one, to a tool without --security) the tools
// say so and exit 1, instead of printing nothing, or "published", with exit 0.
TEST(GoalCli, NothingOnTheDomainIsSaidAndFailsTheCommand) {
  const std::string domain = std::to_string(test::private_domain(26));
  const std::string nothing =
      "nothing found on domain " + domain + " in 1 s; is it secured (--security)?\n";
  const auto goal = test::run(
      {test::bin("taut"), "goal", "--to", "10,0", "--match-timeout", "1", "--domain", domain}, 30);
  EXPECT_EQ(goal.code, 1);
  EXPECT_EQ(goal.err, "taut goal: no reader matched: " + nothing);
  EXPECT_EQ(goal.out.find("published"), std::string::npos) << goal.out;
  const auto health =
      test::run({test::bin("taut"), "health", "--wait", "1", "--domain", domain}, 30);
  EXPECT_EQ(health.code, 1);
  EXPECT_EQ(health.err, "taut health: no Health: " + nothing);
  const auto list =
      test::run({test::bin("taut"), "topic", "list", "--wait", "1", "--domain", domain}, 30);
  EXPECT_EQ(list.code, 1);
  EXPECT_EQ(list.err, "taut topic list: " + nothing);
}

}  // namespace
}  // namespace taut

namespace taut {
namespace {

// `taut contact` reports a moving obstacle on taut/contacts, again every --every seconds where
// its velocity took it (dead reckoning), and refuses what the planner would refuse.
TEST(ContactCli, ReportsAContactAgainWhereItsVelocityTookIt) {
  const std::string domain = std::to_string(test::private_domain(66));
  test::Process echo({test::bin("taut"), "topic", "echo", "taut/contacts", "--count", "2",
                      "--timeout", "20", "--json", "--domain", domain});
  test::Process contact({test::bin("taut"), "contact", "FERRY", "--at", "100,-50", "--velocity",
                         "0,1.2", "--radius", "8", "--every", "0.5", "--for", "20", "--domain",
                         domain});
  ASSERT_EQ(echo.wait(30), 0) << echo.err() << contact.err();
  contact.signal(SIGINT);
  EXPECT_EQ(contact.wait(5.0), 0) << contact.err();
  const std::string out = echo.out();
  const auto second = out.find('\n') + 1;
  ASSERT_GT(second, 0u) << out;
  const auto one = nlohmann::json::parse(out.substr(0, second - 1));
  const auto two = nlohmann::json::parse(out.substr(second, out.find('\n', second) - second));
  EXPECT_EQ(one["id"], "FERRY");
  EXPECT_EQ(one["radius_m"], 8);
  // The first report is where --at put it; the echo may have joined after it (the topic is
  // volatile), and then the first it saw is where 0.5 s a report took it.
  const auto seq = one["header"]["seq"].get<std::uint64_t>();
  const double y1 = one["position_m"]["y"].get<double>();
  if (seq == 1) {
    EXPECT_EQ(y1, -50) << out;
  } else {
    EXPECT_NEAR((y1 + 50) / 1.2, 0.5 * static_cast<double>(seq - 1),
                0.25 * static_cast<double>(seq - 1))
        << out;
  }
  const double dt = two["header"]["stamp_s"].get<double>() - one["header"]["stamp_s"].get<double>();
  EXPECT_GE(dt, 0.5);
  EXPECT_NEAR(two["position_m"]["y"].get<double>(), y1 + 1.2 * dt, 1e-6) << out;
  EXPECT_EQ(two["position_m"]["x"], 100);

  const auto fast = test::run(
      {test::bin("taut"), "contact", "X", "--at", "0,0", "--velocity", "40,0", "--domain", domain});
  EXPECT_EQ(fast.code, 2);
  EXPECT_EQ(fast.err, "taut contact: velocity_mps: 40 m/s, above the 30 m/s a contact may move\n");
  const auto bowtie = test::run({test::bin("taut"), "contact", "X", "--at", "0,0", "--outline",
                                 "0,0;1,1;0,1;1,0", "--domain", domain});
  EXPECT_EQ(bowtie.code, 2);
  EXPECT_NE(bowtie.err.find("taut contact: outline: "), std::string::npos) << bowtie.err;
  // Given clockwise, an outline is turned round, not refused.
  const auto clockwise =
      test::run({test::bin("taut"), "contact", "X", "--at", "0,0", "--outline",
                 "0,0;0,10;10,10;10,0", "--match-timeout", "0.5", "--domain", domain});
  EXPECT_EQ(clockwise.code, 1) << clockwise.err;  // valid; nothing listens any more
}

}  // namespace
}  // namespace taut
