#pragma once
// How much of a stretch of wall time the host held the CPUs, from the stall monitor's holdoffs,
// and whether that is what made a stream miss its deadline.
//
// A gap of `gap_s` between two samples (two writes, or two receptions) ends at `end_s`. The
// host held at least one CPU for H seconds of it (the union of the monitor's late wake-ups,
// so two CPUs held at once count once, and a writer on one CPU and a reader on the other
// held one after the other count twice). The miss is the host's when gap - H is within the
// deadline: given the CPU time the host took, the stream would have kept its deadline.
// Holdoffs are measured by threads that sleep 2 ms, so H under-counts a long holdoff by up to
// that much; the rule errs on the side of blaming Taut.

#include <algorithm>
#include <vector>

#include "tools/taut/stall_monitor.hpp"

namespace taut::cli {

class HostTime {
 public:
  HostTime() = default;
  // Any order, overlapping or not.
  explicit HostTime(std::vector<HostStall> holdoffs) : spans_(merge_stalls(std::move(holdoffs))) {
    double sum = 0;
    for (const auto& s : spans_) {
      before_.push_back(sum);
      sum += s.duration_s;
    }
    total_ = sum;
  }

  // Seconds of [a, b] in which the host held a CPU.
  double within(double a, double b) const { return b <= a ? 0.0 : held_until(b) - held_until(a); }
  double total() const { return total_; }
  bool empty() const { return spans_.empty(); }

  // A gap over the deadline that the host's held time accounts for (see the file comment).
  bool explains(double end_s, double gap_s, double deadline_s) const {
    return gap_s - within(end_s - gap_s, end_s) <= deadline_s;
  }

 private:
  // Held seconds from the first span up to t.
  double held_until(double t) const {
    // The last span starting at or before t.
    auto it = std::upper_bound(spans_.begin(), spans_.end(), t,
                               [](double v, const HostStall& s) { return v < s.start_wall_s; });
    if (it == spans_.begin()) return 0.0;
    const std::size_t i = static_cast<std::size_t>(it - spans_.begin()) - 1;
    return before_[i] + std::min(spans_[i].duration_s, t - spans_[i].start_wall_s);
  }

  std::vector<HostStall> spans_;  // disjoint, in time order
  std::vector<double> before_;    // held seconds before each span
  double total_ = 0;
};

}  // namespace taut::cli
