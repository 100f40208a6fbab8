// deploy/qos/taut_qos.xml against the rules its header states: deadlines at 1.5 nominal
// periods (clear of Fast DDS 2.9's whole-millisecond truncation), MANUAL_BY_TOPIC liveliness
// with a lease that fits the rate, a short participant lease, and warp scaling.
#include <gtest/gtest.h>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

#include "dds_fixture.hpp"

namespace taut {
namespace {
namespace fdds = eprosima::fastdds::dds;

double seconds(const eprosima::fastrtps::Duration_t& d) {
  return static_cast<double>(d.seconds) + static_cast<double>(d.nanosec) * 1e-9;
}

TEST(QosProfiles, DeadlinesAndLeasesFollowTheNominalRates) {
  auto p = test::test_participant(test::private_domain(6));
  for (const auto& t : dds::topics::kAll) {
    SCOPED_TRACE(std::string(t.name));
    const auto w = p->writer_qos(t);
    const auto r = p->reader_qos(t);
    EXPECT_EQ(w.reliability().kind, fdds::RELIABLE_RELIABILITY_QOS);
    if (t.nominal_rate_hz <= 0.0) {
      EXPECT_EQ(w.deadline().period, eprosima::fastrtps::c_TimeInfinite);
      continue;
    }
    const double period = 1.0 / t.nominal_rate_hz;
    const double deadline = seconds(w.deadline().period);
    EXPECT_NEAR(deadline, 1.5 * period, 1e-3) << "deadline is not 1.5 periods";
    EXPECT_GE(deadline, period + 0.003) << "too close to the period for 2.9's ms truncation";
    EXPECT_EQ(seconds(r.deadline().period), deadline) << "reader and writer deadlines differ";
    EXPECT_EQ(w.liveliness().kind, fdds::MANUAL_BY_TOPIC_LIVELINESS_QOS);
    EXPECT_EQ(r.liveliness().kind, fdds::MANUAL_BY_TOPIC_LIVELINESS_QOS);
    const double lease = seconds(w.liveliness().lease_duration);
    EXPECT_GE(lease, 3.0 * period) << "lease shorter than three periods";
    EXPECT_LE(lease, std::max(0.5, 3.0 * period)) << "a stalled writer would go unnoticed too long";
    EXPECT_EQ(seconds(r.liveliness().lease_duration), lease);
  }
}

TEST(QosProfiles, EveryWriterHoldsHalfASecondForRepair) {
  auto p = test::test_participant(test::private_domain(6));
  for (const auto& t : dds::topics::kAll) {
    SCOPED_TRACE(std::string(t.name));
    if (t.nominal_rate_hz <= 0.0) continue;
    const auto w = p->writer_qos(t);
    ASSERT_EQ(w.history().kind, fdds::KEEP_LAST_HISTORY_QOS);
    const double held_s = static_cast<double>(w.history().depth) / t.nominal_rate_hz;
    EXPECT_GE(held_s, 0.5 - 1e-9)
        << "a reliable recorder that lost a fragment could not be repaired";
  }
}

std::unique_ptr<dds::Participant> participant(int domain, const std::string& profile,
                                              double warp = 1.0) {
  dds::ParticipantOptions o;
  o.domain_id = test::private_domain(domain);
  o.profile = profile;
  o.warp = warp;
  return std::make_unique<dds::Participant>(o);
}

// A lost sample holds back every later one until the writer's next heartbeat starts its
// repair: over UDP the heartbeat must leave the repair inside the deadline's margin.
TEST(QosProfiles, HeartbeatsRepairALossWithinTheDeadline) {
  auto p = participant(6, "taut.participant.udp");
  for (const auto& t : dds::topics::kAll) {
    SCOPED_TRACE(std::string(t.name));
    const double heartbeat = seconds(p->writer_qos(t).reliable_writer_qos().times.heartbeatPeriod);
    if (t.nominal_rate_hz <= 0.0) {
      EXPECT_LE(heartbeat, 0.1) << "an event's repair would wait for Fast DDS's 3 s default";
      continue;
    }
    const double period = 1.0 / t.nominal_rate_hz;
    const double margin = seconds(p->writer_qos(t).deadline().period) - period;
    EXPECT_LE(heartbeat, margin / 2.0 + 1e-9) << "a repair would not fit in the deadline";
    EXPECT_GE(heartbeat, dds::kMinScaledS);
    EXPECT_LE(seconds(p->reader_qos(t).reliable_reader_qos().times.heartbeatResponseDelay), 0.001);
  }
}

// Over shared memory nothing is lost, and fast heartbeats cost CPU: the one-host profile keeps
// Fast DDS's 3 s for every writer.
TEST(QosProfiles, TheOneHostProfileKeepsTheDefaultHeartbeat) {
  auto p = participant(6, "taut.participant");
  for (const auto& t : dds::topics::kAll) {
    EXPECT_EQ(seconds(p->writer_qos(t).reliable_writer_qos().times.heartbeatPeriod), 3.0) << t.name;
  }
}

TEST(QosProfiles, WarpDividesHeartbeatsDownToTheTimerFloor) {
  auto p1 = participant(7, "taut.participant.udp", 1.0);
  auto p2 = participant(8, "taut.participant.udp", 2.0);
  auto p15 = participant(15, "taut.participant.udp", 15.0);
  const auto& t = dds::topics::kSonarImage;
  auto heartbeat = [&](dds::Participant& p) {
    return seconds(p.writer_qos(t).reliable_writer_qos().times.heartbeatPeriod);
  };
  EXPECT_NEAR(heartbeat(*p2), heartbeat(*p1) / 2.0, 1e-9);
  EXPECT_NEAR(heartbeat(*p15), dds::kMinScaledS, 1e-9);
}

TEST(QosProfiles, WarpDividesDeadlinesAndLeases) {
  auto p1 = test::test_participant(test::private_domain(7), 1.0);
  auto p4 = test::test_participant(test::private_domain(8), 4.0);
  const auto& t = dds::topics::kSonarImage;
  EXPECT_NEAR(seconds(p4->writer_qos(t).deadline().period),
              seconds(p1->writer_qos(t).deadline().period) / 4.0, 1e-9);
  EXPECT_NEAR(seconds(p4->reader_qos(t).liveliness().lease_duration),
              seconds(p1->reader_qos(t).liveliness().lease_duration) / 4.0, 1e-9);
}

TEST(QosProfiles, WarpThatWouldBreakMillisecondTimersIsRefused) {
  auto p = test::test_participant(test::private_domain(14), 100.0);
  try {
    p->writer_qos(dds::topics::kVehicleState);
    FAIL() << "a 0.75 ms deadline was accepted";
  } catch (const dds::DdsError& e) {
    EXPECT_NE(std::string(e.what()).find("data_writer profile 'taut.vehicle_state': deadline"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("use a smaller warp"), std::string::npos) << e.what();
  }
}

// The highest warp the shipped file allows is what a participant accepts: 75 ms at warp 15 is
// 5 ms (to rounding), one more and it is refused.
TEST(QosProfiles, WarpLimitIsTheShortestDurationOverTheFloor) {
  const dds::WarpLimit l = dds::warp_limit(dds::default_qos_file());
  EXPECT_NEAR(l.max_warp, 15.0, 1e-9);
  EXPECT_NE(l.limited_by.find("deadline 0.075 s"), std::string::npos) << l.limited_by;
  auto p15 = test::test_participant(test::private_domain(15), 15.0);
  for (const auto& t : dds::topics::kAll) {
    EXPECT_NO_THROW(p15->writer_qos(t)) << t.name;
    EXPECT_NO_THROW(p15->reader_qos(t)) << t.name;
  }
  EXPECT_FALSE(dds::warp_allows(0.075, 15.01));
}

TEST(QosProfiles, ParticipantDropsACrashedPeerWithinThreeSeconds) {
  fdds::DomainParticipantQos q;
  dds::load_qos_file(dds::default_qos_file());
  for (const char* profile : {"taut.participant", "taut.participant.udp", "taut.participant.lan"}) {
    ASSERT_EQ(fdds::DomainParticipantFactory::get_instance()->get_participant_qos_from_profile(
                  profile, q),
              eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK)
        << profile;
    const auto& d = q.wire_protocol().builtin.discovery_config;
    EXPECT_LE(seconds(d.leaseDuration), 3.0) << profile;
    EXPECT_LT(seconds(d.leaseDuration_announcementperiod), seconds(d.leaseDuration)) << profile;
  }
}

TEST(QosProfiles, UnknownProfileIsAClearError) {
  dds::ParticipantOptions o;
  o.domain_id = test::private_domain(9);
  o.profile = "taut.nope";
  try {
    dds::Participant p(o);
    FAIL() << "no error";
  } catch (const dds::DdsError& e) {
    EXPECT_NE(std::string(e.what()).find("no participant profile 'taut.nope'"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace taut
