#pragma once
// Taut's samples as Foxglove scene messages (JSON in Foxglove's own schemas), for the bridge's
// scene channels, the live page and MCAP recordings.
//
// Frame "map" is east-north-up (x east, y north, z up) with the NED origin of the mission, so
// Foxglove's 3D panel shows a north-up chart from above; "vehicle" is the vehicle's body frame
// (FrameTransform map -> vehicle). Geodetic positions (LocationFix) come from a mission datum,
// the latitude and longitude of the NED origin, on a local tangent plane (flat earth: well
// under a metre of error within 10 km of the datum).

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "common/dds/types.hpp"

namespace taut::bridge {

struct Datum {
  double latitude_deg = 0, longitude_deg = 0;
};

// Latitude and longitude of the NED point (north_m, east_m) from `datum`.
void to_geodetic(const Datum& datum, double north_m, double east_m, double& lat_deg,
                 double& lon_deg);

// foxglove.SceneUpdate texts, each one entity per layer that replaces the previous one.
std::string obstacles_scene(const msg::ObstacleMap& m, std::uint64_t ns);
std::string c_obstacles_scene(const msg::ObstacleMap& m, std::uint64_t ns);
std::string known_area_scene(const msg::ObstacleMap& m, std::uint64_t ns);
std::string path_scene(const msg::PlannedPath& p, std::uint64_t ns);
std::string goal_scene(const msg::MissionGoal& g, std::uint64_t ns);
std::string vehicle_scene(const msg::VehicleState& s, std::uint64_t ns);
std::string current_scene(const msg::VehicleState& s, std::uint64_t ns);
std::string sonar_fan_scene(const msg::SonarImage& img, const msg::Pose2& pose, std::uint64_t ns);
// `track`: NED positions, oldest first.
std::string track_scene(const std::vector<msg::Vec2>& track, std::uint64_t ns);

// foxglove.FrameTransform map -> vehicle, and foxglove.LocationFix of the vehicle.
std::string vehicle_transform(const msg::VehicleState& s, std::uint64_t ns);
std::string location_fix(const msg::VehicleState& s, const Datum& datum, std::uint64_t ns);

// taut.HealthTable: one row per component (by host/name): state, mode, cycle p99, deadline
// misses (offered and requested, over its endpoints), errors, and the age of its Health.
std::string health_table(const std::map<std::string, msg::Health>& latest, double now_s,
                         std::uint64_t ns);

// taut.MissionStatus, the page's status strip: sim time and time since the goal, the warp
// (sim seconds per wall second, when known), speed over ground and through water, heading,
// the distance to the goal and the time to it (the newest path's travel time less the time
// since it was planned), the planner's status and reason, and the outcome the vehicle judged
// ("flying", "goal reached", "collision"; "no goal" before one). What is unknown is null.
std::string mission_status(const msg::VehicleState* vehicle, const msg::MissionGoal* goal,
                           const msg::PlannedPath* path, std::optional<double> warp,
                           std::uint64_t ns);

// The JSON Schema text of each scene schema name ("foxglove.SceneUpdate", ...).
std::string json_schema(const std::string& schema_name);

}  // namespace taut::bridge
