#pragma once
// The sonar emulator's logic without DDS: pings at its rate from the vehicle's true pose at
// the ping time (the newest VehicleState, dead-reckoned to the ping) against the true
// obstacles, giving the SonarImage to publish. taut-sonar wraps it with DDS; `taut sim`
// calls it directly.

#include <optional>
#include <string>
#include <vector>

#include "common/scenario/scenario.hpp"
#include "common/sonar/sonar.hpp"
#include "common/status/status.hpp"
#include "components/common/provenance.hpp"
#include "taut/msg/sonar_image.h"
#include "taut/msg/vehicle_state.h"

namespace taut::components {

// What the sonar does with a rate_hz above its single-ping limit.
enum class RateLimit { kWarn, kEnforce };

struct SonarComponentParams {
  double rate_hz = 15.0;
  RateLimit rate_limit = RateLimit::kWarn;
  std::string scenario = "deploy/scenarios/fig6a.yaml";
  double max_state_age_s = 0.5;
  sonar::SonarParams sonar;

  template <class V>
  void describe(V& v) {
    v.number("rate_hz", rate_hz, 0.1, 100.0, "ping rate, sim time [Hz]");
    v.choice(
        "rate_limit", rate_limit, {{"warn", RateLimit::kWarn}, {"enforce", RateLimit::kEnforce}},
        "a single-ping sonar cannot ping faster than c / (2 range_max_m) (7.5 Hz at 100 m): "
        "warn (ping at rate_hz anyway, as the paper's 15 Hz does) or enforce (ping at the limit)");
    v.file("scenario", scenario,
           "scenario file with the true obstacles (relative: to the working "
           "directory, else beside this file, else in share/taut, the installed deploy/)");
    v.number("max_state_age_s", max_state_age_s, 0.01, 10.0,
             "no ping when the newest VehicleState is older than this [s]");
    v.section("sonar", sonar, "sonar geometry, physics and noise");
  }
  template <class C>
  void validate(C& c) const {
    c.require(sonar.range_min_m < sonar.range_max_m, "sonar.range_min_m",
              "must be below sonar.range_max_m (" + std::to_string(sonar.range_max_m) + ")");
  }
};

// The sonar's modes (Health).
enum class SonarMode { kWaitingForState, kStaleState, kPinging };
constexpr const char* mode_name(SonarMode m) {
  switch (m) {
    case SonarMode::kWaitingForState:
      return "WAITING_FOR_STATE";
    case SonarMode::kStaleState:
      return "STALE_STATE";
    case SonarMode::kPinging:
      return "PINGING";
  }
  return "?";
}

class SonarNode {
 public:
  // What a cycle takes: the newest VehicleState that came since the last cycle.
  struct Inputs {
    std::optional<msg::VehicleState> state;
  };

  // `world`: the true obstacles that stand still; `moving`: those that move, rendered where
  // they are at each ping's time.
  SonarNode(const SonarComponentParams& p, const std::vector<geometry::Polygon>& world,
            std::vector<scenario::Obstacle> moving = {});
  double ping_rate_hz() const { return ping_rate_hz_; }
  void start(runtime::Status& st);
  // One cycle (a ping at sim time `now`), the same in taut-sonar and in `taut sim`
  // (docs/architecture.md): the image goes to `emit`, derived from the ping at `now` and placed
  // from the newest state; nothing without a fresh enough state. Always true: the ping is its
  // own input.
  bool cycle(runtime::Status& st, double now, Inputs in, const Emit<msg::SonarImage>& emit);

  // The parts of a cycle, for tests.
  void on_state(const msg::VehicleState& s) {
    state_ = s;
    have_state_ = true;
  }
  // The stamp of the VehicleState the pings are placed from.
  double state_stamp_s() const { return state_.header().stamp_s(); }
  // One ping at sim time `now`; false (nothing to publish) without a fresh enough state.
  bool step(runtime::Status& st, double now, msg::SonarImage& out);

 private:
  SonarComponentParams params_;
  sonar::Emulator emulator_;
  sonar::World world_;
  sonar::World still_;  // the still obstacles' edges, which world_ adds the moving ones to
  std::vector<scenario::Obstacle> moving_;
  double ping_rate_hz_;
  bool have_state_ = false;
  msg::VehicleState state_;
  std::uint64_t stale_pose_skips_ = 0;
};

}  // namespace taut::components
