#pragma once
// taut-modeller: each SonarImage, with the navigation pose interpolated at its ping stamp,
// goes to mapping::Modeller; the resulting ObstacleMap is published with the ping's stamp
// as its source. Known-a-priori obstacles come from a scenario file; d_c from the
// MissionGoal when one arrives (else from the config).

#include <memory>
#include <string>

#include "common/dds/reader.hpp"
#include "common/dds/writer.hpp"
#include "common/mapping/modeller.hpp"
#include "common/runtime/component.hpp"

namespace taut::components {

struct ModellerComponentParams {
  std::string known_obstacles_scenario = "";
  double max_pose_gap_s = 0.25;
  mapping::ModellerParams modeller;

  template <class V> void describe(V& v) {
    v.text("known_obstacles_scenario", known_obstacles_scenario,
           "scenario whose obstacles flagged known are on the prior map (empty: none)");
    v.number("max_pose_gap_s", max_pose_gap_s, 0.01, 5.0,
             "a ping further than this from any navigation fix is skipped [s]");
    v.section("modeller", modeller, "detection, evidence, polygons, C-obstacles, known area");
  }
};

class ModellerComponent : public runtime::Component {
 public:
  explicit ModellerComponent(const ModellerComponentParams& p);
  ~ModellerComponent() override;
  runtime::Schedule schedule() const override { return {0.0, true}; }
  void configure(runtime::Context& ctx) override;
  void activate(runtime::Context& ctx) override;
  void cycle(runtime::Context& ctx, double now_s) override;

 private:
  ModellerComponentParams params_;
  mapping::Modeller modeller_;
  mapping::PoseHistory poses_;
  std::unique_ptr<dds::Reader<msg::SonarImage>> images_;
  std::unique_ptr<dds::Reader<msg::VehicleState>> states_;
  std::unique_ptr<dds::Reader<msg::MissionGoal>> goals_;
  std::unique_ptr<dds::Writer<msg::ObstacleMap>> maps_;
  std::uint64_t frames_ = 0, no_pose_ = 0, overwritten_ = 0, last_seq_ = 0;
};

}  // namespace taut::components
