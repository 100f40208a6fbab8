#include <gtest/gtest.h>

#include <sched.h>
#include <unistd.h>

#include "tools/taut/host_time.hpp"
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

// Held time is, per CPU, the union of its holdoffs; a stretch counts its most-held CPU.
TEST(HostTime, CountsTheMostHeldCpuWithinAStretch) {
  const HostTime h({{10.000, 0.003, 1, 0}, {10.001, 0.003, 1, 0}, {10.020, 0.002, 1, 0},
                    {11.0, 0.010, 1, 1}, {10.002, 0.001, 1, 1}});
  EXPECT_NEAR(h.within(9.0, 12.0), 0.011, 1e-12);                // CPU 1: 11 ms against CPU 0's 6
  EXPECT_NEAR(h.within(10.002, 10.021), 0.002 + 0.001, 1e-12);  // CPU 0: 10.002-10.004, 10.020-10.021
  EXPECT_NEAR(h.within(10.005, 10.019), 0.0, 1e-12);
  EXPECT_NEAR(h.within(11.005, 11.5), 0.005, 1e-12);
  EXPECT_EQ(h.within(10.5, 10.4), 0.0);
  EXPECT_EQ(HostTime().within(0, 100), 0.0);
}

// A 77.5 ms gap for a 75 ms deadline: the host's when one CPU was held for the 2.5 ms over,
// Taut's when it was held for less.
TEST(HostTime, ExplainsAGapOnlyWhenOneCpusHeldTimeCoversTheOverrun) {
  const double end = 100.0775, gap = 0.0775, deadline = 0.075;
  EXPECT_TRUE(HostTime({{100.020, 0.003, 1, 0}}).explains(end, gap, deadline));
  EXPECT_FALSE(HostTime({{100.020, 0.002, 1, 0}}).explains(end, gap, deadline));
  EXPECT_FALSE(HostTime({{99.0, 0.050, 1, 0}}).explains(end, gap, deadline));  // before the gap
  EXPECT_TRUE(HostTime().explains(end, 0.070, deadline));  // no miss to explain
  // One CPU held twice adds up ...
  EXPECT_TRUE(HostTime({{100.010, 0.0015, 1, 1}, {100.040, 0.0015, 1, 1}}).explains(end, gap, deadline));
  // ... two CPUs held 1.5 ms each do not: which one the stream ran on is not known.
  EXPECT_FALSE(HostTime({{100.010, 0.0015, 1, 0}, {100.040, 0.0015, 1, 1}}).explains(end, gap, deadline));
}

// Health at 1 Hz: each interval's miss growth is matched to the late gaps that reached their
// deadline in it, Taut's own gaps charged first.
TEST(HostTime, ChargesEachIntervalsMissesToItsGapsTautsFirst) {
  using I = MissInterval;
  using G = LateGapCharge;
  // Interval (1, 2]: one miss, from a gap the host explains; the gap ended after the Health
  // at 2.0 and came with the next one, which changes nothing.
  EXPECT_EQ(misses_the_host_explains({I{1.0, 0}, I{2.0, 1}, I{3.0, 1}}, {G{1.99, 1, true}}, 0.0), 1u);
  // The same miss with Taut's own gap beside the host's: Taut's is charged.
  EXPECT_EQ(misses_the_host_explains({I{1.0, 0}, I{2.0, 1}}, {G{1.5, 1, true}, G{1.6, 1, false}}, 0.0), 0u);
  // Two misses, one gap of each: one is the host's.
  EXPECT_EQ(misses_the_host_explains({I{1.0, 0}, I{2.0, 2}}, {G{1.5, 1, true}, G{1.6, 1, false}}, 0.0), 1u);
  // A host gap is spent once, and not on another interval's misses.
  EXPECT_EQ(misses_the_host_explains({I{1.0, 0}, I{2.0, 1}, I{3.0, 2}}, {G{1.5, 1, true}}, 0.0), 1u);
  // One gap spanning three deadlines explains three misses.
  EXPECT_EQ(misses_the_host_explains({I{1.0, 0}, I{2.0, 3}}, {G{1.5, 3, true}}, 0.0), 3u);
  // Before the mission: not counted.
  EXPECT_EQ(misses_the_host_explains({I{1.0, 0}, I{2.0, 1}}, {G{1.5, 1, true}}, 2.0), 0u);
  // A sample that carried fewer gaps than it counted: no excuse in it or the interval before.
  EXPECT_EQ(misses_the_host_explains({I{1.0, 0}, I{2.0, 1}, I{3.0, 1, false}}, {G{1.5, 1, true}}, 0.0), 0u);
  EXPECT_EQ(misses_the_host_explains({I{1.0, 0}, I{2.0, 1, false}}, {G{1.5, 1, true}}, 0.0), 0u);
  // A miss with no gap at all (the count grew, the gap not seen) is Taut's.
  EXPECT_EQ(misses_the_host_explains({I{1.0, 0}, I{2.0, 1}}, {}, 0.0), 0u);
}

// Holdoffs are the fine record; stalls (over the 20 ms threshold) are a subset.
TEST(StallMonitor, RecordsHoldoffsFinerThanStalls) {
  StallMonitor monitor(0.02, 0.001);
  monitor.note_late_wake(10.0, 0.0005, 0);  // timer noise: neither
  monitor.note_late_wake(12.01, 0.004, 1);   // the other CPU, within the stall below
  monitor.note_late_wake(11.0, 0.003, 0);
  monitor.note_late_wake(12.0, 0.025, 0);
  const auto h = monitor.holdoffs();  // per CPU, in time order
  ASSERT_EQ(h.size(), 3u);
  EXPECT_DOUBLE_EQ(h[0].start_wall_s, 11.0);
  EXPECT_DOUBLE_EQ(h[1].duration_s, 0.025);
  EXPECT_EQ(h[2].cpu, 1);
  ASSERT_EQ(monitor.stalls().size(), 1u);
  EXPECT_DOUBLE_EQ(monitor.stalls()[0].start_wall_s, 12.0);
  monitor.discard_before(11.5);  // written into the previous recording
  EXPECT_EQ(monitor.holdoffs().size(), 2u);
  EXPECT_EQ(monitor.stalls().size(), 1u);
  monitor.discard_before(13.0);
  EXPECT_TRUE(monitor.holdoffs().empty());
  EXPECT_TRUE(monitor.stalls().empty());
}

}  // namespace
}  // namespace taut::cli
