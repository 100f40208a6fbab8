#pragma once
// Seeded random obstacle fields for the planning benchmarks, at a target C-obstacle vertex
// count (100, 1,000, 10,000): hexagons on a jittered grid over 1200 x 600 m, grown by 5 m.
#include <algorithm>
#include <cmath>
#include <map>
#include <random>

#include "common/geometry/geometry.hpp"

namespace taut::test {

// Obstacles on a jittered grid over 1200 x 600 m, grown by 5 m with `ppc` points per circle.
inline geometry::MultiPolygon field(int count, int ppc, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> j(-15, 15), r(8, 20), u(0.4, 1.0);
  std::vector<geometry::Polygon> shapes;
  const int cols = std::max(1, static_cast<int>(std::sqrt(count * 2.0)));
  for (int i = 0; i < count; ++i) {
    const double cx = 100 + (i % cols) * (1000.0 / cols) + j(rng);
    const double cy = -280 + (i / cols) * (560.0 / std::max(1, (count + cols - 1) / cols)) + j(rng);
    std::vector<std::array<double, 2>> pts;
    const double rr = r(rng);
    for (int k = 0; k < 6; ++k) {
      const double a = 2 * 3.14159265358979 * k / 6;
      pts.push_back({cx + rr * u(rng) * std::cos(a), cy + rr * u(rng) * std::sin(a)});
    }
    shapes.push_back(geometry::make_polygon(pts));
  }
  geometry::GrowOptions o;
  o.points_per_circle = ppc;
  return geometry::grow(geometry::unite(shapes), 5.0, o);
}

struct Map {
  geometry::MultiPolygon cb;
  std::size_t vertices;
};

inline const Map& map_for(int target) {
  static std::map<int, Map> cache;
  auto it = cache.find(target);
  if (it != cache.end()) return it->second;
  // Obstacle count and points per circle that land near the target vertex count.
  const int count = target <= 100 ? 6 : (target <= 1000 ? 40 : 120);
  int ppc = 8;
  geometry::MultiPolygon cb;
  for (; ppc <= 1024; ppc += 4) {
    cb = field(count, ppc, 11);
    if (geometry::vertex_count(cb) >= static_cast<std::size_t>(target)) break;
  }
  return cache[target] = {cb, geometry::vertex_count(cb)};
}

}  // namespace taut::test
