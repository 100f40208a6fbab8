#include <gtest/gtest.h>

#include <stdexcept>

#include "common/clock/clock.hpp"

using taut::runtime::Clock;

TEST(Clock, SimTimeIsWarpTimesWallSinceEpoch) {
  const Clock c(4.0, 1000.0);
  const auto wall = Clock::WallClock::time_point(std::chrono::seconds(1010));
  EXPECT_DOUBLE_EQ(c.to_sim(wall), 40.0);
  EXPECT_EQ(c.to_wall(40.0), wall);
}

TEST(Clock, SpansScaleByWarp) {
  const Clock c(10.0);
  EXPECT_EQ(c.wall_duration(1.0), std::chrono::milliseconds(100));
  EXPECT_EQ(Clock(1.0).wall_duration(0.0667), std::chrono::microseconds(66700));
}

TEST(Clock, NowAdvancesAtWarp) {
  const Clock c(1.0);
  const double a = c.now();
  const double unix_now =
      std::chrono::duration<double>(Clock::WallClock::now().time_since_epoch()).count();
  EXPECT_NEAR(a, unix_now, 1.0);  // warp 1, epoch 0: Unix time
}

TEST(Clock, RejectsBadWarpAndEpoch) {
  EXPECT_THROW(Clock(0.0), std::invalid_argument);
  EXPECT_THROW(Clock(-2.0), std::invalid_argument);
  EXPECT_THROW(Clock(5000.0), std::invalid_argument);
  EXPECT_THROW(Clock(1.0, -1.0), std::invalid_argument);
}
