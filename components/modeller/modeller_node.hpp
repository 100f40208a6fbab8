#pragma once
// The obstacle modeller's logic without DDS: each SonarImage, with the navigation pose
// interpolated at its ping stamp, goes to mapping::Modeller, giving the ObstacleMap to
// publish (its source stamp is the ping's). d_c comes from the MissionGoal when one arrives.
// taut-modeller wraps it with DDS; `taut sim` calls it directly.

#include <optional>
#include <string>
#include <vector>

#include "common/mapping/modeller.hpp"
#include "common/status/status.hpp"
#include "components/common/contacts.hpp"
#include "components/common/provenance.hpp"
#include "taut/msg/mission_goal.h"
#include "taut/msg/obstacle_map.h"
#include "taut/msg/sonar_image.h"
#include "taut/msg/vehicle_state.h"

namespace taut::components {

// A contact's echoes: those within its predicted outline grown by this (and by 2 sigma of the
// prediction) [m]: the sonar's range and bearing error and the evidence grid's cells.
inline constexpr double kContactMaskMargin_m = 3.0;

struct ModellerComponentParams {
  std::string known_obstacles_scenario = "";
  double max_pose_gap_s = 0.25;
  mapping::ModellerParams modeller;

  template <class V>
  void describe(V& v) {
    v.file("known_obstacles_scenario", known_obstacles_scenario,
           "scenario whose obstacles flagged known are on the prior map (empty: none)");
    v.number("max_pose_gap_s", max_pose_gap_s, 0.01, 5.0,
             "a ping further than this from any navigation fix is skipped [s]");
    v.section("modeller", modeller, "detection, evidence, polygons, C-obstacles, known area");
  }
};

// The modeller's modes (Health).
enum class ModellerMode { kWaitingForSonar, kNoPose, kModelling };
constexpr const char* mode_name(ModellerMode m) {
  switch (m) {
    case ModellerMode::kWaitingForSonar:
      return "WAITING_FOR_SONAR";
    case ModellerMode::kNoPose:
      return "NO_POSE";
    case ModellerMode::kModelling:
      return "MODELLING";
  }
  return "?";
}

class ModellerNode {
 public:
  // What a cycle takes: the newest goal, and every state and frame that came since the last
  // cycle, oldest first.
  struct Inputs {
    std::optional<msg::MissionGoal> goal;
    std::vector<msg::VehicleState> states;
    std::vector<msg::SonarImage> images;
    std::vector<msg::Contact> contacts;  // every report since the last cycle
  };

  // `known`: obstacles on the prior map.
  ModellerNode(const ModellerComponentParams& p, std::vector<geometry::Polygon> known);
  void start(runtime::Status& st);
  // One cycle, the same in taut-modeller and in `taut sim` (docs/architecture.md): the goal,
  // then the states, then each frame in turn; a map per frame with a pose goes to `emit`
  // (derived from that ping), with the hop from the frame's stamp to the map's recorded.
  // Returns whether a frame came.
  bool cycle(runtime::Status& st, const Inputs& in, const Emit<msg::ObstacleMap>& emit);

  // The parts of a cycle, for tests.
  void on_goal(const msg::MissionGoal& g);
  void on_state(const msg::VehicleState& s);
  // Maps one frame; false (nothing to publish) when no pose is known at its ping.
  bool on_image(runtime::Status& st, const msg::SonarImage& img, msg::ObstacleMap& out);

 private:
  ModellerComponentParams params_;
  mapping::Modeller modeller_;
  mapping::PoseHistory poses_;
  ContactBook contacts_;  // their echoes are masked at each frame
  std::uint64_t frames_ = 0, no_pose_ = 0, overwritten_ = 0, last_seq_ = 0, contacts_rejected_ = 0,
                masked_echoes_ = 0;
  bool tracks_noted_ = false;  // the "tracks" note was set once: it is kept up to date
  // Where each contact is at t, grown by 2 sigma of its prediction and kContactMaskMargin_m.
  std::vector<geometry::Polygon> contact_masks(double t) const;
};

}  // namespace taut::components
