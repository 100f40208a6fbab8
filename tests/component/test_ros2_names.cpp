// ROS 2 names on the wire (--names ros2, TAUT_NAMES=ros2): another vendor's DDS (Cyclone DDS,
// as a ROS 2 node on it would) finds Taut's topics under rt/... with ROS 2's type names, and no
// longer under Taut's own.
#include <gtest/gtest.h>

#include "dds_fixture.hpp"

namespace taut {
namespace {
using test::Process;

long count_of(const std::string& out, const std::string& name) {
  const auto at = out.find(name + "=");
  return at == std::string::npos ? -1 : std::stol(out.substr(at + name.size() + 1));
}

TEST(Ros2Names, AnotherVendorFindsTheTopicsUnderRos2NamesOnly) {
  const int domain = test::private_domain(34);
  Process vehicle({test::bin("taut-vehicle"), "--domain", std::to_string(domain), "--names", "ros2",
                   "--no-memory-lock"});
  const auto listed =
      test::run({test::bin("taut"), "topic", "list", "--domain", std::to_string(domain), "--wait",
                 "10", "--expect", "rt/taut/vehicle_state,rt/taut/health"},
                30);
  EXPECT_EQ(listed.code, 0) << listed.out << listed.err;
  EXPECT_NE(listed.out.find("taut::msg::dds_::VehicleState_"), std::string::npos) << listed.out;
  EXPECT_EQ(listed.out.find("taut::msg::VehicleState "), std::string::npos) << listed.out;

  const auto ros2 =
      test::run({test::bin("taut-cyclone-peer"), std::to_string(domain), "4", "--ros2"}, 30);
  ASSERT_EQ(ros2.code, 0) << ros2.err;
  EXPECT_GE(count_of(ros2.out, "goal_readers_matched"), 1) << ros2.out;
  EXPECT_GE(count_of(ros2.out, "vehicle_state_writers_matched"), 1) << ros2.out;
  EXPECT_GT(count_of(ros2.out, "vehicle_state_samples"), 0) << ros2.out;
  EXPECT_GT(count_of(ros2.out, "health_samples"), 0) << ros2.out;

  const auto own = test::run({test::bin("taut-cyclone-peer"), std::to_string(domain), "3"}, 30);
  ASSERT_EQ(own.code, 0) << own.err;
  EXPECT_EQ(count_of(own.out, "vehicle_state_writers_matched"), 0) << own.out;
  EXPECT_EQ(count_of(own.out, "goal_readers_matched"), 0) << own.out;
  vehicle.signal(SIGTERM);
  EXPECT_EQ(vehicle.wait(10), 0) << vehicle.err();

  const auto bad = test::run({test::bin("taut-vehicle"), "--names", "ros3"}, 30);
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("--names: expected taut or ros2, got 'ros3'"), std::string::npos)
      << bad.err;
}

}  // namespace
}  // namespace taut
