// The hand-written reflection (common/dds/reflect.hpp) against the IDL files, and the
// operations built on it: CDR round trips of every type, validation, JSON.
#include <gtest/gtest.h>

#include <bit>
#include <fstream>
#include <limits>
#include <map>
#include <regex>
#include <sstream>

#include "common/cdr/cdr_header.hpp"
#include "common/dds/cdr.hpp"
#include "common/dds/checked_type.hpp"
#include "common/dds/msg_codec.hpp"
#include "common/dds/reader.hpp"
#include "common/dds/topics.hpp"

namespace taut {
namespace {

// struct name -> member names in order, read from idl/*.idl.
std::map<std::string, std::vector<std::string>> idl_members() {
  std::map<std::string, std::vector<std::string>> out;
  for (const char* f : {"common", "vehicle_state", "sonar_image", "obstacle_map", "planned_path",
                        "actuator_command", "mission_goal", "health", "contact"}) {
    std::ifstream in(std::string(TAUT_SOURCE_DIR) + "/idl/" + f + ".idl");
    EXPECT_TRUE(in) << f;
    std::string line, current;
    const std::regex open(R"(^\s*struct\s+(\w+)\s*\{)");
    const std::regex member(R"(^\s+[\w:<>, ]+?\s+(\w+)\s*(\[\d+\])?\s*;)");
    std::smatch m;
    while (std::getline(in, line)) {
      line = line.substr(0, line.find("//"));
      if (std::regex_search(line, m, open)) {
        current = m[1];
        out[current];
      } else if (line.find("};") != std::string::npos) {
        current.clear();
      } else if (!current.empty() && std::regex_search(line, m, member)) {
        out[current].push_back(m[1]);
      }
    }
  }
  return out;
}

struct NameCollector {
  std::vector<std::string> names;
  template <class X>
  void field(std::string_view name, X&) {
    names.emplace_back(name);
  }
};

template <class T>
std::vector<std::string> visited_names() {
  T t;
  NameCollector c;
  msg::visit(c, t);
  return c.names;
}

TEST(Reflect, VisitListsEveryIdlMemberInOrder) {
  const auto idl = idl_members();
  const std::map<std::string, std::vector<std::string>> cpp = {
      {"SampleHeader", visited_names<msg::SampleHeader>()},
      {"Vec2", visited_names<msg::Vec2>()},
      {"Pose2", visited_names<msg::Pose2>()},
      {"Ring", visited_names<msg::Ring>()},
      {"Polygon", visited_names<msg::Polygon>()},
      {"VehicleState", visited_names<msg::VehicleState>()},
      {"SonarImage", visited_names<msg::SonarImage>()},
      {"Obstacle", visited_names<msg::Obstacle>()},
      {"CObstacle", visited_names<msg::CObstacle>()},
      {"ObstacleMap", visited_names<msg::ObstacleMap>()},
      {"PathSegment", visited_names<msg::PathSegment>()},
      {"PlannedPath", visited_names<msg::PlannedPath>()},
      {"ActuatorCommand", visited_names<msg::ActuatorCommand>()},
      {"MissionGoal", visited_names<msg::MissionGoal>()},
      {"TopicHealth", visited_names<msg::TopicHealth>()},
      {"Counter", visited_names<msg::Counter>()},
      {"Latency", visited_names<msg::Latency>()},
      {"Health", visited_names<msg::Health>()},
      {"Contact", visited_names<msg::Contact>()},
  };
  EXPECT_EQ(idl.size(), cpp.size()) << "a struct in the IDL has no visit() (or the reverse)";
  for (const auto& [name, members] : idl) {
    auto it = cpp.find(name);
    ASSERT_NE(it, cpp.end()) << "no visit() for IDL struct " << name;
    EXPECT_EQ(it->second, members) << "visit() of " << name << " differs from the IDL";
  }
}

template <class T>
class EveryType : public ::testing::Test {};
using Types =
    ::testing::Types<msg::VehicleState, msg::SonarImage, msg::ObstacleMap, msg::PlannedPath,
                     msg::ActuatorCommand, msg::MissionGoal, msg::Health, msg::Contact>;
TYPED_TEST_SUITE(EveryType, Types);

TYPED_TEST(EveryType, CdrRoundTripKeepsEveryField) {
  using T = TypeParam;
  T sample = dds::filled_sample<T>(42);
  EXPECT_FALSE(sample == T()) << "the filler left the sample at its defaults";
  EXPECT_EQ(dds::validate_sample(sample), "") << "a filled sample must be valid";
  dds::CheckedType<T> type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&sample)());
  ASSERT_TRUE(type.serialize(&sample, &payload));
  T back;
  ASSERT_TRUE(type.deserialize(&payload, &back));
  EXPECT_TRUE(back == sample) << dds::to_json(back) << "\n" << dds::to_json(sample);
  EXPECT_EQ(dds::to_json(back), dds::to_json(sample));
  EXPECT_EQ(type.getName(), std::string(dds::MsgTraits<T>::name));
}

