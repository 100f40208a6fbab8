#pragma once
// When a component's cycle runs: on every input that wakes it, and at least at a rate (Nav2's
// controller runs on each new plan, PX4 modules poll uORB with a timeout). Pure, so the
// executor (component.cpp) and `taut sim` run every component by the same rule.

#include <limits>

namespace taut::runtime {

// Why a cycle runs.
enum class Wake {
  kInput,  // a reader woke the loop (Context::trigger)
  kRate,   // the periodic timer
};

struct Schedule {
  double rate_hz = 10.0;    // [Hz, sim time] periodic cycles; 0: none
  bool on_trigger = false;  // also cycle when a reader wakes the loop
  // With on_trigger and a rate: true, the rate is a floor, a watchdog: periodic cycles pause
  // while inputs come, start 1.5 periods after the last input (the QoS deadline of a stream
  // at that rate, deploy/qos/taut_qos.xml) and follow at the rate until the next input.
  // false: the rate is a clock that inputs do not move (the vehicle's plant).
  bool rate_is_watchdog = true;
  static constexpr double kWatchdogPeriods = 1.5;
};

// The next periodic cycle of a Schedule, by sim time.
class CycleTimer {
 public:
  CycleTimer(const Schedule& s, double start_s)
      : period_(s.rate_hz > 0.0 ? 1.0 / s.rate_hz : 0.0),
        watchdog_(s.on_trigger && s.rate_is_watchdog),
        next_(period_ > 0.0 ? start_s : kNever) {}

  // [s, sim time] when the next periodic cycle is due; +inf without a rate.
  double next_s() const { return next_; }
  bool due(double now_s) const { return now_s >= next_; }

  // A cycle ran at `now_s`, woken for `why`; `took_input`: it found new input. Rate wakes
  // advance by a period; new input holds a triggered schedule's watchdog off 1.5 periods (a
  // wake that found nothing, a match event or data an earlier cycle took, does not).
  void ran(double now_s, Wake why, bool took_input) {
    if (period_ <= 0.0) return;
    if (why == Wake::kRate) {
      next_ += period_;
      // Fell behind by more than a period: skip the missed ticks rather than burst.
      if (next_ < now_s) next_ = now_s + period_;
    }
    if (took_input && watchdog_) next_ = now_s + Schedule::kWatchdogPeriods * period_;
  }

 private:
  static constexpr double kNever = std::numeric_limits<double>::infinity();
  double period_;
  bool watchdog_;
  double next_;
};

}  // namespace taut::runtime
