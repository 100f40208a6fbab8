#include "common/util/stats.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace taut::util {

double percentile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  q = std::clamp(q, 0.0, 1.0);
  std::sort(values.begin(), values.end());
  const double pos = q * static_cast<double>(values.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const auto hi = std::min(lo + 1, values.size() - 1);
  const double frac = pos - static_cast<double>(lo);
  return values[lo] + (values[hi] - values[lo]) * frac;
}

double least_squares_slope(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size())
    throw std::invalid_argument("least_squares_slope: x and y differ in size");
  const std::size_t n = x.size();
  if (n < 2) return 0.0;
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < n; ++i) {
    mx += x[i];
    my += y[i];
  }
  mx /= static_cast<double>(n);
  my /= static_cast<double>(n);
  double sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < n; ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
  }
  return sxx > 0 ? sxy / sxx : 0.0;
}

Summary summarize(const std::vector<double>& values) {
  Summary s;
  s.count = values.size();
  if (values.empty()) return s;
  auto [mn, mx] = std::minmax_element(values.begin(), values.end());
  s.min = *mn;
  s.max = *mx;
  s.mean = std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(s.count);
  double ss = 0.0;
  for (double v : values) ss += (v - s.mean) * (v - s.mean);
  s.stddev = std::sqrt(ss / static_cast<double>(s.count));
  std::vector<double> sorted = values;
  std::sort(sorted.begin(), sorted.end());
  s.p50 = percentile(sorted, 0.5);
  s.p99 = percentile(sorted, 0.99);
  return s;
}

Window::Window(std::size_t capacity) : capacity_(std::max<std::size_t>(capacity, 1)) {
  ring_.reserve(capacity_);
}

void Window::add(double v) {
  if (ring_.size() < capacity_) {
    ring_.push_back(v);
  } else {
    ring_[next_] = v;
  }
  next_ = (next_ + 1) % capacity_;
  if (total_ == 0 || v > max_) max_ = v;
  ++total_;
}

std::vector<double> Window::values() const {
  if (ring_.size() < capacity_) return ring_;
  std::vector<double> out;
  out.reserve(capacity_);
  for (std::size_t i = 0; i < capacity_; ++i) out.push_back(ring_[(next_ + i) % capacity_]);
  return out;
}

void Window::clear() {
  ring_.clear();
  next_ = 0;
  total_ = 0;
  max_ = 0.0;
}

}  // namespace taut::util