TYPED_TEST(EveryType, TruncatedPayloadIsRefusedNotThrown) {
  using T = TypeParam;
  T sample = dds::filled_sample<T>(7);
  dds::CheckedType<T> type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&sample)());
  ASSERT_TRUE(type.serialize(&sample, &payload));
  payload.length = 10;  // encapsulation and 6 bytes
  const auto before = dds::detail::thread_deserialize_failures();
  T back;
  EXPECT_FALSE(type.deserialize(&payload, &back));
  EXPECT_EQ(dds::detail::thread_deserialize_failures(), before + 1);
}

TYPED_TEST(EveryType, HeaderReadsFromTheBytesWithoutDecoding) {
  using T = TypeParam;
  T sample = dds::filled_sample<T>(11);
  sample.header().seq(0x0102030405060708ull);
  sample.header().stamp_s(12.5);
  sample.header().source_stamp_s(-3.25);
  sample.header().nav_stamp_s(1e9 + 0.125);
  const auto cdr = dds::to_cdr(sample);
  const auto h = cdr::cdr_header(cdr);
  ASSERT_TRUE(h.has_value());
  EXPECT_EQ(h->seq, 0x0102030405060708ull);
  EXPECT_EQ(h->stamp_s, 12.5);
  EXPECT_EQ(h->source_stamp_s, -3.25);
  EXPECT_EQ(h->nav_stamp_s, 1e9 + 0.125);
  EXPECT_EQ(cdr::cdr_header_problem(cdr), "");
}

TYPED_TEST(EveryType, PassThroughTypeKeepsTheBytesExactly) {
  using T = TypeParam;
  const auto cdr = dds::to_cdr(dds::filled_sample<T>(5));
  dds::RawType raw(dds::MsgTraits<T>::name, 64);
  EXPECT_EQ(raw.getName(), std::string(dds::MsgTraits<T>::name)) << "it must match T's writers";
  dds::RawSample in{cdr, {}};
  eprosima::fastrtps::rtps::SerializedPayload_t payload(raw.getSerializedSizeProvider(&in)());
  ASSERT_TRUE(raw.serialize(&in, &payload));
  dds::RawSample out;
  ASSERT_TRUE(raw.deserialize(&payload, &out));
  EXPECT_EQ(out.cdr, cdr);
  T back;
  ASSERT_TRUE(dds::from_cdr(out.cdr, back));
  EXPECT_TRUE(back == dds::filled_sample<T>(5));
}

TEST(CdrHeader, BigEndianAndRefusals) {
  std::vector<std::uint8_t> be{0x00, 0x00, 0x00, 0x00};  // big-endian CDR
  auto put = [&](std::uint64_t v) {
    for (int i = 7; i >= 0; --i) be.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  };
  put(42);
  put(std::bit_cast<std::uint64_t>(2.5));
  put(std::bit_cast<std::uint64_t>(-1.0));
  put(std::bit_cast<std::uint64_t>(7.75));
  const auto h = cdr::cdr_header(be);
  ASSERT_TRUE(h.has_value());
  EXPECT_EQ(h->seq, 42u);
  EXPECT_EQ(h->stamp_s, 2.5);
  EXPECT_EQ(h->source_stamp_s, -1.0);
  EXPECT_EQ(h->nav_stamp_s, 7.75);

  const std::vector<std::uint8_t> short_one(be.begin(), be.begin() + 35);
  EXPECT_FALSE(cdr::cdr_header(short_one));
  EXPECT_EQ(cdr::cdr_header_problem(short_one),
            "payload of 35 bytes, shorter than a sample header (36)");
  // XCDR2 little-endian: another alignment, not what our writers send.
  std::vector<std::uint8_t> cdr2{0x00, 0x07};
  cdr2.insert(cdr2.end(), be.begin() + 2, be.end());
  EXPECT_FALSE(cdr::cdr_header(cdr2));
  EXPECT_EQ(cdr::cdr_header_problem(cdr2),
            "payload encapsulation 0,7 is not plain CDR (0,0 or 0,1)");
}

TEST(Validate, NamesTheNonFiniteField) {
  auto s = dds::filled_sample<msg::VehicleState>(1);
  s.nav().x_m(std::numeric_limits<double>::quiet_NaN());
  EXPECT_EQ(dds::validate_sample(s), "nav.x_m is not finite");
  auto m = dds::filled_sample<msg::ObstacleMap>(1);
  m.c_obstacles().at(0).shape().outer().points().at(0).y(std::numeric_limits<double>::infinity());
  EXPECT_EQ(dds::validate_sample(m), "c_obstacles[0].shape.outer.points[0].y is not finite");
}

