#pragma once
// taut-sonar: pings the emulator at its rate from the vehicle's true pose at the ping time
// (the newest VehicleState, dead-reckoned to the ping) against a scenario's true obstacles,
// and publishes SonarImage stamped with the ping time.

#include <memory>
#include <string>

#include "common/dds/reader.hpp"
#include "common/dds/writer.hpp"
#include "common/runtime/component.hpp"
#include "common/sonar/sonar.hpp"

namespace taut::components {

struct SonarComponentParams {
  double rate_hz = 15.0;
  std::string rate_limit = "warn";
  std::string scenario = "deploy/scenarios/fig6a.yaml";
  double max_state_age_s = 0.5;
  sonar::SonarParams sonar;

  template <class V> void describe(V& v) {
    v.number("rate_hz", rate_hz, 0.1, 100.0, "ping rate, sim time [Hz]");
    v.choice("rate_limit", rate_limit, {"warn", "enforce"},
             "a single-ping sonar cannot ping faster than c / (2 range_max_m) (7.5 Hz at 100 m): "
             "warn (ping at rate_hz anyway, as the paper's 15 Hz does) or enforce (ping at the limit)");
    v.text("scenario", scenario, "scenario file with the true obstacles (relative: to the working "
                                 "directory, else to the source tree)");
    v.number("max_state_age_s", max_state_age_s, 0.01, 10.0,
             "no ping when the newest VehicleState is older than this [s]");
    v.section("sonar", sonar, "sonar geometry, physics and noise");
  }
};

class SonarComponent : public runtime::Component {
 public:
  explicit SonarComponent(const SonarComponentParams& p);
  ~SonarComponent() override;
  runtime::Schedule schedule() const override { return {ping_rate_hz_, false}; }
  void configure(runtime::Context& ctx) override;
  void activate(runtime::Context& ctx) override;
  void cycle(runtime::Context& ctx, double now_s) override;

 private:
  SonarComponentParams params_;
  sonar::Emulator emulator_;
  sonar::World world_;
  double ping_rate_hz_;
  std::unique_ptr<dds::Reader<msg::VehicleState>> states_;
  std::unique_ptr<dds::Writer<msg::SonarImage>> images_;
  bool have_state_ = false;
  msg::VehicleState state_;
  std::uint64_t stale_pose_skips_ = 0;
};

}  // namespace taut::components
