#pragma once
// taut bridge: a DDS reader of every Taut topic (and nothing more: it creates no writer) that
// serves the mission to Foxglove and to the live page over the Foxglove WebSocket protocol.
//
// Channels (bridge_channels()): every Taut topic under its DDS name, encoding "cdr" with the
// bytes as received and the type's IDL as its "omgidl" schema; the scene in Foxglove's schemas
// as JSON (scene.hpp): /scene/{obstacles, c_obstacles, known_area, sonar_fan, path, goal,
// vehicle, track, current}, /tf, /location (with a datum) and /health (taut.HealthTable).
// Taut topics are forwarded sample by sample; the scene is a SceneStream (scene_stream.hpp)
// on the bridge's clock.

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/dds/participant.hpp"
#include "common/foxglove/server.hpp"
#include "tools/bridge/scene.hpp"

namespace taut::bridge {

struct BridgeOptions {
  foxglove::ServerOptions server;
  std::optional<Datum> datum;        // the NED origin's position (else the MissionGoal's, if any)
  double scene_hz = 10;              // [Hz, wall] the highest rate of a scene channel
  std::size_t track_points = 20000;  // the track is thinned to half beyond this
};

struct BridgeStats {
  foxglove::ServerStats server;
  std::uint64_t samples = 0;         // samples taken from the domain
  std::uint64_t refused = 0;         // of them, refused (malformed or invalid): not forwarded
  std::uint64_t scene_messages = 0;  // scene messages built and published
};

// Every channel the bridge advertises, with its id.
std::vector<foxglove::Channel> bridge_channels();

class Bridge {
 public:
  // Creates the readers and starts the server (which throws when it cannot listen).
  // `on_data` is called from a DDS thread when a sample arrives (to wake the caller).
  Bridge(dds::Participant& p, BridgeOptions o, std::function<void()> on_data);
  ~Bridge();
  Bridge(const Bridge&) = delete;
  Bridge& operator=(const Bridge&) = delete;

  // Takes every waiting sample, forwards it, and publishes the scene channels that are due.
  void poll();
  // The last of everything to each client (the scene flushed), then every client closed with
  // "the bridge stopped" (within a second).
  void finish();
  std::uint16_t port() const;
  BridgeStats stats() const;

  struct State;

 private:
  std::unique_ptr<State> s_;
};

}  // namespace taut::bridge
