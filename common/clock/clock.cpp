#include "common/clock/clock.hpp"

#include <cmath>
#include <stdexcept>

namespace taut::runtime {

Clock::Clock(double warp, double epoch_unix_s) : warp_(warp), epoch_unix_s_(epoch_unix_s) {
  if (!std::isfinite(warp) || warp < 0.01 || warp > 1000.0) {
    throw std::invalid_argument("time warp must be a number in [0.01, 1000], got " +
                                std::to_string(warp));
  }
  if (!std::isfinite(epoch_unix_s) || epoch_unix_s < 0.0) {
    throw std::invalid_argument("epoch must be seconds since the Unix epoch (>= 0), got " +
                                std::to_string(epoch_unix_s));
  }
}

double Clock::to_sim(WallClock::time_point wall) const {
  const double unix_s = std::chrono::duration<double>(wall.time_since_epoch()).count();
  return warp_ * (unix_s - epoch_unix_s_);
}

double Clock::now() const { return to_sim(WallClock::now()); }

Clock::WallClock::time_point Clock::to_wall(double sim_s) const {
  const double unix_s = sim_s / warp_ + epoch_unix_s_;
  return WallClock::time_point(
      std::chrono::duration_cast<WallClock::duration>(std::chrono::duration<double>(unix_s)));
}

std::chrono::nanoseconds Clock::wall_duration(double sim_span_s) const {
  return std::chrono::nanoseconds(static_cast<long long>(std::llround(sim_span_s / warp_ * 1e9)));
}

}  // namespace taut::runtime
