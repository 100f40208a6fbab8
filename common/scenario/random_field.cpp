#include "common/scenario/random_field.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <sstream>
#include <stdexcept>

namespace taut::scenario {

Scenario random_field(const RandomFieldParams& p) {
  std::mt19937 rng(p.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto uniform = [&](double a, double b) { return a + (b - a) * unit(rng); };
  Scenario s;
  char name[64];
  std::snprintf(name, sizeof name, "random_seed%u", p.seed);
  s.name = name;
  s.description = "random field: " + std::to_string(p.obstacles) + " convex obstacles, seed " +
                  std::to_string(p.seed);
  s.start = geometry::Point(0, 0);
  s.goal = geometry::Point(p.length_m, 0);
  struct Circle {
    double x, y, r;
  };
  std::vector<Circle> placed;
  for (int i = 0; i < p.obstacles; ++i) {
    bool ok = false;
    for (int attempt = 0; attempt < 2000 && !ok; ++attempt) {
      const double r = uniform(p.size_min_m, p.size_max_m) / 2;
      const double x = uniform(0, p.length_m), y = uniform(-p.width_m / 2, p.width_m / 2);
      const double ds = std::hypot(x - s.start.x(), y - s.start.y());
      const double dg = std::hypot(x - s.goal.x(), y - s.goal.y());
      if (ds < p.keep_clear_m + r || dg < p.keep_clear_m + r) continue;
      ok = true;
      for (const auto& c : placed) {
        if (std::hypot(x - c.x, y - c.y) < r + c.r + p.min_gap_m) ok = false;
      }
      if (!ok) continue;
      placed.push_back({x, y, r});
      // A convex polygon: vertices at sorted random angles on the circle, then the hull.
      const int n =
          p.vertices_min + static_cast<int>(unit(rng) * (p.vertices_max - p.vertices_min + 1));
      std::vector<double> angles;
      for (int k = 0; k < std::min(n, p.vertices_max); ++k)
        angles.push_back(uniform(0, 2 * std::numbers::pi));
      std::sort(angles.begin(), angles.end());
      geometry::bg::model::multi_point<geometry::Point> pts;
      for (double a : angles) {
        const double rr = r * uniform(0.75, 1.0);
        pts.push_back(geometry::Point(x + rr * std::cos(a), y + rr * std::sin(a)));
      }
      geometry::Polygon hull;
      geometry::bg::convex_hull(pts, hull);
      geometry::bg::correct(hull);
      if (geometry::bg::area(hull) < 1.0 || hull.outer().size() < 4) {
        placed.pop_back();
        ok = false;
        continue;
      }
      Obstacle o;
      o.name = "R" + std::to_string(i + 1);
      o.shape = hull;
      s.obstacles.push_back(std::move(o));
    }
    if (!ok) {
      throw std::runtime_error("random field: could not place obstacle " + std::to_string(i + 1) +
                               " of " + std::to_string(p.obstacles) +
                               " (field too crowded for these sizes and gaps)");
    }
  }
  if (p.moving < 0 || p.moving > p.obstacles) {
    throw std::runtime_error("random field: " + std::to_string(p.moving) + " moving obstacles of " +
                             std::to_string(p.obstacles));
  }
  std::mt19937 motion_rng(p.seed + 1u);
  std::uniform_real_distribution<double> motion_unit(0.0, 1.0);
  for (int i = p.obstacles - p.moving; i < p.obstacles; ++i) {
    auto& m = s.obstacles[static_cast<std::size_t>(i)].motion;
    const double speed =
        p.moving_speed_min_mps +
        (p.moving_speed_max_mps - p.moving_speed_min_mps) * motion_unit(motion_rng);
    const double dir = 2.0 * std::numbers::pi * motion_unit(motion_rng);
    m.velocity_mps = {speed * std::cos(dir), speed * std::sin(dir)};
    m.moving = true;
  }
  if (p.moving > 0) s.description += ", " + std::to_string(p.moving) + " of them moving";
  return s;
}

std::string scenario_yaml(const Scenario& s) {
  std::ostringstream o;
  o.precision(10);
  o << "# " << s.description << "\nname: " << s.name << "\ndescription: \"" << s.description
    << "\"\nstart_m: [" << s.start.x() << ", " << s.start.y()
    << "]\nstart_heading_deg: " << s.start_heading_rad * 180.0 / std::numbers::pi << "\ngoal_m: ["
    << s.goal.x() << ", " << s.goal.y()
    << "]\nobstacles:" << (s.obstacles.empty() ? " []\n" : "\n");
  for (const auto& ob : s.obstacles) {
    o << "  - name: " << ob.name << "\n    points_m: [";
    const auto& ring = ob.shape.outer();
    for (std::size_t i = 0; i + 1 < ring.size(); ++i) {
      o << (i ? ", " : "") << "[" << std::round(ring[i].x() * 100) / 100 << ", "
        << std::round(ring[i].y() * 100) / 100 << "]";
    }
    o << "]\n    known: " << (ob.known ? "true" : "false") << "\n";
    if (!ob.moving()) continue;
    o << "    motion:\n";
    if (ob.motion.track.empty()) {
      o << "      velocity_mps: [" << ob.motion.velocity_mps[0] << ", " << ob.motion.velocity_mps[1]
        << "]\n";
    } else {
      o << "      track: [";
      for (std::size_t i = 0; i < ob.motion.track.size(); ++i) {
        const auto& t = ob.motion.track[i];
        o << (i ? ", " : "") << "[" << t[0] << ", " << t[1] << ", " << t[2] << "]";
      }
      o << "]\n";
    }
  }
  return o.str();
}

}  // namespace taut::scenario
