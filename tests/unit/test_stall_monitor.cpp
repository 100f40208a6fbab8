#include <gtest/gtest.h>

#include <sched.h>
#include <unistd.h>

#include "common/analysis/stall_monitor.hpp"

namespace taut::analysis {
namespace {

// A stall of the whole host is seen by every CPU's thread: one stall, spanning them all.
// Stalls of one CPU at other times stay apart, in time order.
TEST(StallMonitor, OverlappingStallsOfSeveralCpusAreOne) {
  const auto m = merge_stalls(
      {{10.035, 0.045}, {10.000, 0.040}, {10.030, 0.010}, {12.0, 0.025}, {11.0, 0.021}});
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
  EXPECT_EQ(monitor.cpus_pinned(),
            fifo ? static_cast<std::size_t>(CPU_COUNT(&allowed)) : 0u);  // for the summary
}

// Every wake-up goes into its CPU's histogram, as cyclictest counts them; stalls (over the 20 ms
// threshold) are also kept with their times. Both survive the recording's text, and reset()
// starts a soak's next leg afresh.
TEST(StallMonitor, HistogramPerCpuAndStallsOverTheThreshold) {
  StallMonitor monitor(0.02);
  monitor.note_wake(10.0, 0.0005, 0);  // timer noise: on time
  monitor.note_wake(11.0, 0.003, 0);   // 2-5 ms
  monitor.note_wake(12.0, 0.025, 0);   // 20-50 ms: a stall
  monitor.note_wake(12.01, 0.004, 1);  // the other CPU
  monitor.note_wake(13.0, 0.080, 1);   // over 50 ms: a stall
  const auto hs = monitor.histograms();
  ASSERT_EQ(hs.size(), 2u);
  EXPECT_EQ(hs[0].cpu, 0);
  EXPECT_EQ(hs[0].wakeups, 3u);
  EXPECT_EQ(hs[0].late, (std::array<std::uint64_t, 6>{0, 1, 0, 0, 1, 0}));
  EXPECT_DOUBLE_EQ(hs[0].worst_s, 0.025);
  EXPECT_EQ(hs[1].late, (std::array<std::uint64_t, 6>{0, 1, 0, 0, 0, 1}));
  ASSERT_EQ(monitor.stalls().size(), 2u);
  EXPECT_DOUBLE_EQ(monitor.stalls()[0].start_wall_s, 12.0);

  const auto back = parse_histograms(histograms_text(hs));
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[1].cpu, 1);
  EXPECT_EQ(back[1].wakeups, 2u);
  EXPECT_EQ(back[1].late, hs[1].late);
  EXPECT_NEAR(back[1].worst_s, 0.080, 1e-9);
  const auto stalls = parse_stalls(stalls_text(monitor.stalls()));
  ASSERT_EQ(stalls.size(), 2u);
  EXPECT_NEAR(stalls[1].duration_s, 0.080, 1e-9);
  EXPECT_TRUE(parse_histograms("garbage;1:2").empty());

  monitor.reset();
  EXPECT_TRUE(monitor.histograms().empty());
  EXPECT_TRUE(monitor.stalls().empty());
}

}  // namespace
}  // namespace taut::analysis
