#pragma once
// The scene of a mission built from its samples, as a stream of Foxglove messages: what
// `taut bridge` serves live and what `taut export --mcap` records beside the samples. Feed it
// the decoded samples in order; take() hands out the scene messages due at a time: each
// channel at most max_hz times a second (the track and the health table once a second), and
// only when what it shows changed (the map: a new map_version).

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "common/dds/types.hpp"
#include "common/recording/mcap_export.hpp"
#include "tools/bridge/scene.hpp"

namespace taut::bridge {

struct SceneChannel {
  std::uint32_t id;
  const char* topic;
  const char* schema_name;  // its JSON Schema: json_schema(schema_name)
};
// /scene/{obstacles, c_obstacles, known_area, sonar_fan, path, goal, vehicle, track,
// current}, /tf, /location, /health and /status; ids from 16, after the Taut topics'.
const std::vector<SceneChannel>& scene_channels();

class SceneStream {
 public:
  struct Message {
    std::uint32_t channel;
    std::string json;
  };
  // `datum`: the NED origin for /location (else the MissionGoal's, if it has one).
  SceneStream(std::optional<Datum> datum, double max_hz, std::size_t track_points);

  void on(const msg::VehicleState& s);
  void on(const msg::SonarImage& s);
  void on(const msg::ObstacleMap& m);
  void on(const msg::PlannedPath& p);
  void on(const msg::ActuatorCommand&) {}
  void on(const msg::MissionGoal& g);
  void on(const msg::Health& h);
  void on(const msg::Contact&) {}  // shown as its CDR channel; not drawn in the scene yet

  // Appends the messages due at `now_s` (any clock in seconds: wall time live, reception time
  // in a recording), stamped `stamp_ns`.
  void take(double now_s, std::uint64_t stamp_ns, std::vector<Message>& out);
  // Everything still pending, whatever the rate (the end of a recording).
  void flush(std::uint64_t stamp_ns, std::vector<Message>& out);

 private:
  enum Layer : std::uint32_t {
    kObstacles = 16,
    kCObstacles,
    kKnownArea,
    kSonarFan,
    kPath,
    kGoal,
    kVehicle,
    kTrack,
    kCurrent,
    kTf,
    kLocation,
    kHealth,
    kStatus,
    kEnd
  };
  void mark(std::initializer_list<Layer> layers);
  std::optional<Datum> datum() const;
  std::string build(Layer l, std::uint64_t ns) const;

  std::optional<Datum> datum_;
  double min_gap_s_;
  std::size_t track_points_;
  std::optional<msg::VehicleState> vehicle_;
  std::optional<msg::SonarImage> sonar_;
  std::optional<msg::ObstacleMap> map_;
  std::optional<msg::PlannedPath> path_;
  std::optional<msg::MissionGoal> goal_;
  std::map<std::string, msg::Health> health_;
  std::vector<msg::Vec2> track_;
  double newest_stamp_s_ = 0;
  // (clock at take(), newest sim stamp) once a second, the last few: the warp.
  std::vector<std::pair<double, double>> clock_pairs_;
  bool dirty_[kEnd] = {};
  double last_s_[kEnd] = {};
  bool sent_[kEnd] = {};
  bool flushing_ = false;
};

// The scene as derived channels of an MCAP export (taut export --mcap): each record decoded
// by its type and fed to a SceneStream on the recording's reception clock, `max_hz` as live.
// A payload that does not decode adds nothing.
recording::McapDerived mcap_scene(std::optional<Datum> datum, double max_hz = 10);

}  // namespace taut::bridge
