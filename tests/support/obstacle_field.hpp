#pragma once
// Seeded fields of small obstacles for the sonar, modeller and growth benchmarks: squares and
// hexagons (alternating) of circumradius 3-8 m, centres uniform over [x0, x1] x [-150, 150] m,
// optionally clear of the survey lanes at y = -70, 0 and 70 (12 m either side).
#include <array>
#include <cmath>
#include <random>
#include <vector>

#include "common/geometry/geometry.hpp"

namespace taut::test {

inline std::vector<geometry::Polygon> obstacle_field(std::size_t count, double x0, double x1,
                                                     unsigned seed, bool keep_lanes_free) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(x0, x1), uy(-150, 150), us(3, 8), ua(0, 3.14);
  std::vector<geometry::Polygon> out;
  while (out.size() < count) {
    const double cx = ux(rng), cy = uy(rng), r = us(rng), a0 = ua(rng);
    if (keep_lanes_free &&
        (std::abs(cy) < 12 || std::abs(cy - 70) < 12 || std::abs(cy + 70) < 12)) {
      continue;
    }
    std::vector<std::array<double, 2>> pts;
    const int n = out.size() % 2 ? 6 : 4;
    for (int k = 0; k < n; ++k) {
      const double a = a0 + 2 * 3.14159265 * k / n;
      pts.push_back({cx + r * std::cos(a), cy + r * std::sin(a)});
    }
    out.push_back(geometry::make_polygon(pts));
  }
  return out;
}

}  // namespace taut::test