// Finite but absurd: each number is held to the bound of the unit in its name (a Vec2 to its
// parent's, polygon points to the metres'), and a MissionGoal to a mission file's ranges.
TEST(Validate, HoldsEveryNumberToItsUnitsBound) {
  for (std::uint64_t seed = 1; seed < 40; ++seed) {
    EXPECT_EQ(dds::validate_sample(dds::filled_sample<msg::VehicleState>(seed)), "");
    EXPECT_EQ(dds::validate_sample(dds::filled_sample<msg::MissionGoal>(seed)), "");
    EXPECT_EQ(dds::validate_sample(dds::filled_sample<msg::ObstacleMap>(seed)), "");
    EXPECT_EQ(dds::validate_sample(dds::filled_sample<msg::Health>(seed)), "");
  }
  auto s = dds::filled_sample<msg::VehicleState>(1);
  s.truth().x_m(1e308);
  EXPECT_EQ(dds::validate_sample(s), "truth.x_m is 1e+308, beyond 1e+06 in magnitude");
  s = dds::filled_sample<msg::VehicleState>(1);
  s.ground_velocity_mps().x(2e4);  // a Vec2 under _mps: speeds'
  EXPECT_EQ(dds::validate_sample(s), "ground_velocity_mps.x is 20000, beyond 10000 in magnitude");
  s.ground_velocity_mps().x(1500);  // the speed of sound is a speed
  EXPECT_EQ(dds::validate_sample(s), "");
  auto img = dds::filled_sample<msg::SonarImage>(1);
  img.fov_horizontal_rad(1e300);
  EXPECT_EQ(dds::validate_sample(img), "fov_horizontal_rad is 1e+300, beyond 1000 in magnitude");
  auto path = dds::filled_sample<msg::PlannedPath>(1);
  path.desired_heading_rad(1e308);
  EXPECT_NE(dds::validate_sample(path).find("desired_heading_rad is 1e+308"), std::string::npos);
  auto m = dds::filled_sample<msg::ObstacleMap>(1);
  m.obstacles().at(0).shape().outer().points().at(0).x(2e6);
  EXPECT_EQ(dds::validate_sample(m),
            "obstacles[0].shape.outer.points[0].x is 2e+06, beyond 1e+06 in magnitude");
  auto g = dds::filled_sample<msg::MissionGoal>(1);
  g.desired_speed_mps(-5);
  EXPECT_EQ(dds::validate_sample(g), "desired_speed_mps -5 is outside 0.1 to 2.5 m/s");
  g = dds::filled_sample<msg::MissionGoal>(1);
  g.clearance_m(1e20);  // the d_c that made the modeller's cycles throw
  EXPECT_EQ(dds::validate_sample(g), "clearance_m is 1e+20, beyond 1e+06 in magnitude");
  g.clearance_m(600);
  EXPECT_EQ(dds::validate_sample(g), "clearance_m 600 is outside 0 to 500 m");
}

TEST(Validate, RefusesUnknownEnumerators) {
  auto p = dds::filled_sample<msg::PlannedPath>(1);
  p.status(static_cast<msg::PathStatus>(99));
  EXPECT_EQ(dds::validate_sample(p), "status has no enumerator 99");
}

TEST(Validate, RefusesInconsistentSonarImages) {
  auto s = dds::filled_sample<msg::SonarImage>(1);
  s.bin_count(s.bin_count() + 1);
  EXPECT_NE(dds::validate_sample(s).find("intensity has"), std::string::npos);
}

TEST(Json, NonFiniteIsNullAndStringsAreEscaped) {
  msg::MissionGoal g;
  g.mission_id("a\"b\n");
  g.clearance_m(std::numeric_limits<double>::quiet_NaN());
  const std::string j = dds::to_json(g);
  EXPECT_NE(j.find(R"("mission_id":"a\"b\n")"), std::string::npos) << j;
  EXPECT_NE(j.find(R"("clearance_m":null)"), std::string::npos) << j;
  msg::Health h;
  h.state(msg::STATE_DEGRADED);
  EXPECT_NE(dds::to_json(h).find(R"("state":"STATE_DEGRADED")"), std::string::npos);
}

TEST(Text, AbbreviatesLongArrays) {
  msg::SonarImage s;
  s.intensity().assign(1000, 5);
  const std::string t = dds::to_text(s, 4);
  EXPECT_NE(t.find("intensity: [5, 5, 5, 5, ... (1000 values)]"), std::string::npos) << t;
}

TEST(Types, DispatchFindsEveryRegisteredName) {
  int found = 0;
  for (const auto& spec : dds::topics::kAll) {
    EXPECT_TRUE(dds::dispatch_type(spec.type_name, [&]<class T>(std::type_identity<T>) {
      EXPECT_EQ(dds::MsgTraits<T>::name, spec.type_name);
      ++found;
    }));
  }
  EXPECT_EQ(found, static_cast<int>(dds::topics::kAll.size()));
  EXPECT_FALSE(dds::dispatch_type("taut::msg::Nope", [](auto) {}));
}

}  // namespace
}  // namespace taut
