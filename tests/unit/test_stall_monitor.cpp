#include <gtest/gtest.h>

#include <sched.h>
#include <unistd.h>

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
  EXPECT_EQ(m[0].cpus, 3);
  EXPECT_EQ(m[1].cpus, 1);
  EXPECT_DOUBLE_EQ(m[1].start_wall_s, 11.0);
  EXPECT_DOUBLE_EQ(m[2].start_wall_s, 12.0);
  EXPECT_TRUE(merge_stalls({}).empty());
}

// At SCHED_FIFO, one pinned thread per CPU this process may run on, as cyclictest --smp does.
// Without real-time priority, one unpinned thread: a pinned one at normal priority would wait
// behind the components on its CPU and report that wait as the host's stall.
TEST(StallMonitor, WatchesEveryAllowedCpuOrFallsBackToOneThread) {
  cpu_set_t allowed;
  ASSERT_EQ(::sched_getaffinity(0, sizeof allowed, &allowed), 0);
  StallMonitor monitor;
  EXPECT_FALSE(monitor.start(0));
  EXPECT_EQ(monitor.threads(), 1u);
  EXPECT_FALSE(monitor.fifo());
  const bool fifo = monitor.start(1);  // root or CAP_SYS_NICE (CI runs as root)
  EXPECT_EQ(fifo, monitor.fifo());
  EXPECT_EQ(monitor.threads(), fifo ? static_cast<std::size_t>(CPU_COUNT(&allowed)) : 1u);
  if (::geteuid() == 0) {
    EXPECT_TRUE(fifo) << "root was refused SCHED_FIFO";
  }
  monitor.stop();
  EXPECT_EQ(monitor.threads(), 0u);
  EXPECT_EQ(monitor.cpus_pinned(), fifo ? static_cast<std::size_t>(CPU_COUNT(&allowed)) : 0u);  // for the summary
}

}  // namespace
}  // namespace taut::cli
