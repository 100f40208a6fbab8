#include "tools/bridge/scene.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "common/dds/reflect.hpp"
#include "common/util/json.hpp"

namespace taut::bridge {

namespace {

using util::JsonWriter;
constexpr double kPi = std::numbers::pi;

struct Color {
  double r, g, b, a;
};
// The palette of the live page and the Foxglove layout (deploy/foxglove).
constexpr Color kObstacle{1.0, 0.55, 0.0, 1.0};
constexpr Color kObstacleUnconfirmed{1.0, 0.55, 0.0, 0.45};
constexpr Color kCObstacle{0.9, 0.1, 0.1, 1.0};
constexpr Color kKnown{0.35, 0.6, 0.9, 0.8};
constexpr Color kPath{0.1, 0.75, 0.2, 1.0};
constexpr Color kGoal{0.85, 0.2, 0.85, 1.0};
constexpr Color kVehicle{0.1, 0.1, 0.1, 1.0};
constexpr Color kNav{0.45, 0.45, 0.45, 1.0};
constexpr Color kTrack{0.2, 0.2, 0.7, 1.0};
constexpr Color kCurrent{0.0, 0.6, 0.7, 1.0};
constexpr Color kSonar{0.95, 0.8, 0.1, 0.9};

struct Point {
  double x, y;  // ENU: east, north
};
Point enu(double north, double east) { return {east, north}; }
Point enu(const msg::Vec2& v) { return {v.y(), v.x()}; }
// ENU yaw (counterclockwise from east) of a NED heading (clockwise from north).
double enu_yaw(double psi) { return kPi / 2 - psi; }

struct Line {
  int type = 0;  // 0 LINE_STRIP, 1 LINE_LOOP, 2 LINE_LIST
  std::vector<Point> points;
  Color color{};
  double thickness = 2;  // [px] scale invariant
};
struct Arrow {
  Point at{};
  double yaw = 0, length = 1;
  Color color{};
};
struct Sphere {
  Point at{};
  double diameter = 1;
  Color color{};
};
struct Text {
  Point at{};
  std::string text;
  Color color{};
};
struct Entity {
  std::string id;
  std::vector<Line> lines;
  std::vector<Arrow> arrows;
  std::vector<Sphere> spheres;
  std::vector<Text> texts;
};

void time(JsonWriter& w, std::string_view key, std::uint64_t ns) {
  w.key(key);
  w.begin_object();
  w.field("sec", static_cast<std::uint64_t>(ns / 1000000000ull));
  w.field("nsec", static_cast<std::uint64_t>(ns % 1000000000ull));
  w.end_object();
}
void color(JsonWriter& w, const Color& c) {
  w.key("color");
  w.begin_object();
  w.field("r", c.r);
  w.field("g", c.g);
  w.field("b", c.b);
  w.field("a", c.a);
  w.end_object();
}
void vec3(JsonWriter& w, std::string_view key, double x, double y, double z) {
  w.key(key);
  w.begin_object();
  w.field("x", x);
  w.field("y", y);
  w.field("z", z);
  w.end_object();
}
void quat(JsonWriter& w, std::string_view key, double yaw) {
  w.key(key);
  w.begin_object();
  w.field("x", 0.0);
  w.field("y", 0.0);
  w.field("z", std::sin(yaw / 2));
  w.field("w", std::cos(yaw / 2));
  w.end_object();
}
void pose(JsonWriter& w, Point at, double yaw) {
  w.key("pose");
  w.begin_object();
  vec3(w, "position", at.x, at.y, 0.0);
  quat(w, "orientation", yaw);
  w.end_object();
}
void empty_array(JsonWriter& w, std::string_view key) {
  w.key(key);
  w.begin_array();
  w.end_array();
}

void arrow(JsonWriter& w, const Arrow& a) {
  w.begin_object();
  pose(w, a.at, a.yaw);
  w.field("shaft_length", a.length * 0.75);
  w.field("shaft_diameter", a.length * 0.06);
  w.field("head_length", a.length * 0.25);
  w.field("head_diameter", a.length * 0.16);
  color(w, a.color);
  w.end_object();
}

void sphere(JsonWriter& w, const Sphere& s) {
  w.begin_object();
  pose(w, s.at, 0.0);
  vec3(w, "size", s.diameter, s.diameter, 0.2);
  color(w, s.color);
  w.end_object();
}

void line(JsonWriter& w, const Line& l) {
  w.begin_object();
  w.field("type", static_cast<std::int64_t>(l.type));
  pose(w, {0, 0}, 0.0);
  w.field("thickness", l.thickness);
  w.field("scale_invariant", true);
  w.key("points");
  w.begin_array();
  for (const Point& p : l.points) {
    w.begin_object();
    w.field("x", p.x);
    w.field("y", p.y);
    w.field("z", 0.0);
    w.end_object();
  }
  w.end_array();
  color(w, l.color);
  empty_array(w, "colors");
  empty_array(w, "indices");
  w.end_object();
}

void text(JsonWriter& w, const Text& t) {
  w.begin_object();
  pose(w, t.at, 0.0);
  w.field("billboard", true);
  w.field("font_size", 14.0);
  w.field("scale_invariant", true);
  color(w, t.color);
  w.field("text", t.text);
  w.end_object();
}

// `key`: an array of `items`, each written by `one`.
template <class T, class F>
void array_of(JsonWriter& w, const char* key, const std::vector<T>& items, F one) {
  w.key(key);
  w.begin_array();
  for (const T& item : items) one(w, item);
  w.end_array();
}

std::string scene(const std::vector<Entity>& entities, std::uint64_t ns) {
  JsonWriter w;
  w.begin_object();
  empty_array(w, "deletions");
  w.key("entities");
  w.begin_array();
  for (const Entity& e : entities) {
    w.begin_object();
    time(w, "timestamp", ns);
    w.field("frame_id", "map");
    w.field("id", e.id);
    time(w, "lifetime", 0);
    w.field("frame_locked", false);
    empty_array(w, "metadata");
    array_of(w, "arrows", e.arrows, arrow);
    empty_array(w, "cubes");
    array_of(w, "spheres", e.spheres, sphere);
    empty_array(w, "cylinders");
    array_of(w, "lines", e.lines, line);
    empty_array(w, "triangles");
    array_of(w, "texts", e.texts, text);
    empty_array(w, "models");
    w.end_object();
  }
  w.end_array();
  w.end_object();
  return w.str();
}

Line ring(const msg::Ring& r, Color c, double thickness = 2) {
  Line l;
  l.type = 1;
  l.color = c;
  l.thickness = thickness;
  l.points.reserve(r.points().size());
  for (const auto& p : r.points()) l.points.push_back(enu(p));
  return l;
}
void polygon(std::vector<Line>& out, const msg::Polygon& p, Color c, double thickness = 2) {
  out.push_back(ring(p.outer(), c, thickness));
  for (const auto& h : p.holes()) out.push_back(ring(h, c, thickness));
}

// The outline of a vehicle pose: a 3 m hull pointing along its heading.
Line hull(const msg::Pose2& p, Color c) {
  const double cs = std::cos(p.psi_rad()), sn = std::sin(p.psi_rad());
  auto at = [&](double fwd, double stbd) {
    return enu(p.x_m() + fwd * cs - stbd * sn, p.y_m() + fwd * sn + stbd * cs);
  };
  Line l;
  l.type = 1;
  l.color = c;
  l.thickness = 3;
  l.points = {at(1.6, 0), at(-1.2, 0.6), at(-0.8, 0), at(-1.2, -0.6)};
  return l;
}

}  // namespace

void to_geodetic(const Datum& d, double north_m, double east_m, double& lat_deg, double& lon_deg) {
  // WGS 84 radii of curvature at the datum's latitude (meridian and prime vertical).
  constexpr double a = 6378137.0, e2 = 6.69437999014e-3;
  const double phi = d.latitude_deg * kPi / 180;
  const double s = std::sin(phi);
  const double w = std::sqrt(1 - e2 * s * s);
  const double m = a * (1 - e2) / (w * w * w), n = a / w;
  lat_deg = d.latitude_deg + north_m / m * 180 / kPi;
  lon_deg = d.longitude_deg + east_m / (n * std::cos(phi)) * 180 / kPi;
}

std::string obstacles_scene(const msg::ObstacleMap& m, std::uint64_t ns) {
  Entity e{"obstacles", {}, {}, {}, {}};
  for (const auto& o : m.obstacles()) {
    polygon(e.lines, o.shape(), o.confirmed() ? kObstacle : kObstacleUnconfirmed);
  }
  return scene({e}, ns);
}

std::string c_obstacles_scene(const msg::ObstacleMap& m, std::uint64_t ns) {
  Entity e{"c_obstacles", {}, {}, {}, {}};
  for (const auto& c : m.c_obstacles()) polygon(e.lines, c.shape(), kCObstacle);
  return scene({e}, ns);
}

std::string known_area_scene(const msg::ObstacleMap& m, std::uint64_t ns) {
  Entity e{"known_area", {}, {}, {}, {}};
  for (const auto& p : m.known_area()) polygon(e.lines, p, kKnown, 1);
  return scene({e}, ns);
}

std::string path_scene(const msg::PlannedPath& p, std::uint64_t ns) {
  Entity e{"path", {}, {}, {}, {}};
  Line l;
  l.color = kPath;
  l.thickness = 3;
  for (const auto& s : p.segments()) {
    if (l.points.empty()) l.points.push_back(enu(s.start_m()));
    if (s.kind() == msg::SEGMENT_ARC && s.radius_m() > 0) {
      const double cx = s.center_m().x(), cy = s.center_m().y();
      const double t0 = std::atan2(s.start_m().y() - cy, s.start_m().x() - cx);
      // Clockwise on a north-up map is the heading angle increasing.
      const double sweep = (s.clockwise() ? 1 : -1) * s.length_m() / s.radius_m();
      const int n = std::clamp(static_cast<int>(std::ceil(std::abs(sweep) / (kPi / 36))), 1, 720);
      for (int i = 1; i < n; ++i) {
        const double t = t0 + sweep * i / n;
        l.points.push_back(enu(cx + s.radius_m() * std::cos(t), cy + s.radius_m() * std::sin(t)));
      }
    }
    l.points.push_back(enu(s.end_m()));
  }
  if (!l.points.empty()) e.lines.push_back(std::move(l));
  return scene({e}, ns);
}

std::string goal_scene(const msg::MissionGoal& g, std::uint64_t ns) {
  Entity e{"goal", {}, {}, {}, {}};
  const Point at = enu(g.goal_m());
  e.spheres.push_back({at, std::max(1.0, 2 * g.goal_tolerance_m()), kGoal});
  e.texts.push_back({at, g.mission_id(), kGoal});
  return scene({e}, ns);
}

std::string vehicle_scene(const msg::VehicleState& s, std::uint64_t ns) {
  Entity e{"vehicle", {}, {}, {}, {}};
  e.lines.push_back(hull(s.truth(), kVehicle));
  if (s.nav_error_m() > 0.1) e.lines.push_back(hull(s.nav(), kNav));  // where it believes it is
  return scene({e}, ns);
}

std::string current_scene(const msg::VehicleState& s, std::uint64_t ns) {
  Entity e{"current", {}, {}, {}, {}};
  const double cx = s.current_mps().x(), cy = s.current_mps().y();
  const double speed = std::hypot(cx, cy);
  if (speed > 1e-3) {
    // 20 m of arrow per m/s, from the vehicle.
    e.arrows.push_back(
        {enu(s.nav().x_m(), s.nav().y_m()), std::atan2(cx, cy), 20 * speed, kCurrent});
    char text[48];
    std::snprintf(text, sizeof text, "current %.2f m/s", speed);
    e.texts.push_back({enu(s.nav().x_m() + 20 * cx, s.nav().y_m() + 20 * cy), text, kCurrent});
  }
  return scene({e}, ns);
}

std::string sonar_fan_scene(const msg::SonarImage& img, const msg::Pose2& pose, std::uint64_t ns) {
  Entity e{"sonar_fan", {}, {}, {}, {}};
  Line l;
  l.type = 1;
  l.color = kSonar;
  l.thickness = 1;
  const double half = img.fov_horizontal_rad() / 2;
  auto at = [&](double r, double bearing) {
    const double psi = pose.psi_rad() + bearing;
    return enu(pose.x_m() + r * std::cos(psi), pose.y_m() + r * std::sin(psi));
  };
  constexpr int kSteps = 24;
  for (int i = 0; i <= kSteps; ++i)
    l.points.push_back(at(img.range_max_m(), -half + 2 * half * i / kSteps));
  for (int i = kSteps; i >= 0; --i)
    l.points.push_back(at(img.range_min_m(), -half + 2 * half * i / kSteps));
  e.lines.push_back(std::move(l));
  return scene({e}, ns);
}

std::string track_scene(const std::vector<msg::Vec2>& track, std::uint64_t ns) {
  Entity e{"track", {}, {}, {}, {}};
  Line l;
  l.color = kTrack;
  l.thickness = 1.5;
  l.points.reserve(track.size());
  for (const auto& p : track) l.points.push_back(enu(p));
  if (l.points.size() >= 2) e.lines.push_back(std::move(l));
  return scene({e}, ns);
}

std::string vehicle_transform(const msg::VehicleState& s, std::uint64_t ns) {
  JsonWriter w;
  w.begin_object();
  time(w, "timestamp", ns);
  w.field("parent_frame_id", "map");
  w.field("child_frame_id", "vehicle");
  const Point p = enu(s.truth().x_m(), s.truth().y_m());
  vec3(w, "translation", p.x, p.y, -s.depth_m());
  quat(w, "rotation", enu_yaw(s.truth().psi_rad()));
  w.end_object();
  return w.str();
}

std::string location_fix(const msg::VehicleState& s, const Datum& datum, std::uint64_t ns) {
  double lat = 0, lon = 0;
  to_geodetic(datum, s.nav().x_m(), s.nav().y_m(), lat, lon);
  JsonWriter w;
  w.begin_object();
  time(w, "timestamp", ns);
  w.field("frame_id", "vehicle");
  w.field("latitude", lat);
  w.field("longitude", lon);
  w.field("altitude", -s.depth_m());
  w.key("position_covariance");
  w.begin_array();
  for (int i = 0; i < 9; ++i) w.value(0.0);
  w.end_array();
  w.key("position_covariance_type");
  w.value(static_cast<std::int64_t>(0));  // UNKNOWN
  w.end_object();
  return w.str();
}

std::string health_table(const std::map<std::string, msg::Health>& latest, double now_s,
                         std::uint64_t ns) {
  JsonWriter w;
  w.begin_object();
  time(w, "timestamp", ns);
  w.key("components");
  w.begin_array();
  for (const auto& [key, h] : latest) {
    std::uint64_t misses = 0;
    for (const auto& t : h.topics()) misses += t.deadline_misses();
    w.begin_object();
    w.field("component", h.component_name());
    w.field("host", h.host());
    w.field("pid", static_cast<std::uint64_t>(h.pid()));
    w.field("state", msg::enum_name(h.state()));
    w.field("mode", h.mode());
    w.field("cycles", static_cast<std::uint64_t>(h.cycles()));
    w.field("cycle_p99_ms", 1e3 * h.cycle_p99_s());
    w.field("deadline_misses", misses);
    w.field("errors", static_cast<std::uint64_t>(h.errors()));
    w.field("last_error", h.last_error());
    w.field("age_s", std::max(0.0, now_s - h.header().stamp_s()));
    w.end_object();
  }
  w.end_array();
  w.end_object();
  return w.str();
}

std::string mission_status(const msg::VehicleState* vehicle, const msg::MissionGoal* goal,
                           const msg::PlannedPath* path, std::optional<double> warp,
                           std::uint64_t ns) {
  constexpr double kNone = std::numeric_limits<double>::quiet_NaN();  // written as null
  const bool has_goal = goal && vehicle && vehicle->goal_stamp_s() >= 0;
  const double now = vehicle ? vehicle->header().stamp_s() : kNone;
  std::string outcome = "no goal";
  double outcome_s = kNone;
  if (has_goal) {
    outcome = "flying";
    if (vehicle->collided_s() >= 0) {
      outcome = "collision";
      outcome_s = vehicle->collided_s() - vehicle->goal_stamp_s();
    } else if (vehicle->goal_reached_s() >= 0) {
      outcome = "goal reached";
      outcome_s = vehicle->goal_reached_s() - vehicle->goal_stamp_s();
    }
  }
  JsonWriter w;
  w.begin_object();
  time(w, "timestamp", ns);
  w.field("sim_s", now);
  w.field("mission_s", has_goal ? now - vehicle->goal_stamp_s() : kNone);
  w.field("warp", warp.value_or(kNone));
  w.field("sog_mps", vehicle ? std::hypot(vehicle->ground_velocity_mps().x(),
                                          vehicle->ground_velocity_mps().y())
                             : kNone);
  w.field("stw_mps", vehicle ? std::hypot(vehicle->u_mps(), vehicle->v_mps()) : kNone);
  double heading = vehicle ? vehicle->nav().psi_rad() * 180.0 / std::numbers::pi : kNone;
  if (heading < 0) heading += 360.0;
  w.field("heading_deg", heading);
  w.field("goal_distance_m", goal && vehicle ? std::hypot(goal->goal_m().x() - vehicle->nav().x_m(),
                                                          goal->goal_m().y() - vehicle->nav().y_m())
                                             : kNone);
  const bool has_path = path && vehicle && path->status() != msg::PathStatus::PATH_NO_PATH &&
                        path->status() != msg::PathStatus::PATH_NO_GOAL &&
                        !path->segments().empty();
  w.field("eta_s",
          has_path ? std::max(0.0, path->cost_s() - (now - path->header().stamp_s())) : kNone);
  w.field("planner_status", path ? std::string(msg::enum_name(path->status())) : std::string());
  w.field("planner_reason", path ? path->reason() : std::string());
  w.field("outcome", outcome);
  w.field("outcome_s", outcome_s);
  w.field("min_clearance_m",
          vehicle && vehicle->min_clearance_m() >= 0 ? vehicle->min_clearance_m() : kNone);
  w.end_object();
  return w.str();
}

std::string json_schema(const std::string& name) {
  const auto object = [](std::string_view title, std::string_view properties) {
    return std::string(R"({"$schema":"https://json-schema.org/draft/2020-12/schema","title":")") +
           std::string(title) + R"(","type":"object","properties":{)" + std::string(properties) +
           "}}";
  };
  constexpr std::string_view time =
      R"({"type":"object","properties":{"sec":{"type":"integer"},"nsec":{"type":"integer"}}})";
  constexpr std::string_view vec3 =
      R"({"type":"object","properties":{"x":{"type":"number"},"y":{"type":"number"},"z":{"type":"number"}}})";
  if (name == "foxglove.SceneUpdate") {
    return object(name, R"("deletions":{"type":"array","items":{"type":"object"}},)"
                        R"("entities":{"type":"array","items":{"type":"object","properties":{)"
                        R"("timestamp":)" +
                            std::string(time) +
                            R"(,"frame_id":{"type":"string"},"id":{"type":"string"},)"
                            R"("lifetime":)" +
                            std::string(time) +
                            R"(,"frame_locked":{"type":"boolean"},"metadata":{"type":"array"},)"
                            R"("arrows":{"type":"array"},"cubes":{"type":"array"},)"
                            R"("spheres":{"type":"array"},"cylinders":{"type":"array"},)"
                            R"("lines":{"type":"array"},"triangles":{"type":"array"},)"
                            R"("texts":{"type":"array"},"models":{"type":"array"}}}})");
  }
  if (name == "foxglove.FrameTransform") {
    return object(
        name,
        R"("timestamp":)" + std::string(time) +
            R"(,"parent_frame_id":{"type":"string"},"child_frame_id":{"type":"string"},)"
            R"("translation":)" +
            std::string(vec3) +
            R"(,"rotation":{"type":"object","properties":{"x":{"type":"number"},"y":{"type":"number"},"z":{"type":"number"},"w":{"type":"number"}}})");
  }
  if (name == "foxglove.LocationFix") {
    return object(name, R"("timestamp":)" + std::string(time) +
                            R"(,"frame_id":{"type":"string"},"latitude":{"type":"number"},)"
                            R"("longitude":{"type":"number"},"altitude":{"type":"number"},)"
                            R"("position_covariance":{"type":"array","items":{"type":"number"}},)"
                            R"("position_covariance_type":{"type":"integer"})");
  }
  if (name == "taut.HealthTable") {
    return object(name,
                  R"("timestamp":)" + std::string(time) +
                      R"(,"components":{"type":"array","items":{"type":"object","properties":{)"
                      R"("component":{"type":"string"},"host":{"type":"string"},)"
                      R"("pid":{"type":"integer"},"state":{"type":"string"},)"
                      R"("mode":{"type":"string"},"cycles":{"type":"integer"},)"
                      R"("cycle_p99_ms":{"type":"number"},"deadline_misses":{"type":"integer"},)"
                      R"("errors":{"type":"integer"},"last_error":{"type":"string"},)"
                      R"("age_s":{"type":"number"}}}})");
  }
  if (name == "taut.MissionStatus") {
    constexpr std::string_view number = R"({"type":["number","null"]})";
    std::string props = R"("timestamp":)" + std::string(time);
    for (const char* k : {"sim_s", "mission_s", "warp", "sog_mps", "stw_mps", "heading_deg",
                          "goal_distance_m", "eta_s", "outcome_s", "min_clearance_m"})
      props += ",\"" + std::string(k) + "\":" + std::string(number);
    for (const char* k : {"planner_status", "planner_reason", "outcome"})
      props += ",\"" + std::string(k) + "\":{\"type\":\"string\"}";
    return object(name, props);
  }
  throw std::invalid_argument("no JSON schema for '" + name + "'");
}

}  // namespace taut::bridge
