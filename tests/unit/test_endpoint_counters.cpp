// An endpoint's longest gap between writes or receptions, which Health carries beside its
// deadline misses.
#include <gtest/gtest.h>

#include "common/dds/endpoint.hpp"

namespace taut::dds {
namespace {

TEST(EndpointCounters, LongestGapBetweenEventsInTimeOrder) {
  EndpointCounters c("taut/vehicle_state", true);
  EXPECT_EQ(c.max_gap_s, 0.0);
  c.note_event(100.0);
  EXPECT_EQ(c.max_gap_s, 0.0);  // one event: no gap yet
  c.note_event(100.05);
  c.note_event(100.152);  // 102 ms
  c.note_event(100.14);   // out of order (a second writer): not a gap
  c.note_event(100.2);
  EXPECT_NEAR(c.max_gap_s, 0.102, 1e-9);
}

}  // namespace
}  // namespace taut::dds
