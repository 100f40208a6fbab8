#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "common/util/stats.hpp"

using taut::util::percentile;
using taut::util::Window;

TEST(Stats, PercentileInterpolatesLikeNumpy) {
  // numpy.percentile([1, 2, 3, 4], [50, 99]) = 2.5, 3.97
  EXPECT_DOUBLE_EQ(percentile({4, 1, 3, 2}, 0.5), 2.5);
  EXPECT_NEAR(percentile({4, 1, 3, 2}, 0.99), 3.97, 1e-12);
  EXPECT_EQ(percentile({}, 0.5), 0.0);
  EXPECT_EQ(percentile({7}, 0.99), 7.0);
}

TEST(Stats, SummaryMomentsAndOrder) {
  const auto s = taut::util::summarize({2, 4, 4, 4, 5, 5, 7, 9});
  EXPECT_EQ(s.count, 8u);
  EXPECT_DOUBLE_EQ(s.mean, 5.0);
  EXPECT_DOUBLE_EQ(s.stddev, 2.0);
  EXPECT_EQ(s.min, 2.0);
  EXPECT_EQ(s.max, 9.0);
  EXPECT_DOUBLE_EQ(s.p50, 4.5);
}

TEST(Stats, WindowKeepsTheNewestAndTheAllTimeMax) {
  Window w(3);
  for (double v : {10.0, 1.0, 2.0, 3.0, 4.0}) w.add(v);
  EXPECT_EQ(w.values(), (std::vector<double>{2.0, 3.0, 4.0}));
  EXPECT_EQ(w.all_time_max(), 10.0);
  EXPECT_EQ(w.total_count(), 5u);
}

TEST(Stats, LeastSquaresSlopeOfALineWithNoise) {
  using taut::util::least_squares_slope;
  std::vector<double> x, y;
  for (int i = 0; i < 100; ++i) {
    x.push_back(i);
    y.push_back(3.0 * i + 7.0 + (i % 2 == 0 ? 0.5 : -0.5));  // noise that averages out
  }
  EXPECT_NEAR(least_squares_slope(x, y), 3.0, 1e-3);
  EXPECT_EQ(least_squares_slope({1.0}, {5.0}), 0.0);
  EXPECT_EQ(least_squares_slope({2.0, 2.0}, {1.0, 9.0}), 0.0);  // no spread in x
  EXPECT_THROW(least_squares_slope({1.0, 2.0}, {1.0}), std::invalid_argument);
}
