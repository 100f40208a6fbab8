#include <gtest/gtest.h>

#include <sched.h>

#include "tools/taut/stall_monitor.hpp"

namespace taut::cli {
namespace {

// A stall of the whole host is seen by every CPU's thread: one stall, spanning them all.
// Stalls of one CPU at other times stay apart, in time order.
TEST(StallMonitor, OverlappingStallsOfSeveralCpusAreOne) {
  const auto m = merge_stalls({{10.035, 0.045}, {10.000, 0.040}, {10.030, 0.010}, {12.0, 0.025},
                               {11.0, 0.021}});
  ASSERT_EQ(m.size(), 3u);
  EXPECT_DOUBLE_EQ(m[0].start_wall_s, 10.000);
  EXPECT_NEAR(m[0].duration_s, 0.080, 1e-12);  // 10.000 to 10.080
  EXPECT_DOUBLE_EQ(m[1].start_wall_s, 11.0);
  EXPECT_DOUBLE_EQ(m[2].start_wall_s, 12.0);
  EXPECT_TRUE(merge_stalls({}).empty());
}

// One pinned thread per CPU this process may run on, as cyclictest --smp does.
TEST(StallMonitor, WatchesEveryAllowedCpu) {
  cpu_set_t allowed;
  ASSERT_EQ(::sched_getaffinity(0, sizeof allowed, &allowed), 0);
  StallMonitor monitor;
  monitor.start(0);
  EXPECT_EQ(monitor.threads(), static_cast<std::size_t>(CPU_COUNT(&allowed)));
  monitor.stop();
  EXPECT_EQ(monitor.threads(), 0u);
}

}  // namespace
}  // namespace taut::cli
