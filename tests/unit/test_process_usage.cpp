#include <gtest/gtest.h>

#include <vector>

#include "common/status/memory.hpp"

// The process usage every component's Health reports: resident memory follows pages touched,
// CPU time follows work done.
TEST(ProcessUsage, RssFollowsTouchedPagesAndCpuFollowsWork) {
  const auto before = taut::runtime::process_usage();
  EXPECT_GT(before.rss_bytes, 0u);
  std::vector<char> block(64u << 20);
  for (std::size_t i = 0; i < block.size(); i += 4096) block[i] = static_cast<char>(i);
  const auto touched = taut::runtime::process_usage();
  EXPECT_GE(touched.rss_bytes, before.rss_bytes + (60u << 20));
  volatile double x = 0;
  auto now = touched;
  for (long i = 0; now.cpu_s < touched.cpu_s + 0.02 && i < 2000; ++i) {
    for (int j = 0; j < 200000; ++j) x = x + 1e-9 * j;
    now = taut::runtime::process_usage();
  }
  EXPECT_GE(now.cpu_s, touched.cpu_s + 0.02);
  EXPECT_EQ(block[4096], static_cast<char>(4096));
}
