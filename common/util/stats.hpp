#pragma once
// Order statistics over a bounded window of samples (cycle times, periods, data ages).

#include <cstddef>
#include <vector>

namespace taut::util {

// Percentile of a sample set by linear interpolation between closest ranks
// (the "R-7" definition, as numpy's default). q in [0, 1]. Empty input gives 0.
double percentile(std::vector<double> values, double q);

struct Summary {
  std::size_t count = 0;
  double min = 0.0;
  double max = 0.0;
  double mean = 0.0;
  double stddev = 0.0;  // population standard deviation
  double p50 = 0.0;
  double p99 = 0.0;
};

Summary summarize(const std::vector<double>& values);

// Slope of the least-squares line through (x, y): e.g. a process's memory growth per second.
// 0 with fewer than two points or no spread in x. Throws std::invalid_argument on sizes that
// differ.
double least_squares_slope(const std::vector<double>& x, const std::vector<double>& y);

// Keeps the last `capacity` samples (a ring) plus the all-time maximum and count.
class Window {
 public:
  explicit Window(std::size_t capacity);
  void add(double v);
  // Samples in the window, oldest first.
  std::vector<double> values() const;
  Summary summary() const { return summarize(values()); }
  double all_time_max() const { return max_; }
  std::size_t total_count() const { return total_; }
  void clear();

 private:
  std::vector<double> ring_;
  std::size_t capacity_;
  std::size_t next_ = 0;
  std::size_t total_ = 0;
  double max_ = 0.0;
};

}  // namespace taut::util
