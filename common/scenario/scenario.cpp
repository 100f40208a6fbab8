#include "common/scenario/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <set>

#include <yaml-cpp/yaml.h>

#include "common/config/config.hpp"

namespace taut::scenario {
namespace {

constexpr double kMinArea = 1e-6;

// Checks an obstacle's motion keys into `out`; false (with the problems added) if they are
// not a motion.
template <class At>
bool motion_of(const ObstacleParams& o, const std::string& key, const At& at, Motion& out,
               std::vector<std::string>& problems) {
  const auto& m = o.motion;
  const std::string mkey = key + ".motion";
  const std::size_t before = problems.size();
  char b[200];
  if (!o.has_motion) return true;
  if (m.velocity_mps.empty() == m.track.empty()) {
    problems.push_back(at(mkey) + "obstacle '" + o.name +
                       "': give velocity_mps or track (exactly one)");
    return false;
  }
  if (!m.velocity_mps.empty()) {
    if (m.velocity_mps.size() != 2) {
      problems.push_back(at(mkey + ".velocity_mps") + "expected [north, east] in m/s, got " +
                         std::to_string(m.velocity_mps.size()) + " number(s)");
      return false;
    }
    const double speed = std::hypot(m.velocity_mps[0], m.velocity_mps[1]);
    if (speed > kMaxObstacleSpeed_mps) {
      std::snprintf(b, sizeof b, "obstacle '%s' moves at %g m/s, above the %g m/s an obstacle may",
                    o.name.c_str(), speed, kMaxObstacleSpeed_mps);
      problems.push_back(at(mkey + ".velocity_mps") + b);
      return false;
    }
    out.velocity_mps = {m.velocity_mps[0], m.velocity_mps[1]};
    out.moving = speed > 0.0;
  }
  if (!m.track.empty()) {
    const std::string tkey = mkey + ".track";
    if (m.track.size() < 2) {
      problems.push_back(at(tkey) + "obstacle '" + o.name +
                         "': a track needs at least two [t_s, north_m, east_m] points");
      return false;
    }
    for (std::size_t i = 0; i < m.track.size(); ++i) {
      const auto& p = m.track[i];
      const std::string pkey = tkey + "[" + std::to_string(i) + "]";
      if (p[0] < 0.0 || p[0] > kMaxTrackTime_s) {
        std::snprintf(b, sizeof b, "t_s %g is outside [0, %g] s", p[0], kMaxTrackTime_s);
        problems.push_back(at(pkey) + b);
        continue;
      }
      if (i == 0) continue;
      const auto& q = m.track[i - 1];
      if (p[0] <= q[0]) {
        std::snprintf(b, sizeof b, "t_s %g does not come after the previous point's %g", p[0],
                      q[0]);
        problems.push_back(at(pkey) + b);
        continue;
      }
      const double speed = std::hypot(p[1] - q[1], p[2] - q[2]) / (p[0] - q[0]);
      if (speed > kMaxObstacleSpeed_mps) {
        std::snprintf(b, sizeof b,
                      "obstacle '%s' would move at %g m/s from the previous point, above the %g "
                      "m/s an obstacle may",
                      o.name.c_str(), speed, kMaxObstacleSpeed_mps);
        problems.push_back(at(pkey) + b);
      }
    }
    out.track = m.track;
    out.moving = true;
  }
  if (out.moving && o.known) {
    problems.push_back(at(key + ".known") + "obstacle '" + o.name +
                       "' moves, so it cannot be on the prior map (known: true)");
  }
  return problems.size() == before;
}

Scenario build(const ScenarioParams& p, const config::Source& src) {
  Scenario s;
  s.file = src.file;
  s.name = p.name;
  s.description = p.description;
  s.start = {p.start_m[0], p.start_m[1]};
  s.start_heading_rad = p.start_heading_deg * std::numbers::pi / 180.0;
  s.goal = {p.goal_m[0], p.goal_m[1]};
  std::vector<std::string> problems;
  auto at = [&](const std::string& path) {
    return src.file + ":" + std::to_string(src.line_of(path)) + ": " + path + ": ";
  };
  std::set<std::string> names;
  for (std::size_t i = 0; i < p.obstacles.size(); ++i) {
    const auto& o = p.obstacles[i];
    const std::string key = "obstacles[" + std::to_string(i) + "]";
    const std::string pts_key = key + ".points_m";
    if (!names.insert(o.name).second) {
      problems.push_back(at(key + ".name") + "duplicate obstacle name '" + o.name + "'");
    }
    const double area = geometry::signed_area(o.points_m);
    geometry::Crossing x;
    if (geometry::first_crossing(o.points_m, x)) {
      char where[160];
      std::snprintf(where, sizeof where, "edges %zu and %zu meet at (%g, %g)", x.edge_a, x.edge_b,
                    x.at.x(), x.at.y());
      problems.push_back(at(pts_key) + "obstacle '" + o.name + "' crosses itself: " + where);
      continue;
    }
    if (std::abs(area) < kMinArea) {
      problems.push_back(at(pts_key) + "obstacle '" + o.name + "' is degenerate (zero area)");
      continue;
    }
    geometry::Polygon poly = geometry::make_polygon(o.points_m);
    if (const auto why = geometry::validity_problem(poly); !why.empty()) {
      problems.push_back(at(pts_key) + "obstacle '" + o.name + "' is not a valid polygon (" + why +
                         ")");
      continue;
    }
    if (area < 0.0) {
      s.notes.push_back(at(pts_key) + "note: obstacle '" + o.name +
                        "' is listed clockwise in (north, east); its vertex order was reversed");
    }
    Motion motion;
    if (!motion_of(o, key, at, motion, problems)) continue;
    s.obstacles.push_back({o.name, std::move(poly), o.known, std::move(motion)});
  }
  for (const auto& o : s.obstacles) {
    if (!boost::geometry::disjoint(s.start, o.shape)) {
      problems.push_back(at("start_m") + "the start lies inside obstacle '" + o.name + "'");
    }
    if (!boost::geometry::disjoint(s.goal, o.shape)) {
      problems.push_back(at("goal_m") + "the goal lies inside obstacle '" + o.name + "'");
    }
  }
  if (!problems.empty()) throw config::ConfigError(std::move(problems));
  return s;
}

}  // namespace

namespace {
// The track's segment [a, b] holding t_s, for a t_s within the track (times strictly increase).
std::pair<const std::array<double, 3>*, const std::array<double, 3>*> segment_at(
    const std::vector<std::array<double, 3>>& track, double t_s) {
  const auto b =
      std::upper_bound(track.begin(), track.end(), t_s,
                       [](double t, const std::array<double, 3>& p) { return t < p[0]; });
  return {&*(b - 1), &*b};
}
}  // namespace

std::array<double, 2> Motion::offset_at(double t_s) const {
  if (!moving) return {0, 0};
  if (track.empty()) return {velocity_mps[0] * t_s, velocity_mps[1] * t_s};
  if (t_s <= track.front()[0]) return {track.front()[1], track.front()[2]};
  if (t_s >= track.back()[0]) return {track.back()[1], track.back()[2]};
  const auto [a, b] = segment_at(track, t_s);
  const double f = (t_s - (*a)[0]) / ((*b)[0] - (*a)[0]);
  return {(*a)[1] + f * ((*b)[1] - (*a)[1]), (*a)[2] + f * ((*b)[2] - (*a)[2])};
}

std::array<double, 2> Motion::velocity_at(double t_s) const {
  if (!moving) return {0, 0};
  if (track.empty()) return velocity_mps;
  if (t_s < track.front()[0] || t_s >= track.back()[0]) return {0, 0};
  const auto [a, b] = segment_at(track, t_s);
  const double dt = (*b)[0] - (*a)[0];
  return {((*b)[1] - (*a)[1]) / dt, ((*b)[2] - (*a)[2]) / dt};
}

geometry::Polygon Obstacle::shape_at(double t_s) const {
  if (!moving()) return shape;
  const auto [dn, de] = motion.offset_at(t_s);
  geometry::Polygon out = shape;
  auto shift = [&](geometry::Ring& r) {
    for (auto& p : r) p = geometry::Point(p.x() + dn, p.y() + de);
  };
  shift(out.outer());
  for (auto& h : out.inners()) shift(h);
  return out;
}

bool Scenario::has_moving() const {
  for (const auto& o : obstacles) {
    if (o.moving()) return true;
  }
  return false;
}

std::vector<geometry::Polygon> Scenario::still_shapes() const {
  std::vector<geometry::Polygon> out;
  for (const auto& o : obstacles) {
    if (!o.moving()) out.push_back(o.shape);
  }
  return out;
}

std::vector<Obstacle> Scenario::moving_obstacles() const {
  std::vector<Obstacle> out;
  for (const auto& o : obstacles) {
    if (o.moving()) out.push_back(o);
  }
  return out;
}

std::vector<geometry::Polygon> Scenario::shapes_at(double t_s) const {
  std::vector<geometry::Polygon> out;
  out.reserve(obstacles.size());
  for (const auto& o : obstacles) out.push_back(o.shape_at(t_s));
  return out;
}

geometry::MultiPolygon Scenario::obstacle_union() const {
  std::vector<geometry::Polygon> shapes;
  for (const auto& o : obstacles) shapes.push_back(o.shape);
  return geometry::unite(shapes);
}

geometry::MultiPolygon Scenario::obstacle_shapes() const {
  geometry::MultiPolygon out;
  for (const auto& o : obstacles) out.push_back(o.shape);
  return out;
}

Scenario load_scenario(const std::string& path) {
  config::Source src;
  try {
    const auto p = config::load_file<ScenarioParams>(path, &src);
    return build(p, src);
  } catch (const config::ConfigError& e) {
    // A mission file names its scenario (and has no obstacles of its own): say so first.
    bool mission = false;
    try {  // through the same checks: a FIFO or device is never opened
      const YAML::Node n = config::parse_yaml_file(path);
      mission = n.IsMap() && n["scenario"] && n["scenario"].IsScalar() && !n["obstacles"];
    } catch (const config::ConfigError&) {
    } catch (const YAML::Exception&) {
    }
    if (!mission) throw;
    std::vector<std::string> problems{
        path +
        ": this looks like a mission file (its 'scenario' key names the scenario); give "
        "that scenario file here, or fly the mission with taut run or taut sim"};
    problems.insert(problems.end(), e.problems().begin(), e.problems().end());
    throw config::ConfigError(std::move(problems));
  }
}

Scenario load_scenario_text(const std::string& text, const std::string& name) {
  config::Source src;
  const auto p = config::load_node<ScenarioParams>(config::parse_yaml(text, name), name, &src);
  return build(p, src);
}

}  // namespace taut::scenario
