#pragma once
// taut-planner: at 15 Hz, plans from the vehicle's navigation pose (q_init = q(t), Remark 2)
// to the MissionGoal through the newest ObstacleMap's C-obstacles and known area, with the
// mission's current, and publishes PlannedPath (psi_d, u_d, cost, status, planning time,
// graph size). A cycle over its compute budget is counted in Health, never silently.

#include <memory>
#include <optional>

#include "common/dds/reader.hpp"
#include "common/dds/writer.hpp"
#include "common/planning/planner.hpp"
#include "common/runtime/component.hpp"

namespace taut::components {

struct PlannerComponentParams {
  double rate_hz = 15.0;
  double budget_s = 0.0667;
  double turn_rate_max_deg_s = 5.0;
  double tie_tolerance = 1e-3;
  double hysteresis = 0.05;
  double escape_margin_m = 0.5;
  double wall_trigger_m = 150.0;
  double wall_progress_m = 10.0;

  template <class V> void describe(V& v) {
    v.number("rate_hz", rate_hz, 1.0, 100.0, "replanning rate, sim time [Hz]");
    v.number("budget_s", budget_s, 0.001, 10.0,
             "compute budget of one cycle [s, wall]; cycles over it are counted in Health");
    v.number("turn_rate_max_deg_s", turn_rate_max_deg_s, 0.1, 90.0,
             "the autopilot's turn-rate limit r_max, for R_min = u / r_max (Remark 1: d_c > 2 R_min)");
    v.number("tie_tolerance", tie_tolerance, 0.0, 0.5, "relative cost difference counted as a tie");
    v.number("hysteresis", hysteresis, 0.0, 1.0, "keep last cycle's side while within this of the best");
    v.number("escape_margin_m", escape_margin_m, 0.0, 10.0,
             "inside a C-obstacle: the escape leg ends this far outside [m]");
    v.number("wall_trigger_m", wall_trigger_m, 0.0, 1e5,
             "wall following: travelled this far without progress, search both sides with doubling "
             "leashes (0: never, the paper's plain method) [m]");
    v.number("wall_progress_m", wall_progress_m, 0.1, 1000.0,
             "getting this much closer to the goal counts as progress [m]");
  }
};

class PlannerComponent : public runtime::Component {
 public:
  explicit PlannerComponent(const PlannerComponentParams& p);
  ~PlannerComponent() override;
  runtime::Schedule schedule() const override { return {params_.rate_hz, false}; }
  void configure(runtime::Context& ctx) override;
  void activate(runtime::Context& ctx) override;
  void cycle(runtime::Context& ctx, double now_s) override;

 private:
  PlannerComponentParams params_;
  planning::Planner planner_;
  std::unique_ptr<dds::Reader<msg::ObstacleMap>> maps_;
  std::unique_ptr<dds::Reader<msg::VehicleState>> states_;
  std::unique_ptr<dds::Reader<msg::MissionGoal>> goals_;
  std::unique_ptr<dds::Writer<msg::PlannedPath>> paths_;
  std::optional<msg::MissionGoal> goal_;
  std::optional<msg::VehicleState> state_;
  std::optional<msg::ObstacleMap> map_;
  geometry::MultiPolygon cb_, known_;
  std::uint64_t over_budget_ = 0, no_path_ = 0;
  bool remark1_ok_ = true;
};

}  // namespace taut::components
