#pragma once
// The IDL types Taut exchanges, their generated type supports, and a dispatcher from a
// registered type name to the C++ type (for tools that pick a type at run time).

#include <string_view>
#include <type_traits>

#include "taut/msg/actuator_command.h"
#include "taut/msg/actuator_commandPubSubTypes.h"
#include "taut/msg/contact.h"
#include "taut/msg/contactPubSubTypes.h"
#include "taut/msg/health.h"
#include "taut/msg/healthPubSubTypes.h"
#include "taut/msg/mission_goal.h"
#include "taut/msg/mission_goalPubSubTypes.h"
#include "taut/msg/obstacle_map.h"
#include "taut/msg/obstacle_mapPubSubTypes.h"
#include "taut/msg/planned_path.h"
#include "taut/msg/planned_pathPubSubTypes.h"
#include "taut/msg/sonar_image.h"
#include "taut/msg/sonar_imagePubSubTypes.h"
#include "taut/msg/vehicle_state.h"
#include "taut/msg/vehicle_statePubSubTypes.h"

namespace taut::dds {

template <class T>
struct MsgTraits;

template <>
struct MsgTraits<msg::VehicleState> {
  using PubSub = msg::VehicleStatePubSubType;
  static constexpr std::string_view name = "taut::msg::VehicleState";
};
template <>
struct MsgTraits<msg::SonarImage> {
  using PubSub = msg::SonarImagePubSubType;
  static constexpr std::string_view name = "taut::msg::SonarImage";
};
template <>
struct MsgTraits<msg::ObstacleMap> {
  using PubSub = msg::ObstacleMapPubSubType;
  static constexpr std::string_view name = "taut::msg::ObstacleMap";
};
template <>
struct MsgTraits<msg::PlannedPath> {
  using PubSub = msg::PlannedPathPubSubType;
  static constexpr std::string_view name = "taut::msg::PlannedPath";
};
template <>
struct MsgTraits<msg::ActuatorCommand> {
  using PubSub = msg::ActuatorCommandPubSubType;
  static constexpr std::string_view name = "taut::msg::ActuatorCommand";
};
template <>
struct MsgTraits<msg::MissionGoal> {
  using PubSub = msg::MissionGoalPubSubType;
  static constexpr std::string_view name = "taut::msg::MissionGoal";
};
template <>
struct MsgTraits<msg::Health> {
  using PubSub = msg::HealthPubSubType;
  static constexpr std::string_view name = "taut::msg::Health";
};
template <>
struct MsgTraits<msg::Contact> {
  using PubSub = msg::ContactPubSubType;
  static constexpr std::string_view name = "taut::msg::Contact";
};

template <class T>
concept Message = requires {
  MsgTraits<T>::name;
};

// Calls f(std::type_identity<T>{}) for the type registered as `type_name`; false if unknown.
template <class F>
bool dispatch_type(std::string_view type_name, F&& f) {
  auto try_one = [&]<class T>(std::type_identity<T> tag) {
    if (MsgTraits<T>::name != type_name) return false;
    f(tag);
    return true;
  };
  return try_one(std::type_identity<msg::VehicleState>{}) ||
         try_one(std::type_identity<msg::SonarImage>{}) ||
         try_one(std::type_identity<msg::ObstacleMap>{}) ||
         try_one(std::type_identity<msg::PlannedPath>{}) ||
         try_one(std::type_identity<msg::ActuatorCommand>{}) ||
         try_one(std::type_identity<msg::MissionGoal>{}) ||
         try_one(std::type_identity<msg::Health>{}) || try_one(std::type_identity<msg::Contact>{});
}

// Calls f(std::type_identity<T>{}) for every message type.
template <class F>
void for_each_type(F&& f) {
  f(std::type_identity<msg::VehicleState>{});
  f(std::type_identity<msg::SonarImage>{});
  f(std::type_identity<msg::ObstacleMap>{});
  f(std::type_identity<msg::PlannedPath>{});
  f(std::type_identity<msg::ActuatorCommand>{});
  f(std::type_identity<msg::MissionGoal>{});
  f(std::type_identity<msg::Health>{});
  f(std::type_identity<msg::Contact>{});
}

}  // namespace taut::dds
