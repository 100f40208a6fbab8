#pragma once
// Every Taut topic in one place: DDS topic name, registered type name, the QoS profile that
// deploy/qos/taut_qos.xml defines for it, and its nominal rate in sim time. Plain constants,
// no DDS, so tools and tests can use them.

#include <array>
#include <string>
#include <string_view>

namespace taut::dds {

struct TopicSpec {
  std::string_view name;         // DDS topic name
  std::string_view type_name;    // registered type name (fastddsgen: module::Struct)
  std::string_view qos_profile;  // data_writer / data_reader profile name in the XML file
  double nominal_rate_hz;        // sim-time publishing rate; 0 = event-driven, no deadline
};

namespace topics {
inline constexpr TopicSpec kVehicleState{"taut/vehicle_state", "taut::msg::VehicleState",
                                         "taut.vehicle_state", 20.0};
inline constexpr TopicSpec kSonarImage{"taut/sonar_image", "taut::msg::SonarImage",
                                       "taut.sonar_image", 15.0};
inline constexpr TopicSpec kObstacleMap{"taut/obstacle_map", "taut::msg::ObstacleMap",
                                        "taut.obstacle_map", 15.0};
inline constexpr TopicSpec kPlannedPath{"taut/planned_path", "taut::msg::PlannedPath",
                                        "taut.planned_path", 15.0};
inline constexpr TopicSpec kActuatorCommand{"taut/actuator_command", "taut::msg::ActuatorCommand",
                                            "taut.actuator_command", 20.0};
inline constexpr TopicSpec kMissionGoal{"taut/mission_goal", "taut::msg::MissionGoal",
                                        "taut.mission_goal", 0.0};
inline constexpr TopicSpec kHealth{"taut/health", "taut::msg::Health", "taut.health", 1.0};
inline constexpr TopicSpec kContacts{"taut/contacts", "taut::msg::Contact", "taut.contacts", 0.0};

// In this order for good: a topic's place here is its channel id in `taut bridge`.
inline constexpr std::array kAll{kVehicleState,    kSonarImage,  kObstacleMap, kPlannedPath,
                                 kActuatorCommand, kMissionGoal, kHealth,      kContacts};
}  // namespace topics

// Names on the wire: Taut's own, or ROS 2's (the "rt/" prefix of ROS 2 topics, and the
// "dds_" module and trailing "_" of its type names, as fastddsgen -typeros2 writes them), so
// ROS 2 tools and nodes find Taut's topics: taut/vehicle_state carrying taut::msg::VehicleState
// is rt/taut/vehicle_state carrying taut::msg::dds_::VehicleState_.
enum class WireNames { kTaut, kRos2 };

inline std::string wire_topic_name(std::string_view name, WireNames n) {
  return n == WireNames::kRos2 ? "rt/" + std::string(name) : std::string(name);
}
inline std::string wire_type_name(std::string_view type, WireNames n) {
  if (n != WireNames::kRos2) return std::string(type);
  const auto at = type.rfind("::");
  if (at == std::string_view::npos) return "dds_::" + std::string(type) + "_";
  return std::string(type.substr(0, at)) + "::dds_::" + std::string(type.substr(at + 2)) + "_";
}

// The spec of a topic by DDS name, or nullptr.
constexpr const TopicSpec* find_topic(std::string_view name) {
  for (const auto& t : topics::kAll) {
    if (t.name == name) return &t;
  }
  return nullptr;
}

}  // namespace taut::dds
