#pragma once
// Sim time with time warp (MOOS-IvP's MOOSTimeWarp is the model):
//   sim_s = warp * (wall - epoch)
// where wall is the system clock (CLOCK_REALTIME, shared by every process on a host and,
// with NTP or PTP, across hosts) and epoch is a shared instant set by whoever launches the
// processes (`--epoch` or TAUT_EPOCH, seconds since the Unix epoch; default 0). With warp 1
// and the default epoch, sim time is Unix time. Every rate and every deadline in Taut is
// stated in sim time and scaled by 1/warp into wall time.

#include <chrono>
#include <string>

namespace taut::runtime {

class Clock {
 public:
  using WallClock = std::chrono::system_clock;

  // Throws std::invalid_argument unless warp is finite and in [0.01, 1000].
  explicit Clock(double warp = 1.0, double epoch_unix_s = 0.0);

  double warp() const { return warp_; }
  double epoch_unix_s() const { return epoch_unix_s_; }

  // Sim time now, in seconds.
  double now() const;
  // Sim time of a wall instant.
  double to_sim(WallClock::time_point wall) const;
  // Wall instant of a sim time.
  WallClock::time_point to_wall(double sim_s) const;
  // A sim-time span as a wall-time duration (divided by warp).
  std::chrono::nanoseconds wall_duration(double sim_span_s) const;

 private:
  double warp_;
  double epoch_unix_s_;
};

}  // namespace taut::runtime
