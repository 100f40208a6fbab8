// An endpoint's record of late gaps, which Health carries to say when a deadline was missed.
#include <gtest/gtest.h>

#include "common/dds/endpoint.hpp"

namespace taut::dds {
namespace {

TEST(EndpointCounters, LateGapsAreThoseOverTheDeadlineLessAMillisecond) {
  EndpointCounters c("taut/vehicle_state", true);
  c.note_event(100.0);
  c.note_event(100.2);  // no deadline yet: nothing is late
  c.set_deadline(0.075);
  c.note_event(100.25);
  c.note_event(100.3235);  // 73.5 ms: within the deadline and its truncated millisecond
  c.note_event(100.3980);  // 74.5 ms: Fast DDS's whole-millisecond timer calls this late
  c.note_event(100.5);     // 102 ms
  c.note_event(100.49);    // out of order (a second writer): not a gap
  c.note_event(100.55);
  EXPECT_EQ(c.late_gaps(), 2u);
  const auto recent = c.take_recent_late_gaps();
  ASSERT_EQ(recent.size(), 2u);
  EXPECT_DOUBLE_EQ(recent[0].end_unix_s, 100.3980);
  EXPECT_NEAR(recent[0].gap_s, 0.0745, 1e-9);
  EXPECT_NEAR(recent[1].gap_s, 0.102, 1e-9);
  EXPECT_TRUE(c.take_recent_late_gaps().empty());  // taken
  EXPECT_EQ(c.late_gaps(), 2u);                    // still counted
}

TEST(EndpointCounters, KeepsTheFirstFewLateGapsBetweenHealthSamplesAndCountsAll) {
  EndpointCounters c("taut/sonar_image", false);
  c.set_deadline(0.1);
  for (int i = 0; i <= 20; ++i) c.note_event(10.0 + 0.2 * i);
  EXPECT_EQ(c.late_gaps(), 20u);
  EXPECT_EQ(c.take_recent_late_gaps().size(), EndpointCounters::kRecentLateGaps);
}

}  // namespace
}  // namespace taut::dds
