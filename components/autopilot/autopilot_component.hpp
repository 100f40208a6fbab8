#pragma once
// taut-autopilot: hands the newest PlannedPath and VehicleState to control::Autopilot at
// 20 Hz and publishes its ActuatorCommand. The MissionGoal may carry the current to assume.

#include <memory>

#include "common/control/autopilot.hpp"
#include "common/dds/reader.hpp"
#include "common/dds/writer.hpp"
#include "common/runtime/component.hpp"

namespace taut::components {

struct AutopilotComponentParams {
  double rate_hz = 20.0;
  struct Current {
    std::string source = "mission";
    double speed_mps = 0.0, direction_deg = 0.0;
    double filter_time_constant_s = 20.0;
    template <class V> void describe(V& v) {
      v.choice("source", source, {"mission", "assumed", "estimate"},
               "mission: the MissionGoal's assumption or estimate flag (until one arrives, the "
               "assumed values below); assumed: speed_mps and direction_deg (Assumption 2); "
               "estimate: ground velocity minus water velocity, filtered");
      v.number("speed_mps", speed_mps, 0.0, 3.0, "assumed current speed [m/s]");
      v.number("direction_deg", direction_deg, -360.0, 360.0,
               "assumed direction the water flows toward, clockwise from north [deg]");
      v.number("filter_time_constant_s", filter_time_constant_s, 0.1, 1000.0,
               "low-pass time constant of the online estimate [s]");
    }
  } current;
  struct FailSafe {
    double path_deadline_s = 0.1;
    int max_deadline_misses = 3;
    double max_data_age_s = 1.0;
    double safe_speed_mps = 0.8;
    double safe_hold_s = 10.0;
    int resume_after_paths = 3;
    double max_nav_age_s = 0.5;
    template <class V> void describe(V& v) {
      v.number("path_deadline_s", path_deadline_s, 0.005, 10.0,
               "a PlannedPath is due within this long of the previous one [s, sim time]");
      v.integer("max_deadline_misses", max_deadline_misses, 0, 1000,
                "deadlines missed in a row before SAFE_HOLD");
      v.number("max_data_age_s", max_data_age_s, 0.01, 60.0,
               "a path whose oldest source is older than this is stale [s, sim time]");
      v.number("safe_speed_mps", safe_speed_mps, 0.0, 2.5, "SAFE_HOLD speed through water [m/s]");
      v.number("safe_hold_s", safe_hold_s, 0.0, 600.0, "SAFE_HOLD lasts this long, then SAFE_STOP [s]");
      v.integer("resume_after_paths", resume_after_paths, 1, 1000,
                "fresh paths in a row needed to leave a safe mode");
      v.number("max_nav_age_s", max_nav_age_s, 0.05, 60.0,
               "VehicleState older than this: SAFE_STOP (steering blind is not safe) [s, sim time]");
    }
  } fail_safe;
  control::HeadingControllerParams heading;
  control::SpeedControllerParams speed;

  template <class V> void describe(V& v) {
    v.number("rate_hz", rate_hz, 20.0, 200.0, "ActuatorCommand rate, sim time [Hz]");
    v.section("current", current, "the current eq. 7 compensates for");
    v.section("fail_safe", fail_safe, "stale-path handling");
    v.section("heading", heading, "heading controller");
    v.section("speed", speed, "speed controller");
  }
};

class AutopilotComponent : public runtime::Component {
 public:
  explicit AutopilotComponent(const AutopilotComponentParams& p);
  ~AutopilotComponent() override;
  runtime::Schedule schedule() const override { return {params_.rate_hz, false}; }
  void configure(runtime::Context& ctx) override;
  void activate(runtime::Context& ctx) override;
  void cycle(runtime::Context& ctx, double now_s) override;

 private:
  AutopilotComponentParams params_;
  control::Autopilot autopilot_;
  std::unique_ptr<dds::Reader<msg::PlannedPath>> paths_;
  std::unique_ptr<dds::Reader<msg::VehicleState>> states_;
  std::unique_ptr<dds::Reader<msg::MissionGoal>> goals_;
  std::unique_ptr<dds::Writer<msg::ActuatorCommand>> commands_;
  double path_source_stamp_s_ = 0.0;
};

}  // namespace taut::components
