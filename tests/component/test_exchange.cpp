// Two real processes on a private domain exchange every IDL type intact.
#include <gtest/gtest.h>

#include <algorithm>
#include <iterator>

#include "common/dds/cdr.hpp"
#include "common/dds/reader.hpp"
#include "dds_fixture.hpp"

namespace taut {
namespace {
using test::Process;

// Polls every check each time, so none is starved by an earlier one; true once each has a sample.
template <class... C>
bool every_polled(C&... checks) {
  const bool got[] = {checks.poll()...};
  return std::all_of(std::begin(got), std::end(got), [](bool b) { return b; });
}

template <class T>
struct Check {
  explicit Check(dds::Participant& p) : reader(p, test::spec_of(dds::MsgTraits<T>::name)) {}
  bool poll() {
    reader.take(got, 0.0);
    return !got.empty();
  }
  dds::Reader<T> reader;
  std::vector<T> got;
};

TEST(Exchange, EveryTypeArrivesIntactFromAnotherProcess) {
  const int domain = test::private_domain(1);
  auto p = test::test_participant(domain);
  Check<msg::VehicleState> c1(*p);
  Check<msg::SonarImage> c2(*p);
  Check<msg::ObstacleMap> c3(*p);
  Check<msg::PlannedPath> c4(*p);
  Check<msg::ActuatorCommand> c5(*p);
  Check<msg::MissionGoal> c6(*p);
  Check<msg::Health> c7(*p);
  Check<msg::Contact> c8(*p);
  Process peer({test::bin("taut-test-peer"), "publish-all", "--domain", std::to_string(domain),
                "--seed", "42", "--rate", "20"});
  const bool all =
      test::wait_until([&] { return every_polled(c1, c2, c3, c4, c5, c6, c7, c8); }, 20.0);
  ASSERT_TRUE(all) << "not every topic delivered a sample; peer stderr:\n" << peer.err();
  auto expect_intact = [](const auto& check, auto expected, const char* name) {
    for (const auto& s : check.got) {
      EXPECT_TRUE(s == expected) << name << " changed on the way:\n"
                                 << dds::to_json(s) << "\nexpected\n"
                                 << dds::to_json(expected);
    }
    EXPECT_EQ(check.reader.counters().rejected, 0u) << name;
  };
  expect_intact(c1, dds::filled_sample<msg::VehicleState>(42), "VehicleState");
  expect_intact(c2, dds::filled_sample<msg::SonarImage>(42), "SonarImage");
  expect_intact(c3, dds::filled_sample<msg::ObstacleMap>(42), "ObstacleMap");
  expect_intact(c4, dds::filled_sample<msg::PlannedPath>(42), "PlannedPath");
  expect_intact(c5, dds::filled_sample<msg::ActuatorCommand>(42), "ActuatorCommand");
  expect_intact(c6, dds::filled_sample<msg::MissionGoal>(42), "MissionGoal");
  expect_intact(c7, dds::filled_sample<msg::Health>(42), "Health");
  expect_intact(c8, dds::filled_sample<msg::Contact>(42), "Contact");
  peer.signal(SIGTERM);
  EXPECT_EQ(peer.wait(5.0), 0) << peer.err();
}

// The recorder's pass-through readers: what arrives is exactly the bytes the writer's type
// support produced (padded as on the wire), with the header read from them.
template <class T>
struct RawCheck {
  explicit RawCheck(dds::Participant& p)
      : reader(dds::RawReader::of<T>(p, test::spec_of(dds::MsgTraits<T>::name))) {}
  bool poll() {
    reader->take(got, 0.0, meta);
    return !got.empty();
  }
  void expect_intact(const char* name) const {
    const T expected = dds::filled_sample<T>(42);
    // On the wire the payload is padded with zeros to a multiple of 4 bytes.
    auto bytes = dds::to_cdr(expected);
    bytes.resize((bytes.size() + 3) / 4 * 4, 0);
    for (const auto& s : got) {
      EXPECT_EQ(s.cdr, bytes) << name << ": the recorded bytes differ from the writer's";
      EXPECT_EQ(s.header.seq, expected.header().seq()) << name;
      EXPECT_EQ(s.header.stamp_s, expected.header().stamp_s()) << name;
      EXPECT_EQ(s.header.source_stamp_s, expected.header().source_stamp_s()) << name;
    }
    EXPECT_EQ(reader->counters().rejected, 0u) << name;
    EXPECT_EQ(meta.size(), got.size()) << name;
  }
  std::unique_ptr<dds::RawReader> reader;
  std::vector<dds::RawSample> got;
  std::vector<dds::SampleMeta> meta;
};

TEST(Exchange, PassThroughReadersGetTheWritersBytes) {
  const int domain = test::private_domain(28);
  auto p = test::test_participant(domain);
  RawCheck<msg::VehicleState> c1(*p);
  RawCheck<msg::SonarImage> c2(*p);
  RawCheck<msg::ObstacleMap> c3(*p);
  RawCheck<msg::PlannedPath> c4(*p);
  RawCheck<msg::ActuatorCommand> c5(*p);
  RawCheck<msg::MissionGoal> c6(*p);
  RawCheck<msg::Health> c7(*p);
  RawCheck<msg::Contact> c8(*p);
  Process peer({test::bin("taut-test-peer"), "publish-all", "--domain", std::to_string(domain),
                "--seed", "42", "--rate", "20"});
  const bool all =
      test::wait_until([&] { return every_polled(c1, c2, c3, c4, c5, c6, c7, c8); }, 20.0);
  ASSERT_TRUE(all) << "not every topic delivered a sample; peer stderr:\n" << peer.err();
  c1.expect_intact("VehicleState");
  c2.expect_intact("SonarImage");
  c3.expect_intact("ObstacleMap");
  c4.expect_intact("PlannedPath");
  c5.expect_intact("ActuatorCommand");
  c6.expect_intact("MissionGoal");
  c7.expect_intact("Health");
  c8.expect_intact("Contact");
  peer.signal(SIGTERM);
  EXPECT_EQ(peer.wait(5.0), 0) << peer.err();
}

// A pass-through reader does not decode: bytes with a header pass as they came (a recording
// keeps what the wire carried), bytes too short for one are refused and counted.
TEST(Exchange, PassThroughReaderRefusesPayloadsWithoutAHeader) {
  const int domain = test::private_domain(29);
  auto p = test::test_participant(domain);
  auto state = dds::RawReader::of<msg::VehicleState>(*p, dds::topics::kVehicleState);
  auto sonar = dds::RawReader::of<msg::SonarImage>(*p, dds::topics::kSonarImage);
  Process peer(
      {test::bin("taut-test-peer"), "garbage", "--domain", std::to_string(domain), "--rate", "20"});
  std::vector<dds::RawSample> states, images;
  std::vector<dds::SampleMeta> meta;
  const bool seen = test::wait_until(
      [&] {
        state->take(states, 0.0, meta);
        sonar->take(images, 0.0, meta);
        return states.size() >= 6 && state->counters().rejected >= 3 && !images.empty();
      },
      20.0);
  ASSERT_TRUE(seen) << "took " << states.size() << " states (" << state->counters().rejected
                    << " refused), " << images.size() << " images; peer:\n"
                    << peer.err();
  EXPECT_EQ(state->counters().last_rejection(),
            "payload of 12 bytes, shorter than a sample header (36)")
      << "10 bytes sent, padded to 12 on the wire";
  // The valid and the NaN state both pass (the NaN one is for a decoding reader to refuse).
  msg::VehicleState decoded;
  std::size_t valid = 0, invalid = 0;
  for (const auto& s : states) {
    ASSERT_TRUE(dds::from_cdr(s.cdr, decoded));
    (dds::validate_sample(decoded).empty() ? valid : invalid)++;
  }
  EXPECT_GT(valid, 0u);
  EXPECT_GT(invalid, 0u);
  // The huge image has a header, and does not decode: recorded as received.
  msg::SonarImage image;
  EXPECT_FALSE(dds::from_cdr(images.front().cdr, image));
  EXPECT_EQ(sonar->counters().rejected, 0u);
  EXPECT_TRUE(peer.running()) << "the peer died";
  peer.signal(SIGTERM);
  EXPECT_EQ(peer.wait(5.0), 0) << peer.err();
}

TEST(Exchange, MalformedAndInvalidSamplesAreRejectedAndCounted) {
  const int domain = test::private_domain(2);
  auto p = test::test_participant(domain);
  dds::Reader<msg::VehicleState> state(*p, dds::topics::kVehicleState);
  dds::Reader<msg::SonarImage> sonar(*p, dds::topics::kSonarImage);
  Process peer(
      {test::bin("taut-test-peer"), "garbage", "--domain", std::to_string(domain), "--rate", "20"});
  std::vector<msg::VehicleState> good;
  std::vector<msg::SonarImage> sonar_got;
  const bool seen = test::wait_until(
      [&] {
        state.take(good, 0.0);
        sonar.take(sonar_got, 0.0);
        return good.size() >= 3 && state.counters().rejected >= 6 && sonar.counters().rejected >= 3;
      },
      20.0);
  ASSERT_TRUE(seen) << "accepted " << good.size() << ", rejected " << state.counters().rejected
                    << " state and " << sonar.counters().rejected << " sonar samples; peer:\n"
                    << peer.err();
  EXPECT_TRUE(sonar_got.empty()) << "a malformed sonar image came through";
  // What passed is exactly the valid sample; the NaN one and the truncated ones did not.
  auto expected = dds::filled_sample<msg::VehicleState>(4);
  for (auto& s : good) {
    EXPECT_EQ(s.nav().x_m(), expected.nav().x_m());
    EXPECT_EQ(dds::validate_sample(s), "");
  }
  EXPECT_TRUE(peer.running()) << "the peer died";
  const std::string why = state.counters().last_rejection();
  EXPECT_TRUE(why == "nav.x_m is not finite" ||
              why == "malformed payload (CDR deserialization failed)")
      << why;
  peer.signal(SIGTERM);
  EXPECT_EQ(peer.wait(5.0), 0) << peer.err();
}

}  // namespace
}  // namespace taut
